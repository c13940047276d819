#include "sim_hal.hpp"

#include <algorithm>
#include <cmath>

namespace sim {

void SimMotor::set_duty(double duty) { duty_ = std::clamp(duty, -1.0, 1.0); }

double SimMotor::advance(double dt, std::mt19937& rng) {
    const double volts = duty_ * (p_.supply_v - p_.bridge_drop_v);
    double target = 0.0;
    if (std::fabs(volts) > p_.friction_v)
        target = (volts > 0 ? 1.0 : -1.0) * p_.speed_per_volt * (std::fabs(volts) - p_.friction_v);
    std::normal_distribution<double> noise(0.0, p_.noise);
    target *= 1.0 + noise(rng);
    const double before = omega_;
    omega_ += (target - omega_) * (1.0 - std::exp(-dt / p_.time_constant));
    return 0.5 * (before + omega_) * dt;
}

int64_t SimEncoder::count() {
    return static_cast<int64_t>(std::floor(angle_ / (2.0 * 3.14159265358979323846) * ticks_));
}

SimWorld::SimWorld(const robot::RobotConfig& cfg, MotorParams p, uint32_t seed)
    : left_motor(p), right_motor(p), left_encoder(cfg.ticks_per_rev),
      right_encoder(cfg.ticks_per_rev), cfg_(cfg), p_(p), rng_(seed) {}

void SimWorld::advance(uint64_t dt_us) {
    std::normal_distribution<double> slip(0.0, p_.slip);
    while (dt_us > 0) {
        const uint64_t step = std::min<uint64_t>(dt_us, 1000);
        const double dt = static_cast<double>(step) * 1e-6;
        const double al = left_motor.advance(dt, rng_);
        const double ar = right_motor.advance(dt, rng_);
        left_encoder.turn(al);
        right_encoder.turn(ar);
        const double dl = al * cfg_.wheel_radius_m * (1.0 + slip(rng_));
        const double dr = ar * cfg_.wheel_radius_m * (1.0 + slip(rng_));
        pose_ = robot::integrate_arc(pose_, dl, dr, cfg_.track_width_m);
        clock.advance_us(step);
        dt_us -= step;
    }
}

}  // namespace sim
