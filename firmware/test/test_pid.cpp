#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "robot_core/config.hpp"
#include "robot_core/pid.hpp"

using robot::Pid;

namespace {
// A first-order plant: y' = (gain * u - y) / tau.
struct Plant {
    double y = 0, gain = 0.2, tau = 0.08;
    void step(double u, double dt) { y += (gain * u - y) * (1 - std::exp(-dt / tau)); }
};
}  // namespace

TEST(Pid, StepResponseSettles) {
    Pid pid(2.0, 10.0, 0.1, -100, 100);
    Plant plant;
    const double dt = 0.1;
    for (int i = 0; i < 40; ++i) plant.step(pid.update(10.0, plant.y, dt, 10.0 / 0.2 * 0.9), dt);
    EXPECT_NEAR(plant.y, 10.0, 0.2);
    // and it stays there
    for (int i = 0; i < 20; ++i) plant.step(pid.update(10.0, plant.y, dt, 10.0 / 0.2 * 0.9), dt);
    EXPECT_NEAR(plant.y, 10.0, 0.2);
}

TEST(Pid, IntegralRemovesSteadyStateError) {
    Pid pid(1.0, 5.0, 0.0, -100, 100);
    Plant plant;
    for (int i = 0; i < 300; ++i) plant.step(pid.update(5.0, plant.y, 0.1), 0.1);
    EXPECT_NEAR(plant.y, 5.0, 0.05);
}

TEST(Pid, OutputClampedAndNoWindup) {
    Pid pid(1.0, 10.0, 0.0, -1.0, 1.0);
    // an unreachable setpoint keeps the output saturated for a long time
    for (int i = 0; i < 1000; ++i) {
        const double u = pid.update(100.0, 0.0, 0.1);
        EXPECT_LE(u, 1.0);
    }
    EXPECT_LT(pid.integral(), 2.0);
    // when the setpoint drops below the measurement the output reverses at once
    const double u = pid.update(0.0, 1.0, 0.1);
    EXPECT_LT(u, 0.0);
}

TEST(Pid, NoDerivativeKickOnSetpointStep) {
    Pid with_d(0.0, 0.0, 10.0, -1e9, 1e9);
    with_d.update(0.0, 0.0, 0.1);
    EXPECT_DOUBLE_EQ(with_d.update(50.0, 0.0, 0.1), 0.0);  // setpoint jumped, measurement did not
    EXPECT_LT(with_d.update(50.0, 1.0, 0.1), 0.0);          // the measurement rising damps
}

TEST(Pid, ResetClearsState) {
    Pid pid(0.0, 1.0, 1.0, -10, 10);
    pid.update(5.0, 0.0, 1.0);
    EXPECT_GT(pid.integral(), 0.0);
    pid.reset();
    EXPECT_EQ(pid.integral(), 0.0);
    Pid d_only(0.0, 0.0, 1.0, -10, 10);
    d_only.update(0.0, 0.0, 0.1);
    d_only.reset();
    EXPECT_DOUBLE_EQ(d_only.update(0.0, 3.0, 0.1), 0.0);  // no derivative from before the reset
}

namespace {
// The thesis's controller (Listing 11 and MotorController::update), in its own units: the
// error in motor-shaft rad/s, every 100 ms, the output summed into the 13-bit duty.
struct ThesisController {
    double p, i, d;
    int step_ms = 100;
    double last = 0;    // _lastValue (the thesis left it uninitialised; 0 here)
    double duty = 0;    // ledc_get_duty of the active channel
    double calc(double current, double set) {
        const double error = set - current;
        const double der = (error - last) / (step_ms * 0.001);
        const double out = p * error + i * error * step_ms * 0.001 + d * der;
        last = error;
        return out;
    }
    void update(double set, double current) {
        duty = std::clamp(duty + static_cast<double>(static_cast<int>(calc(current, set))), 0.0, 8192.0);
    }
};
}  // namespace

TEST(Pid, ThesisGainsReproduceTheThesisControllerOnMotorShaftSpeeds) {
    const double P = 8, I = 0.1, D = 0.1, dt = 0.1, gear = 0.02;
    const auto g = robot::PidGains::from_thesis(P, I, D, dt, gear);
    Pid pid(g.kp, g.ki, g.kd, -1e9, 1e9);
    ThesisController thesis{P, I, D};
    // setpoint 240 motor rad/s (the thesis's manual 0.8 * 6 wheel rad/s); measured speeds as
    // its 14-pulse encoder reports them (multiples of 2*pi/(14*0.1) = 4.488 rad/s)
    const double set = 240.0, q = 2 * 3.14159265358979 / 1.4;
    const int pulses[] = {0, 3, 10, 22, 35, 46, 52, 54, 53, 54, 53, 53, 54};
    double fraction = 0;  // the thesis's (int) cast drops a fraction each step; keep it here
    for (int n : pulses) {
        const double current = n * q;
        const double increment = thesis.calc(current, set);
        const double whole = static_cast<double>(static_cast<int>(increment));
        fraction += increment - whole;
        thesis.duty = std::clamp(thesis.duty + whole, 0.0, 8192.0);
        const double ours_counts = pid.update(set * gear, current * gear, dt) * 8192.0 / 100.0;
        // ours is the exact sum; the thesis truncated each increment to whole counts
        EXPECT_NEAR(ours_counts, thesis.duty + fraction, 1e-6) << "at " << n << " pulses";
        ASSERT_GT(thesis.duty, 0.0);
        ASSERT_LT(thesis.duty, 8192.0);  // unsaturated: the comparison holds exactly
    }
}

TEST(Pid, ThesisReferenceSaturatesAt8192) {
    ThesisController thesis{8, 0.1, 0.1};
    for (int k = 0; k < 50; ++k) thesis.update(700.0, 0.0);
    EXPECT_EQ(thesis.duty, 8192.0);
}

TEST(Pid, AStalledWheelGetsTheFullDutyAsTheThesisDid) {
    // the thesis's gains on a wheel that never turns: the output reaches 100 %, not a step
    // short of it (the integral stops where the output meets the limit)
    const robot::PidGains g = robot::PidGains::from_thesis(8.0, 0.1, 0.1, 0.1, 0.02);
    robot::Pid pid(g.kp, g.ki, g.kd, 0.0, 100.0);
    double out = 0;
    for (int i = 0; i < 20; ++i) out = pid.update(i == 0 ? 3.0 : 4.8, 0.0, 0.1);
    EXPECT_DOUBLE_EQ(out, 100.0);
    // and it comes off the limit at once when the wheel catches up
    EXPECT_LT(pid.update(4.8, 6.0, 0.1), 100.0);
}
