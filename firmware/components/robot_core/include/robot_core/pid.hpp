// A PID controller on one wheel's speed: derivative on the measurement, clamped output,
// conditional integration against windup, and a feedforward term from the caller.
#pragma once

namespace robot {

class Pid {
public:
    Pid(double kp, double ki, double kd, double out_min, double out_max)
        : kp_(kp), ki_(ki), kd_(kd), min_(out_min), max_(out_max) {}

    // One step: setpoint and measurement in the same unit, dt in seconds (> 0).
    // feedforward is added before clamping; the integral only grows while the output is
    // not saturated in the direction the error pushes it.
    double update(double setpoint, double measurement, double dt, double feedforward = 0.0);
    void reset();
    void set_gains(double kp, double ki, double kd) { kp_ = kp; ki_ = ki; kd_ = kd; }
    void set_limits(double out_min, double out_max) { min_ = out_min; max_ = out_max; }
    double integral() const { return integral_; }

private:
    double kp_, ki_, kd_, min_, max_;
    double integral_ = 0.0;
    double last_measurement_ = 0.0;
    bool has_last_ = false;
};

}  // namespace robot
