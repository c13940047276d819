#include "sim_hal.hpp"

#include <algorithm>
#include <cmath>

namespace sim {

namespace {
constexpr double kTwoPi = 2.0 * 3.14159265358979323846;
}

int lead_sign(const robot::BridgeConfig& b) { return (b.invert ? -1 : 1) * (b.reversed ? -1 : 1); }

double SimMotor::volts() const {
    return lead_ * robot::bridge_voltage(bridge(), bridge_supply());
}

double SimMotor::bridge_supply() const {
    return std::max(0.0, (pack_ ? pack_->terminal() : p_.pack_v) - p_.bridge_drop_v);
}

// The winding current, (|V| - back-EMF) / R, flows from the pack for the PWM's on-share.
double SimMotor::supply_amps() const {
    const double v = std::fabs(volts()), full = bridge_supply();
    if (v <= 0.0 || full <= 0.0) return 0.0;
    const double emf = std::fabs(omega_) / p_.motor_rad_per_volt;
    return std::max(0.0, v - emf) / p_.armature_ohm * (v / full);
}

SimBattery::SimBattery(PackParams p) : p_(p) { terminal_ = open_circuit() - p_.idle_a * p_.internal_ohm; }

double SimBattery::open_circuit() const { return p_.cells * robot::cell_volts(100.0 * soc_.load()); }

void SimBattery::set_open_circuit(double v) {
    const double cell = v / p_.cells;
    soc_ = robot::cell_percent(cell) / 100.0;
    terminal_ = open_circuit() - current_.load() * p_.internal_ohm;
}

void SimBattery::step(double amps, double dt) {
    const double soc = soc_.load() - amps * dt / 3600.0 / p_.capacity_ah;
    soc_ = std::max(0.0, soc);
    current_ = amps;
    terminal_ = std::max(0.0, open_circuit() - amps * p_.internal_ohm);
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
    signed_.store(static_cast<int64_t>(after));
}

robot::BridgeConfig left_bridge(const robot::RobotConfig& cfg) {
    return {cfg.pwm_invert, cfg.left_reversed};
}

robot::BridgeConfig right_bridge(const robot::RobotConfig& cfg) {
    return {cfg.pwm_invert, cfg.right_reversed};
}

SimWorld::SimWorld(const robot::RobotConfig& cfg, MotorParams p, uint32_t seed, WheelErrors errors)
    : left_motor(p, left_bridge(cfg), cfg.gear_ratio, &battery),
      right_motor(p, right_bridge(cfg), cfg.gear_ratio, &battery),
      left_pulses(cfg.encoder_pulses), right_pulses(cfg.encoder_pulses),
      lidar(LidarParams{}, seed + 7), errors(errors), cfg_(cfg), p_(p),
      rng_(seed) {}

void SimWorld::advance(uint64_t dt_us) {
    std::normal_distribution<double> slip(0.0, p_.slip);
    while (dt_us > 0) {
        const uint64_t step = std::min<uint64_t>(dt_us, 1000);
        const double dt = static_cast<double>(step) * 1e-6;
        const double ml = left_motor.advance(dt, rng_);
        const double mr = right_motor.advance(dt, rng_);
        battery.step(PackParams{}.idle_a + left_motor.supply_amps() + right_motor.supply_amps(), dt);
        turn_encoders(ml, mr);
        const double lose = 1.0 - faults.slip.load();  // simFault slip: the floor gives way
        const double dl = ml * cfg_.gear_ratio * cfg_.wheel_radius_left_m * errors.radius[0] *
                          faults.radius[0].load() * lose * (1.0 + slip(rng_));
        const double dr = mr * cfg_.gear_ratio * cfg_.wheel_radius_right_m * errors.radius[1] *
                          faults.radius[1].load() * lose * (1.0 + slip(rng_));
        {
            std::lock_guard<std::mutex> lock(pose_mutex_);
            const double track = cfg_.track_width_m * errors.track * faults.track.load();
            const robot::Pose next = robot::integrate_arc(pose_, dl, dr, track);
            // standing still neither touches anything new nor ends a contact
            double turned = 0.0;
            if (dl != 0.0 || dr != 0.0) {
                const bool hits = world_ != nullptr && world_->disc_hits(next.x, next.y, radius_);
                if (hits && !touching_) ++collisions_;
                touching_ = hits;
                if (!hits) {  // against a wall the wheels slip; the body stays
                    turned = robot::normalize_angle(next.theta - pose_.theta);
                    pose_ = next;
                }
            }
            gyro.turn(turned, dt);
        }
        clock.advance_us(step);
        {
            std::lock_guard<std::mutex> lock(pose_mutex_);
            lidar.advance(clock.now_us(), pose_, world_.get(), faults.lidar_stopped.load(),
                          faults.lidar_noise.load());
        }
        dt_us -= step;
    }
}

// What the encoders see of the shafts' turns: nothing when dead, the other way round when
// reversed (only the two-channel encoder can tell; channel A counts edges either way).
void SimWorld::turn_encoders(double ml, double mr) {
    const double m[2] = {ml, mr};
    SimPulses* pulses[2] = {&left_pulses, &right_pulses};
    for (int i = 0; i < 2; ++i)
        if (!faults.dead[i].load()) pulses[i]->turn(faults.reversed[i].load() ? -m[i] : m[i]);
}

void SimFaults::clear() {
    for (int i = 0; i < 2; ++i) {
        dead[i] = false;
        reversed[i] = false;
        radius[i] = 1.0;
    }
    track = 1.0;
    slip = 0.0;
    lidar_stopped = false;
    lidar_noise = false;
}

void SimGyro::turn(double dtheta, double dt) {
    std::lock_guard<std::mutex> lock(mutex_);
    turned_ += dtheta;
    elapsed_ += dt;
}

bool SimGyro::rate(double& rad_s) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (elapsed_ <= 0.0) return false;
    std::normal_distribution<double> n(0.0, noise_);
    rad_s = turned_ / elapsed_ + bias_ + n(rng_);
    turned_ = elapsed_ = 0.0;
    return true;
}

bool SimPositionFix::take(uint64_t now_us, double& x, double& y, double& theta) {
    if (interval_us_ == 0 || now_us < next_us_) return false;
    next_us_ = now_us + interval_us_;
    std::normal_distribution<double> noise(0.0, sigma_);
    const robot::Pose p = world_.true_pose();
    x = p.x + (sigma_ > 0 ? noise(rng_) : 0.0);
    y = p.y + (sigma_ > 0 ? noise(rng_) : 0.0);
    theta = p.theta + (sigma_ > 0 ? noise(rng_) / 0.5 : 0.0);
    ++fixes_;
    return true;
}

}  // namespace sim
