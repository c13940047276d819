#include "sim_hal.hpp"

#include <algorithm>
#include <cmath>

namespace sim {

namespace {
constexpr double kTwoPi = 2.0 * 3.14159265358979323846;
}

int lead_sign(const robot::BridgeConfig& b) { return (b.invert ? -1 : 1) * (b.reversed ? -1 : 1); }

double SimMotor::volts() const {
    return lead_ * robot::bridge_voltage(bridge(), p_.pack_v - p_.bridge_drop_v);
}

double SimMotor::advance(double dt, std::mt19937& rng) {
    const double v = volts();
    double target = 0.0;
    if (std::fabs(v) > p_.friction_v)
        target = (v > 0 ? 1.0 : -1.0) * p_.motor_rad_per_volt * (std::fabs(v) - p_.friction_v);
    std::normal_distribution<double> noise(0.0, p_.noise);
    target *= 1.0 + noise(rng);
    const double before = omega_;
    omega_ += (target - omega_) * (1.0 - std::exp(-dt / p_.time_constant));
    return 0.5 * (before + omega_) * dt;
}

void SimPulses::turn(double motor_radians) {
    const double before = std::floor(angle_ / kTwoPi * ppr_);
    angle_ += motor_radians;
    const double after = std::floor(angle_ / kTwoPi * ppr_);
    pulses_ += static_cast<int64_t>(std::fabs(after - before));
}

robot::BridgeConfig left_bridge(const robot::RobotConfig& cfg) {
    return {cfg.pwm_invert, cfg.left_reversed};
}

robot::BridgeConfig right_bridge(const robot::RobotConfig& cfg) {
    return {cfg.pwm_invert, cfg.right_reversed};
}

SimWorld::SimWorld(const robot::RobotConfig& cfg, MotorParams p, uint32_t seed)
    : left_motor(p, left_bridge(cfg), cfg.gear_ratio), right_motor(p, right_bridge(cfg), cfg.gear_ratio),
      left_pulses(cfg.encoder_pulses), right_pulses(cfg.encoder_pulses), cfg_(cfg), p_(p),
      rng_(seed) {}

void SimWorld::advance(uint64_t dt_us) {
    std::normal_distribution<double> slip(0.0, p_.slip);
    while (dt_us > 0) {
        const uint64_t step = std::min<uint64_t>(dt_us, 1000);
        const double dt = static_cast<double>(step) * 1e-6;
        const double ml = left_motor.advance(dt, rng_);
        const double mr = right_motor.advance(dt, rng_);
        left_pulses.turn(ml);
        right_pulses.turn(mr);
        const double dl = ml * cfg_.gear_ratio * cfg_.wheel_radius_m * (1.0 + slip(rng_));
        const double dr = mr * cfg_.gear_ratio * cfg_.wheel_radius_m * (1.0 + slip(rng_));
        {
            std::lock_guard<std::mutex> lock(pose_mutex_);
            pose_ = robot::integrate_arc(pose_, dl, dr, cfg_.track_width_m);
        }
        clock.advance_us(step);
        dt_us -= step;
    }
}

}  // namespace sim
