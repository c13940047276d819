#include "robot_core/wheel.hpp"

#include <algorithm>
#include <cmath>

#include "robot_core/kinematics.hpp"

namespace robot {

Wheel::Wheel(const RobotConfig& cfg, MotorOutput& motor, Encoder& encoder)
    : cfg_(cfg), motor_(motor), encoder_(encoder),
      pid_(cfg.pid.kp, cfg.pid.ki, cfg.pid.kd, -100.0, 100.0), last_count_(encoder.count()) {}

void Wheel::set_target(double rad_s) {
    target_ = std::clamp(rad_s, -cfg_.max_wheel_speed, cfg_.max_wheel_speed);
}

int64_t Wheel::sense(double dt) {
    const int64_t now = encoder_.count();
    const int64_t delta = now - last_count_;
    last_count_ = now;
    if (dt > 0) speed_ = static_cast<double>(delta) * 2.0 * kPi / cfg_.ticks_per_rev / dt;
    return delta;
}

void Wheel::actuate(double dt) {
    if (std::fabs(target_) < cfg_.deadband) {
        if (duty_ != 0.0) pid_.reset();
        duty_ = 0.0;
        motor_.set_duty(0.0);
        return;
    }
    // Feedforward: the duty that overcomes friction plus a share proportional to speed.
    const double sign = target_ > 0 ? 1.0 : -1.0;
    const double ff = 100.0 * sign * (cfg_.static_duty +
        (1.0 - cfg_.static_duty) * std::fabs(target_) / cfg_.max_wheel_speed);
    const double percent = pid_.update(target_, speed_, dt, ff);
    duty_ = percent / 100.0;
    motor_.set_duty(duty_);
}

void Wheel::stop() {
    target_ = 0.0;
    duty_ = 0.0;
    pid_.reset();
    motor_.set_duty(0.0);
}

}  // namespace robot
