// wheel-step: the step response of one wheel's speed loop on robot-sim's motor model.
// Prints rise time (10-90 %), overshoot, steady-state error and settling time (2 %).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "robot_core/config.hpp"
#include "robot_core/wheel.hpp"
#include "sim_hal.hpp"

namespace {

struct Step {
    double t, speed;
};

[[noreturn]] void usage() {
    std::fprintf(stderr,
                 "usage: wheel-step [--kp K --ki K --kd K | --thesis-pid P I D] [--feedforward|--no-feedforward]\n"
                 "                  [--target RAD_S] [--accel RAD_S2]\n"
                 "                  [--seconds S] [--trace]\n"
                 "  gains in percent of full duty per wheel rad/s (default: the thesis's, converted)\n");
    std::exit(2);
}

std::vector<Step> run(const robot::RobotConfig& cfg, double target, double seconds) {
    sim::MotorParams mp;
    mp.noise = 0.0;
    std::mt19937 rng(1);
    sim::SimMotor motor(mp, sim::left_bridge(cfg), cfg.gear_ratio);
    sim::SimPulses pulses(cfg.encoder_pulses);
    robot::SingleChannelEncoder encoder(pulses);
    robot::Wheel wheel(cfg, motor, encoder);
    wheel.set_target(target);
    std::vector<Step> out;
    const double dt = cfg.period_ms * 1e-3;
    for (int ms = 0; ms < seconds * 1000; ++ms) {
        if (ms % static_cast<int>(cfg.period_ms) == 0) {
            wheel.sense(dt);
            wheel.actuate(dt);
        }
        pulses.turn(motor.advance(1e-3, rng));
        out.push_back({(ms + 1) * 1e-3, motor.wheel_speed()});
    }
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    robot::RobotConfig cfg;
    double target = 4.8, seconds = 6.0;
    bool trace = false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto num = [&]() { if (i + 1 >= argc) usage(); return std::atof(argv[++i]); };
        if (a == "--kp") cfg.pid.kp = num();
        else if (a == "--ki") cfg.pid.ki = num();
        else if (a == "--kd") cfg.pid.kd = num();
        else if (a == "--thesis-pid") {  // P I D in the thesis's form, converted as the robot does
            const double P = num(), I = num(), D = num();
            cfg.pid = robot::PidGains::from_thesis(P, I, D, cfg.period_ms * 1e-3, cfg.gear_ratio);
        }
        else if (a == "--no-feedforward") cfg.feedforward = false;
        else if (a == "--feedforward") cfg.feedforward = true;
        else if (a == "--target") target = num();
        else if (a == "--accel") cfg.max_wheel_accel = num();
        else if (a == "--seconds") seconds = num();
        else if (a == "--trace") trace = true;
        else usage();
    }
    const auto r = run(cfg, target, seconds);
    if (trace)
        for (const auto& s : r) std::printf("%.3f %.4f\n", s.t, s.speed);
    double t10 = -1, t90 = -1, peak = 0, settle = 0;
    for (const auto& s : r) {
        if (t10 < 0 && s.speed >= 0.1 * target) t10 = s.t;
        if (t90 < 0 && s.speed >= 0.9 * target) t90 = s.t;
        peak = std::max(peak, s.speed);
        if (std::fabs(s.speed - target) > 0.02 * target) settle = s.t;
    }
    // steady state: the mean over the last second
    double sum = 0;
    int n = 0;
    for (const auto& s : r) if (s.t > seconds - 1.0) { sum += s.speed; ++n; }
    const double final_speed = n ? sum / n : 0.0;
    double lo = 1e9, hi = -1e9;
    for (const auto& s : r) if (s.t > seconds - 1.0) { lo = std::min(lo, s.speed); hi = std::max(hi, s.speed); }
    std::printf("kp=%.4f ki=%.4f kd=%.4f feedforward=%d accel=%.1f target=%.3f rise_s=%.3f overshoot_pct=%.1f "
                "steady_error_pct=%.2f ripple_pct=%.1f settle_s=%.2f\n",
                cfg.pid.kp, cfg.pid.ki, cfg.pid.kd, cfg.feedforward ? 1 : 0, cfg.max_wheel_accel, target,
                (t10 >= 0 && t90 >= 0) ? t90 - t10 : -1.0, std::max(0.0, (peak - target) / target * 100),
                (final_speed - target) / target * 100, (hi - lo) / target * 100, settle);
    return 0;
}
