// The follower keeps the true pose in the corridor of the sent polyline, corners included;
// the wheels reverse only from a standstill; a stop says why (getStatus reason=).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "fixture.hpp"
#include "map_upload.hpp"
#include "cross_track.hpp"

namespace {

struct P {
    double x, y;
};

// Drive the waypoints from the first one; the largest distance of the true pose from the
// polyline, sampled every control period.
double drive(SimRobot& r, const std::vector<P>& pts) {
    const double th = std::atan2(pts[1].y - pts[0].y, pts[1].x - pts[0].x);
    r.cmd("setPose " + std::to_string(pts[0].x) + " " + std::to_string(pts[0].y) + " " + std::to_string(th));
    r.cmd("setMode auto");
    for (std::size_t i = 1; i < pts.size(); ++i)
        r.cmd("path add " + std::to_string(pts[i].x) + " " + std::to_string(pts[i].y));
    EXPECT_EQ(r.cmd("path start"), "ok");
    double worst = 0;
    for (int ms = 0; r.bot.state() == robot::State::Driving && ms < 300000; ms += 100) {
        r.run_ms(100);
        const auto p = r.world.true_pose();
        worst = std::max(worst, sim::polyline_distance(pts, p.x, p.y));
    }
    EXPECT_EQ(r.bot.state(), robot::State::Arrived) << r.bot.status();
    return worst;
}

}  // namespace

TEST(Corridor, AStaircaseOfShortSegmentsStaysWithinACentimetre) {
    SimRobot r;
    // an 8-grid staircase on 0.1 m cells: a 45-degree corner every cell
    std::vector<P> pts{{1.25, 1.15}, {1.35, 1.05}, {1.35, 0.95}, {1.45, 0.85}, {1.45, 0.65},
                       {1.55, 0.55}, {1.75, 0.55}};
    EXPECT_LT(drive(r, pts), 0.006);  // 5 mm seen; turning without stopping first: 7 mm
    const auto p = r.world.true_pose();
    EXPECT_LT(std::hypot(p.x - 1.75, p.y - 0.55), 0.02);
}

TEST(Corridor, RightAngleCornersAtFullSpeedAreTakenOnTheSpot) {
    SimRobot r;
    std::vector<P> pts{{0, 0}, {2, 0}, {2, 1.5}, {0.5, 1.5}, {0.5, 0.5}};
    EXPECT_LT(drive(r, pts), 0.008);  // 6.5 mm seen; turning without stopping first: 9.4 mm
}

TEST(Corridor, ReversingWaitsForTheWheelToStop) {
    SimRobot r;
    r.cmd("setDeadman 0");
    r.cmd("setSpeed 6 6");
    r.run_ms(1000);
    ASSERT_GT(r.bot.left().speed(), 5.0);
    r.cmd("setSpeed -6 -6");
    bool held = false;
    for (int i = 0; i < 20; ++i) {
        r.run_ms(100);
        // while the wheel still turns forward, it is not driven backwards
        if (r.bot.left().speed() > 0.1) held = held || r.world.left_motor.volts() <= 0.0;
        EXPECT_FALSE(r.bot.left().speed() > 0.1 && r.world.left_motor.volts() < -0.5);
    }
    EXPECT_TRUE(held);
    EXPECT_LT(r.bot.left().speed(), -5.0);  // and then it does go backwards
    r.cmd("setSpeed 0 0");
    r.run_ms(2000);
    // odometry and truth agree after the reversal: no pulse was counted the wrong way
    EXPECT_NEAR(r.bot.pose().x, r.world.true_pose().x, 0.003);
}

TEST(Corridor, AStopSaysWhy) {
    SimRobot r;
    EXPECT_NE(r.cmd("getStatus").find("reason=none late_ms=0"), std::string::npos);
    r.cmd("setMode auto");
    r.cmd("path add 1 0");
    r.cmd("path start");
    r.run_ms(500);
    r.bot.watchdog_tripped(450);
    EXPECT_EQ(r.bot.state(), robot::State::Fault);
    EXPECT_NE(r.cmd("getStatus").find("reason=watchdog late_ms=350"), std::string::npos);
    r.cmd("path add 1 0");
    r.cmd("path start");
    r.run_ms(300);
    r.bot.collided();
    EXPECT_NE(r.cmd("getStatus").find("state=blocked"), std::string::npos);
    EXPECT_NE(r.cmd("getStatus").find("reason=collision"), std::string::npos);
}

TEST(MapUpload, RowsInHexChunksMakeTheWorld) {
    sim::MapUpload u;
    EXPECT_EQ(u.begin(6, 2, 0.1, 0.07), "");
    EXPECT_EQ(u.row(0, 0, "f"), "");   // cells 0..3 walls
    EXPECT_EQ(u.row(0, 4, "4"), "");   // cell 4 free, 5 wall
    EXPECT_NE(u.row(0, 4, "4"), "");   // a chunk must start where the row ended
    EXPECT_NE(u.row(2, 0, "0"), "");   // no such row
    EXPECT_NE(u.row(1, 0, "zz"), "");
    std::string err;
    EXPECT_EQ(u.finish(err), nullptr);
    EXPECT_NE(err.find("incomplete map: row 1"), std::string::npos);
    EXPECT_EQ(u.row(1, 0, "00"), "");
    auto map = u.finish(err);
    ASSERT_NE(map, nullptr);
    EXPECT_TRUE(map->blocked(0, 0) && map->blocked(3, 0) && !map->blocked(4, 0) && map->blocked(5, 0));
    EXPECT_FALSE(map->blocked(5, 1));
    EXPECT_TRUE(map->blocked(6, 1));  // off the map
    EXPECT_NE(u.begin(5000, 2, 0.1, 0), "");
    EXPECT_NE(u.begin(2, 2, 0, 0), "");
    EXPECT_NE(u.begin(2, 2, 0.1, -1), "");
}
