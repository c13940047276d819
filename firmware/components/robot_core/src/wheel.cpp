#include "robot_core/wheel.hpp"

#include <algorithm>
#include <cmath>

#include "robot_core/kinematics.hpp"

namespace robot {

Wheel::Wheel(const RobotConfig& cfg, MotorOutput& motor, Encoder& encoder)
    : cfg_(cfg), motor_(motor), encoder_(encoder),
      pid_(cfg.pid.kp, cfg.pid.ki, cfg.pid.kd, -100.0, 100.0), last_count_(encoder.count()) {}

void Wheel::set_target(double rad_s) {
    if (!(rad_s == rad_s)) rad_s = 0.0;
    target_ = std::clamp(rad_s, -cfg_.max_wheel_speed, cfg_.max_wheel_speed);
}

// A channel-A encoder cannot tell the way the wheel turns, only the way it is driven; so a
// reversal waits at zero until the wheel is still, and no pulse is counted the wrong way.
void Wheel::ramp(double dt) {
    const double step = cfg_.max_wheel_accel > 0 ? cfg_.max_wheel_accel * dt : 1e9;
    double goal = target_;
    const bool reverses = goal != 0.0 && (goal > 0) != (direction_ > 0);
    if (reverses && (std::fabs(setpoint_) >= cfg_.deadband || std::fabs(speed_) > kStillSpeed)) goal = 0.0;
    setpoint_ += std::clamp(goal - setpoint_, -step, step);
    if (std::fabs(setpoint_) >= cfg_.deadband) {
        direction_ = setpoint_ > 0 ? 1 : -1;
        encoder_.direction_hint(direction_);
    }
}

int64_t Wheel::sense(double dt) {
    const int64_t now = encoder_.count();
    const int64_t delta = now - last_count_;
    last_count_ = now;
    last_delta_ = delta;
    if (dt > 0) speed_ = static_cast<double>(delta) * 2.0 * kPi / cfg_.ticks_per_rev() / dt;
    return delta;
}

void Wheel::actuate(double dt) {
    ramp(dt);
    if (std::fabs(setpoint_) < cfg_.deadband) {
        if (duty_ != 0.0) pid_.reset();
        duty_ = 0.0;
        motor_.set_duty(0.0);
        return;
    }
    // As the thesis did, the duty only ever drives in the target's direction (0..100 %):
    // a wheel above its setpoint coasts and brakes down, it is never driven backwards.
    const int sign = setpoint_ > 0 ? 1 : -1;
    if (sign != drive_sign_) {
        pid_.reset();
        pid_.set_limits(sign > 0 ? 0.0 : -100.0, sign > 0 ? 100.0 : 0.0);
        drive_sign_ = sign;
    }
    const double percent = pid_.update(setpoint_, speed_, dt, feedforward());
    duty_ = percent / 100.0;
    motor_.set_duty(duty_);
}

double Wheel::feedforward() const {
    if (!cfg_.feedforward) return 0.0;
    // the duty that overcomes friction plus a share proportional to speed
    const double sign = setpoint_ > 0 ? 1.0 : -1.0;
    return 100.0 * sign * (cfg_.static_duty +
        (1.0 - cfg_.static_duty) * std::fabs(setpoint_) / cfg_.full_duty_speed);
}

void Wheel::drive_open(double duty) {
    target_ = setpoint_ = 0.0;
    pid_.reset();
    drive_sign_ = 0;
    if (duty != 0.0) {
        direction_ = duty > 0 ? 1 : -1;
        encoder_.direction_hint(direction_);
    }
    duty_ = std::clamp(duty, -1.0, 1.0);
    motor_.set_duty(duty_);
}

void Wheel::stop() {
    target_ = 0.0;
    setpoint_ = 0.0;
    duty_ = 0.0;
    pid_.reset();
    motor_.set_duty(0.0);
}

}  // namespace robot
