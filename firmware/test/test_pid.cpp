#include <gtest/gtest.h>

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

TEST(Pid, SeedGainsReproduceTheSeedsIncrementalController) {
    // the seed: duty_counts += P*e + I*e*dt + D*(e - e_prev)/dt, every 100 ms
    const double P = 8, I = 0.1, D = 0.1, dt = 0.1;
    const auto g = robot::PidGains::from_seed(P, I, D, dt);
    Pid pid(g.kp, g.ki, g.kd, -1e9, 1e9);
    double counts = 0, e_prev = 0;
    const double errors[] = {5, 4, 2.5, -1, 0.5, 0, 3};
    for (double e : errors) {
        counts += P * e + I * e * dt + D * (e - e_prev) / dt;
        e_prev = e;
        EXPECT_NEAR(pid.update(e, 0.0, dt), counts * 100.0 / 8191.0, 1e-9);
    }
}
