// The L298N inputs get what the thesis firmware gave them: inverted 13-bit LEDC PWM on the
// input of the driven direction, duty 0 (held high) on the other, both high when stopped.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "fixture.hpp"
#include "robot_core/bridge.hpp"
#include "robot_core/single_channel_encoder.hpp"

using robot::BridgeConfig;
using robot::bridge_duty;

TEST(Bridge, ThesisDefaultsInvertAndPutThePwmOnTheDrivenInput) {
    const BridgeConfig thesis;
    auto fwd = bridge_duty(0.25, thesis);
    EXPECT_EQ(fwd.in1, 2048u);
    EXPECT_EQ(fwd.in2, 0u);
    EXPECT_TRUE(fwd.invert);
    EXPECT_DOUBLE_EQ(fwd.high_in1(), 0.75);  // inverted: low for the duty
    EXPECT_DOUBLE_EQ(fwd.high_in2(), 1.0);   // duty 0, inverted: held high
    auto back = bridge_duty(-1.0, thesis);
    EXPECT_EQ(back.in1, 0u);
    EXPECT_EQ(back.in2, 8192u);              // the thesis's full scale
    auto stop = bridge_duty(0.0, thesis);
    EXPECT_DOUBLE_EQ(stop.high_in1(), 1.0);  // both high: the L298N brakes
    EXPECT_DOUBLE_EQ(stop.high_in2(), 1.0);
    EXPECT_EQ(bridge_duty(std::nan(""), thesis).in1, 0u);
}

TEST(Bridge, ReversedSwapsTheInputsAndNonInvertedHoldsThemLow) {
    auto rev = bridge_duty(0.5, BridgeConfig{true, true});
    EXPECT_EQ(rev.in1, 0u);
    EXPECT_EQ(rev.in2, 4096u);
    auto plain = bridge_duty(0.0, BridgeConfig{false, false});
    EXPECT_DOUBLE_EQ(plain.high_in1(), 0.0);
    EXPECT_DOUBLE_EQ(plain.high_in2(), 0.0);
    // the motor voltage has the opposite sign for the same command either way
    EXPECT_LT(robot::bridge_voltage(bridge_duty(0.5, BridgeConfig{true, false}), 10.0), 0.0);
    EXPECT_GT(robot::bridge_voltage(bridge_duty(0.5, BridgeConfig{false, false}), 10.0), 0.0);
}

namespace {
// The thesis's MotorController: sign +1 puts the PID duty on its first channel, -1 on its
// second, 0 writes 0 to both; every channel output_invert = 1.
struct ThesisPins {
    int first_duty_positive, second_duty_positive;  // 1 if that channel carries PWM
};
ThesisPins thesis_pins(int sign) { return {sign > 0, sign < 0}; }

void expect_like_thesis(const robot::BridgeDuty& b, int sign, const std::string& what) {
    const ThesisPins t = thesis_pins(sign);
    EXPECT_TRUE(b.invert) << what;
    EXPECT_EQ(b.in1 > 0, t.first_duty_positive == 1) << what;
    EXPECT_EQ(b.in2 > 0, t.second_duty_positive == 1) << what;
}
}  // namespace

TEST(Bridge, EveryDriveCommandGivesTheThesisPinsOnGpio22_21_18_19) {
    // thesis System: forward (+,+), backwards (-,-), turnLeft (+,-), turnRight (-,+) for its
    // motor on GPIO 22/21 and its motor on GPIO 18/19. turnLeft drives the 22/21 motor
    // forward, so that motor is the right wheel: pathbot's right motor is on 22/21.
    struct Case {
        const char* cmd;
        int m22, m18;
    } cases[] = {{"forward", 1, 1}, {"backwards", -1, -1}, {"turnLeft", 1, -1},
                 {"turnRight", -1, 1}, {"noMovment", 0, 0}};
    for (const auto& c : cases) {
        SimRobot r;
        r.cmd("setDeadman 0");
        ASSERT_EQ(r.cmd(c.cmd), "ok");
        r.run_ms(800);
        expect_like_thesis(r.world.right_motor.bridge(), c.m22, std::string(c.cmd) + " GPIO 22/21");
        expect_like_thesis(r.world.left_motor.bridge(), c.m18, std::string(c.cmd) + " GPIO 18/19");
    }
}

TEST(SingleChannelEncoder, CountsPulsesSignedByTheDrivenDirection) {
    sim::SimPulses pulses(14);
    robot::SingleChannelEncoder enc(pulses);
    pulses.turn(2 * robot::kPi);  // one motor turn forward: 14 falling edges
    EXPECT_EQ(enc.count(), 14);
    enc.direction_hint(-1);
    pulses.turn(-2 * robot::kPi);
    EXPECT_EQ(enc.count(), 0);
}

TEST(Odometry, ThesisRobotDrivesTheDistanceItReports) {
    // 700 counts per wheel turn, as the thesis counted them: odometry matches the truth
    SimRobot r;
    r.cmd("setDeadman 0");
    r.cmd("forward");
    r.run_ms(3000);
    r.cmd("noMovment");
    r.run_ms(1000);
    const double odo = r.bot.pose().x, truth = r.world.true_pose().x;
    ASSERT_GT(truth, 0.3);
    EXPECT_NEAR(odo / truth, 1.0, 0.01);
}
