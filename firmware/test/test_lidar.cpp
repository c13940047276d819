// The LD06 packet parser, the scan assembly with de-skewing, the pose history and the
// corrections applied at the time they were measured.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "fixture.hpp"
#include "robot_core/lidar.hpp"
#include "robot_core/pose_history.hpp"

namespace {

using robot::LidarPacket;

// The CRC bit by bit, as the datasheet defines it (the core uses a table).
uint8_t crc_bitwise(const uint8_t* d, std::size_t n) {
    uint8_t crc = 0;
    for (std::size_t i = 0; i < n; ++i) {
        crc ^= d[i];
        for (int b = 0; b < 8; ++b) crc = static_cast<uint8_t>((crc & 0x80) ? (crc << 1) ^ 0x4D : crc << 1);
    }
    return crc;
}

LidarPacket packet(double start, uint16_t stamp, uint16_t base_mm = 1000) {
    LidarPacket p;
    p.speed_dps = 3600;
    p.start_deg = start;
    p.end_deg = std::fmod(start + 8.8, 360.0);
    p.stamp_ms = stamp;
    for (int i = 0; i < robot::kLd06Points; ++i)
        p.points[i] = {0.0, static_cast<uint16_t>(base_mm + i), 200};
    return p;
}

std::vector<LidarPacket> parse(const std::vector<uint8_t>& bytes, robot::Ld06Parser& parser) {
    std::vector<LidarPacket> out;
    for (uint8_t b : bytes)
        if (parser.push(b)) out.push_back(parser.packet());
    return out;
}

void append(std::vector<uint8_t>& v, const LidarPacket& p) {
    const auto b = robot::encode_ld06(p);
    v.insert(v.end(), b.begin(), b.end());
}

}  // namespace

TEST(Ld06, CrcMatchesTheBitwiseDefinition) {
    std::mt19937 rng(3);
    for (int n = 0; n < 200; ++n) {
        std::vector<uint8_t> d(static_cast<std::size_t>(n % 60));
        for (auto& b : d) b = static_cast<uint8_t>(rng());
        EXPECT_EQ(robot::ld06_crc(d.data(), d.size()), crc_bitwise(d.data(), d.size()));
    }
    const uint8_t one = 1;
    EXPECT_EQ(robot::ld06_crc(&one, 1), 0x4D);
}

TEST(Ld06, RoundTripAndAnglesAcrossZero) {
    robot::Ld06Parser parser;
    std::vector<uint8_t> bytes;
    append(bytes, packet(355.0, 29999, 500));
    const auto got = parse(bytes, parser);
    ASSERT_EQ(got.size(), 1u);
    EXPECT_EQ(got[0].stamp_ms, 29999);
    EXPECT_EQ(got[0].speed_dps, 3600);
    EXPECT_NEAR(got[0].points[0].angle_deg, 355.0, 1e-9);
    EXPECT_NEAR(got[0].points[11].angle_deg, 3.8, 1e-9);  // 355 + 8.8, past 360
    EXPECT_EQ(got[0].points[11].range_mm, 511);
}

TEST(Ld06, SplitAnywhereAndGarbageBetweenPackets) {
    std::mt19937 rng(11);
    std::vector<uint8_t> bytes;
    int sent = 0;
    for (int i = 0; i < 200; ++i) {
        append(bytes, packet(std::fmod(i * 9.6, 360.0), static_cast<uint16_t>(i)));
        ++sent;
        const int junk = static_cast<int>(rng() % 60), header = junk ? static_cast<int>(rng() % junk) : -1;
        for (int j = 0; j < junk; ++j)  // random bytes with a false header among them
            bytes.push_back(j == header ? 0x54 : j == header + 1 ? 0x2C : static_cast<uint8_t>(rng()));
    }
    robot::Ld06Parser parser;
    std::vector<LidarPacket> got;
    for (std::size_t at = 0; at < bytes.size();) {  // read in pieces of any size
        const std::size_t n = std::min<std::size_t>(1 + rng() % 97, bytes.size() - at);
        for (std::size_t i = 0; i < n; ++i)
            if (parser.push(bytes[at + i])) got.push_back(parser.packet());
        at += n;
    }
    ASSERT_EQ(static_cast<int>(got.size()), sent);
    for (int i = 0; i < sent; ++i) EXPECT_EQ(got[i].stamp_ms, i);
    EXPECT_GT(parser.skipped(), 0u);
}

TEST(Ld06, CutPacketDoesNotHideTheNextOne) {
    std::vector<uint8_t> bytes;
    append(bytes, packet(10, 1));
    bytes.resize(30);  // cut mid-packet
    append(bytes, packet(20, 2));
    append(bytes, packet(30, 3));
    robot::Ld06Parser parser;
    const auto got = parse(bytes, parser);
    ASSERT_EQ(got.size(), 2u);
    EXPECT_EQ(got[0].stamp_ms, 2);
    EXPECT_EQ(got[1].stamp_ms, 3);
    EXPECT_EQ(parser.crc_errors(), 1u);
}

TEST(Ld06, AFlippedByteIsRefused) {
    std::vector<uint8_t> bytes;
    append(bytes, packet(10, 1));
    bytes[20] ^= 0x10;
    robot::Ld06Parser parser;
    EXPECT_TRUE(parse(bytes, parser).empty());
    EXPECT_EQ(parser.crc_errors(), 1u);
}

TEST(PoseHistory, InterpolatesAndRefusesWhatItDoesNotHold) {
    robot::PoseHistory h;
    h.push(1000, {0, 0, 3.0});
    h.push(2000, {1, 2, -3.0});  // the heading crosses ±pi
    const auto mid = h.at(1500);
    ASSERT_TRUE(mid);
    EXPECT_NEAR(mid->x, 0.5, 1e-12);
    EXPECT_NEAR(mid->y, 1.0, 1e-12);
    EXPECT_NEAR(std::fabs(mid->theta), robot::kPi, 0.15);  // the short way round, not through 0
    EXPECT_FALSE(h.at(999));
    EXPECT_FALSE(h.at(2001));
    for (uint64_t t = 3000; t < 3000 + 1000 * robot::PoseHistory::kCapacity; t += 1000) h.push(t, {});
    EXPECT_FALSE(h.at(1500));  // pushed out
    EXPECT_EQ(h.size(), robot::PoseHistory::kCapacity);
}

TEST(Odometry, CorrectionAtAnEarlierTimeKeepsTheMotionSince) {
    robot::Odometry o(0.032, 0.15, 14 * 50);
    const robot::Pose raw_then = o.raw();
    for (int i = 0; i < 100; ++i) o.update(10, 8);  // an arc
    const robot::Pose raw_now = o.raw();
    const robot::Pose measured{0.3, -0.2, 0.5};  // where the robot truly was at raw_then
    o.correct(raw_then, measured, 1.0);
    const robot::Pose expect = robot::compose(measured, robot::relative(raw_then, raw_now));
    EXPECT_NEAR(o.pose().x, expect.x, 1e-9);
    EXPECT_NEAR(o.pose().y, expect.y, 1e-9);
    EXPECT_NEAR(o.pose().theta, expect.theta, 1e-9);
    EXPECT_NEAR(o.raw().x, raw_now.x, 1e-12);  // the raw pose is never corrected
    o.correct(raw_then, measured, 1.0);  // the same correction again changes nothing
    EXPECT_NEAR(o.pose().x, expect.x, 1e-9);
    robot::Odometry h(0.032, 0.15, 700);
    h.correct(h.raw(), {1.0, 0, 0}, 0.5);  // half the difference
    EXPECT_NEAR(h.pose().x, 0.5, 1e-12);
}

namespace {
// A robot in a 4 m x 3 m room with a pillar, with robot-sim's lidar on its UART.
struct LidarRobot : SimRobot {
    std::shared_ptr<sim::WorldMap> room = std::make_shared<sim::WorldMap>(40, 30, 0.1);
    LidarRobot() {
        for (int c = 0; c < 40; ++c) room->set_blocked(c, 0, true), room->set_blocked(c, 29, true);
        for (int r = 0; r < 30; ++r) room->set_blocked(0, r, true), room->set_blocked(39, r, true);
        for (int r = 12; r < 16; ++r) room->set_blocked(25, r, true);
        world.set_world(room, 0.07);
        bot.set_lidar(&world.lidar);
        cmd("setPose 1.5 1.5 0.3");
    }
    // The median error of the newest scan's beams against rays cast from where the robot
    // believed it was at the scan's stamp (with ideal wheels, where it was).
    double median_error() {
        const robot::Scan& s = bot.lidar()->scan();
        const robot::Pose raw_now = bot.history().at(bot.history().newest_us()).value();
        const robot::Pose at = robot::compose(bot.pose(), robot::relative(raw_now, s.raw_pose));
        std::vector<double> err;
        for (int i = 0; i < robot::Scan::kBeams; ++i) {
            if (s.range_mm[i] == 0) continue;
            const double want = room->cast(at.x, at.y, at.theta + i * robot::kPi / 180, 12.0);
            err.push_back(std::fabs(want - s.range_mm[i] * 1e-3));
        }
        std::sort(err.begin(), err.end());
        return err.empty() ? 1e9 : err[err.size() / 2];
    }
};
}  // namespace

TEST(Lidar, TurnsBecomeScansStampedWithTheOdometry) {
    LidarRobot r;
    r.run_ms(1000);
    ASSERT_TRUE(r.bot.lidar()->has_scan());
    EXPECT_NEAR(r.bot.lidar()->scans(), 10, 1);
    const robot::Scan& s = r.bot.lidar()->scan();
    int returns = 0;
    for (auto mm : s.range_mm) returns += mm != 0;
    EXPECT_GT(returns, 300);
    EXPECT_LT(r.median_error(), 0.02);
    const std::string reply = r.cmd("getScan");
    EXPECT_EQ(reply.rfind(std::to_string(s.seq) + " " + std::to_string(s.stamp_us) + " ", 0), 0u) << reply;
    EXPECT_EQ(reply.size() - reply.rfind(' ') - 1, 960u);  // 720 bytes of base64
    EXPECT_NE(r.cmd("getStatus").find(" lidar=ok scans="), std::string::npos);
    // asked with the turn it has, the robot answers just that number: cheap polling
    EXPECT_EQ(r.cmd("getScan " + std::to_string(s.seq)), std::to_string(s.seq));
    EXPECT_EQ(r.cmd("getScan " + std::to_string(s.seq - 1)), reply);
    EXPECT_EQ(r.cmd("getScan 1.5").rfind("error out of range", 0), 0u);
    EXPECT_EQ(r.cmd("getScan nan"), "error bad number: nan");
    EXPECT_EQ(r.cmd("getScan 1 2").rfind("error wrong number of arguments", 0), 0u);
}

TEST(Lidar, ScansTakenWhileTurningAreDeskewed) {
    LidarRobot r;
    r.cmd("setDeadman 0");
    r.cmd("setSpeed 8 -8");  // a spot turn, about 3.4 rad/s: a third of a turn per scan
    r.run_ms(1500);
    ASSERT_TRUE(r.bot.lidar()->has_scan());
    EXPECT_LT(r.median_error(), 0.03);
}

TEST(Lidar, AStoppedHeadIsReportedNotWaitedFor) {
    LidarRobot r;
    r.run_ms(500);
    r.world.faults.lidar_stopped = true;
    r.run_ms(1500);
    EXPECT_EQ(r.cmd("getScan").rfind("error lidar stalled: no turn for ", 0), 0u) << r.cmd("getScan");
    EXPECT_NE(r.cmd("getStatus").find(" lidar=stalled "), std::string::npos);
    r.world.faults.lidar_stopped = false;
    r.run_ms(500);
    EXPECT_NE(r.cmd("getStatus").find(" lidar=ok "), std::string::npos);
}

TEST(Lidar, NoisyUartLosesPacketsNotScans) {
    LidarRobot r;
    r.world.faults.lidar_noise = true;
    r.run_ms(2000);
    EXPECT_GT(r.bot.lidar()->parser().crc_errors(), 10u);
    EXPECT_GE(r.bot.lidar()->scans(), 18u);
    EXPECT_LT(r.median_error(), 0.02);
}

TEST(Lidar, WithoutOneTheRobotSaysSo) {
    SimRobot r;
    EXPECT_EQ(r.cmd("getScan"), "error no lidar");
    EXPECT_NE(r.cmd("getStatus").find(" lidar=none scans=0"), std::string::npos);
    EXPECT_NE(r.cmd("help").find("no lidar"), std::string::npos);
}

TEST(Correction, AppliedWhereTheRobotWasThen) {
    SimRobot r;
    r.cmd("setDeadman 0");
    r.cmd("setPose 0 0 0");
    r.run_ms(300);
    const uint64_t then = r.world.clock.now_us();
    const robot::Pose before = r.bot.pose();
    r.cmd("setSpeed 6 6");
    r.run_ms(1000);  // it drives on while the correction is on its way
    const robot::Pose now = r.bot.pose();
    const double driven = now.x - before.x;
    ASSERT_GT(driven, 0.1);
    r.cmd("setParam correction_gain 1");
    // the laptop found the robot had been 5 cm further along y at `then`
    EXPECT_EQ(r.cmd("correctPose " + std::to_string(then) + " " + robot::fmt(before.x) + " " +
                    robot::fmt(before.y + 0.05) + " " + robot::fmt(before.theta)), "ok");
    EXPECT_NEAR(r.bot.pose().y, now.y + 0.05, 1e-6);  // moved across, not pulled back
    EXPECT_NEAR(r.bot.pose().x, now.x, 1e-6);
    EXPECT_EQ(r.cmd("correctPose 5 0 0 0").rfind("error too old", 0), 0u);
    EXPECT_EQ(r.cmd("correctPose " + std::to_string(r.world.clock.now_us() + 1000000) + " 0 0 0")
                  .rfind("error too old", 0), 0u);
    EXPECT_EQ(r.cmd("correctPose 100 nan 0 0"), "error bad number: nan");
    EXPECT_EQ(r.cmd("correctPose 100 0 inf 0"), "error bad number: inf");
    EXPECT_EQ(r.cmd("correctPose 1.5 0 0 0").rfind("error out of range", 0), 0u);
    EXPECT_NE(r.cmd("getStatus").find(" corrections=1"), std::string::npos);
}

namespace {
// The thesis robot with robot-sim's uncalibrated wheels (the track 1.5 % wider than it thinks).
struct WideTrackRobot {
    robot::RobotConfig cfg;
    sim::SimWorld world{cfg, sim::MotorParams{}, 5, sim::WheelErrors{{1.0, 1.0}, 1.015}};
    robot::Robot bot{cfg, world.left_motor, world.right_motor, world.left_encoder,
                     world.right_encoder, world.clock};
    WideTrackRobot() { bot.set_pose_hook([this](const robot::Pose& p) { world.set_true_pose(p); }); }
    void run_ms(int ms) {
        for (int t = 0; t < ms; t += static_cast<int>(cfg.period_ms)) {
            world.advance(cfg.period_ms * 1000ull);
            bot.control_step();
        }
    }
    // Turn on the spot for ms; the heading's error against the truth afterwards, radians.
    double spin_error(int ms) {
        bot.handle(1, "setDeadman 0");
        bot.handle(1, "setPose 1 1 0");
        run_ms(3000);  // standing: the gyro learns its bias
        bot.handle(1, "setSpeed 6 -6");
        run_ms(ms);
        bot.handle(1, "setSpeed 0 0");
        run_ms(500);
        return robot::normalize_angle(bot.pose().theta - world.true_pose().theta);
    }
};
}  // namespace

TEST(Gyro, TheHeadingFollowsTheGyroNotTheWheels) {
    WideTrackRobot wheels, gyro;
    gyro.bot.set_gyro(&gyro.world.gyro);
    const double without = std::fabs(wheels.spin_error(6000));
    const double with = std::fabs(gyro.spin_error(6000));
    EXPECT_GT(without, 0.08);  // about 1.5 % of some 12 rad turned
    EXPECT_LT(with, 0.02);     // the gyro's noise and what is left of its 1.1 °/s bias
    EXPECT_NE(gyro.bot.status().find(" gyro=ok"), std::string::npos);
    EXPECT_NE(wheels.bot.status().find(" gyro=none"), std::string::npos);
}

TEST(Gyro, ItsBiasIsLearnedStandingAndStandingStillStaysStill) {
    WideTrackRobot r;
    r.bot.set_gyro(&r.world.gyro);
    r.bot.handle(1, "setPose 1 1 0.5");
    EXPECT_NE(r.bot.status().find(" gyro=settling"), std::string::npos);
    r.run_ms(60000);  // a minute standing: a 1.1 °/s bias would have turned it 66°
    EXPECT_NEAR(r.bot.pose().theta, 0.5, 1e-9);
    EXPECT_NEAR(r.bot.gyro()->bias(), 0.02, 0.003);
}
