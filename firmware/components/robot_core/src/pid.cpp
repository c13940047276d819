#include "robot_core/pid.hpp"

#include <algorithm>

namespace robot {

double Pid::update(double setpoint, double measurement, double dt, double feedforward) {
    if (dt <= 0.0) dt = 1e-3;
    const double error = setpoint - measurement;
    // derivative on the measurement: a setpoint step gives no kick
    const double deriv = has_last_ ? -(measurement - last_measurement_) / dt : 0.0;
    last_measurement_ = measurement;
    has_last_ = true;
    const double unclamped_no_i = feedforward + kp_ * error + kd_ * deriv;
    const double candidate = integral_ + ki_ * error * dt;
    const double out = unclamped_no_i + candidate;
    // conditional integration: the integral grows up to where the output meets its limit and
    // no further (a stalled wheel gets the full duty, as the thesis's did, and no windup)
    if (out > max_ && error > 0) integral_ = std::max(integral_, max_ - unclamped_no_i);
    else if (out < min_ && error < 0) integral_ = std::min(integral_, min_ - unclamped_no_i);
    else integral_ = candidate;
    return std::clamp(unclamped_no_i + integral_, min_, max_);
}

void Pid::reset() {
    integral_ = 0.0;
    has_last_ = false;
    last_measurement_ = 0.0;
}

}  // namespace robot
