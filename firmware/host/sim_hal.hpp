// robot-sim's hardware: two geared DC motors behind an L298N, quadrature encoders, and the
// robot body they move. Time is simulated; it advances only through SimWorld::advance().
#pragma once

#include <cstdint>
#include <random>

#include "robot_core/config.hpp"
#include "robot_core/hal.hpp"
#include "robot_core/odometry.hpp"

namespace sim {

struct MotorParams {
    double supply_v = 7.4;        // battery
    double bridge_drop_v = 1.4;   // L298N saturation drop at load
    double speed_per_volt = 3.0;  // rad/s at the wheel per volt above friction (geared)
    double friction_v = 0.5;      // below this the motor does not turn
    double time_constant = 0.08;  // s, first-order response
    double noise = 0.01;          // relative speed noise
    double slip = 0.003;          // relative slip of wheel travel on the floor
};

// A first-order DC motor with gear, Coulomb friction and the bridge's duty-to-voltage map.
class SimMotor : public robot::MotorOutput {
public:
    explicit SimMotor(MotorParams p) : p_(p) {}
    void set_duty(double duty) override;
    double duty() const { return duty_; }
    // Advance dt seconds; returns the wheel rotation in radians over that time.
    double advance(double dt, std::mt19937& rng);
    double speed() const { return omega_; }

private:
    MotorParams p_;
    double duty_ = 0.0;
    double omega_ = 0.0;
};

class SimEncoder : public robot::Encoder {
public:
    explicit SimEncoder(int32_t ticks_per_rev) : ticks_(ticks_per_rev) {}
    void turn(double radians) { angle_ += radians; }
    int64_t count() override;

private:
    int32_t ticks_;
    double angle_ = 0.0;
};

class SimClock : public robot::Clock {
public:
    uint64_t now_us() override { return now_us_; }
    void advance_us(uint64_t us) { now_us_ += us; }

private:
    uint64_t now_us_ = 1'000'000;
};

class SimWorld {
public:
    SimWorld(const robot::RobotConfig& cfg, MotorParams p, uint32_t seed);
    // Integrate the physics for dt_us microseconds of simulated time (1 ms sub-steps).
    void advance(uint64_t dt_us);
    const robot::Pose& true_pose() const { return pose_; }
    void set_true_pose(const robot::Pose& p) { pose_ = p; }

    SimMotor left_motor, right_motor;
    SimEncoder left_encoder, right_encoder;
    SimClock clock;

private:
    const robot::RobotConfig& cfg_;
    MotorParams p_;
    std::mt19937 rng_;
    robot::Pose pose_{};
};

}  // namespace sim
