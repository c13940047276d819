// The wheel fault detectors: each fault after fault_ms, none on a healthy robot.
#include <gtest/gtest.h>

#include <string>

#include "fixture.hpp"
#include "robot_core/fault_detector.hpp"

using robot::FaultDetector;
using robot::RobotConfig;
using robot::WheelFault;

namespace {

// Feeds the detector `ms` of one condition in 100 ms periods; the first fault seen, and when.
std::pair<WheelFault, int> feed(FaultDetector& d, const RobotConfig& cfg, double setpoint, double speed,
                                double duty, int64_t ticks, int ms) {
    for (int t = 100; t <= ms; t += 100) {
        const WheelFault f = d.step(cfg, setpoint, speed, duty, ticks, 0.1);
        if (f != WheelFault::None) return {f, t};
    }
    return {WheelFault::None, ms};
}

}  // namespace

TEST(FaultDetector, DeadEncoderAfterFaultMsOfHardDriveWithoutPulses) {
    RobotConfig cfg;
    FaultDetector d;
    EXPECT_EQ(feed(d, cfg, 6.0, 0.0, 0.39, 0, 2000).first, WheelFault::None);  // below the duty threshold
    const auto [f, at] = feed(d, cfg, 6.0, 0.0, 0.9, 0, 2000);
    EXPECT_EQ(f, WheelFault::EncoderDead);
    EXPECT_EQ(at, 500);
}

TEST(FaultDetector, APulseResetsTheDeadTimer) {
    RobotConfig cfg;
    FaultDetector d;
    for (int i = 0; i < 20; ++i) {
        EXPECT_EQ(feed(d, cfg, 6.0, 0.0, 0.9, 0, 400).first, WheelFault::None);
        EXPECT_EQ(d.step(cfg, 6.0, 0.1, 0.9, 1, 0.1), WheelFault::None);
    }
}

TEST(FaultDetector, ReversedWhenTheCountRunsAgainstTheSetpoint) {
    RobotConfig cfg;
    FaultDetector d;
    EXPECT_EQ(feed(d, cfg, 6.0, -0.5, 0.5, -3, 2000).first, WheelFault::None);  // under reverse_speed
    EXPECT_EQ(feed(d, cfg, 6.0, -4.0, 1.0, -40, 2000).first, WheelFault::Reversed);
    FaultDetector back;
    EXPECT_EQ(feed(back, cfg, -6.0, 4.0, -1.0, 40, 2000).first, WheelFault::Reversed);
}

TEST(FaultDetector, RunawayWhenFarFasterThanTheSetpoint) {
    RobotConfig cfg;
    FaultDetector d;
    EXPECT_EQ(feed(d, cfg, 6.0, 9.9, 1.0, 100, 2000).first, WheelFault::None);  // within the margin
    const auto [f, at] = feed(d, cfg, 0.0, 12.0, 0.0, 130, 2000);  // stopped, yet spinning
    EXPECT_EQ(f, WheelFault::Runaway);
    EXPECT_EQ(at, 500);
}

TEST(FaultDetector, AHealthyRobotNeverFaults) {
    SimRobot r;
    const char* moves[] = {"forward", "backwards", "turnLeft", "turnRight", "setSpeed 15 -15", "setSpeed -15 15"};
    for (int round = 0; round < 3; ++round)
        for (const char* m : moves) {
            for (int i = 0; i < 15; ++i) {
                ASSERT_EQ(r.cmd(m), "ok") << m;
                r.run_ms(100);
            }
            r.cmd("stop");
            r.run_ms(300);
        }
    EXPECT_EQ(r.bot.fault(), WheelFault::None);
    for (const char* step : {"stepTest L 15 2000", "stepTest R -15 2000", "stepTest L 0.5 1000"}) {
        ASSERT_EQ(r.cmd(step), "ok");
        r.run_ms(2100);
        EXPECT_EQ(r.bot.fault(), WheelFault::None) << step << " " << r.cmd("getStatus");
    }
}

TEST(FaultDetector, ARobotWithADeadEncoderStopsAndRefusesToMoveUntilCleared) {
    SimRobot r;
    r.world.faults.dead[1] = true;
    r.cmd("setDeadman 0");
    r.cmd("forward");
    r.run_ms(1500);
    EXPECT_EQ(r.bot.fault(), WheelFault::EncoderDead);
    EXPECT_EQ(r.bot.state(), robot::State::Fault);
    EXPECT_EQ(std::string(r.bot.reason()), "encoder_dead_right");
    EXPECT_EQ(r.bot.left().duty(), 0.0);
    EXPECT_EQ(r.bot.right().duty(), 0.0);
    EXPECT_EQ(r.cmd("forward"), "error fault: encoder_dead_right (check the wheel, then clearFault)");
    EXPECT_EQ(r.cmd("noMovment"), "ok");  // stopping is always allowed
    r.world.faults.dead[1] = false;
    EXPECT_EQ(r.cmd("clearFault"), "ok");
    EXPECT_EQ(r.cmd("clearFault"), "error no fault");
    EXPECT_EQ(r.cmd("forward"), "ok");
}
