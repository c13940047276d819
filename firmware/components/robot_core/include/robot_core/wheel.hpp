// One wheel: speed from encoder deltas, a PID with feedforward, duty to the motor.
#pragma once

#include <cmath>
#include <cstdint>

#include "robot_core/config.hpp"
#include "robot_core/hal.hpp"
#include "robot_core/pid.hpp"

namespace robot {

class Wheel {
public:
    Wheel(const RobotConfig& cfg, MotorOutput& motor, Encoder& encoder);

    void set_target(double rad_s);          // clamped to +-max_wheel_speed
    double target() const { return target_; }
    double setpoint() const { return setpoint_; }  // the ramped target the PID chases
    double speed() const { return speed_; } // measured, wheel rad/s
    double motor_speed() const { return speed_ / cfg_.gear_ratio; }  // motor-shaft rad/s
    double duty() const { return duty_; }
    bool still() const { return std::fabs(speed_) <= kStillSpeed; }  // under a pulse a period
    // Read the encoder, update the measured speed; returns the tick delta (for odometry).
    int64_t sense(double dt);
    // Run the PID for the current target and drive the motor.
    void actuate(double dt);
    void stop();                            // target 0 at once, PID reset, motor off (brake)
    void set_gains(const PidGains& g) { pid_.set_gains(g.kp, g.ki, g.kd); }
    // selfTest: this duty straight to the motor, no PID (0 lets it run down, counting on
    // in the direction it was driven).
    void drive_open(double duty);
    int64_t ticks() const { return last_delta_; }  // counted over the last period
    bool knows_direction() const { return encoder_.knows_direction(); }

private:
    double feedforward() const;             // percent
    void ramp(double dt);                   // move the setpoint towards the target

    const RobotConfig& cfg_;
    MotorOutput& motor_;
    Encoder& encoder_;
    Pid pid_;
    int64_t last_count_;
    int64_t last_delta_ = 0;
    double target_ = 0.0;
    double setpoint_ = 0.0;
    double speed_ = 0.0;
    double duty_ = 0.0;
    int drive_sign_ = 0;                    // direction the PID's output is limited to
    int direction_ = 1;                     // the way the encoder's pulses are counted
    // wheel rad/s: about one pulse a period; slower counts as still, for a reversal
    static constexpr double kStillSpeed = 0.1;
};

}  // namespace robot
