#include "robot_core/wheel_test.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "robot_core/kinematics.hpp"
#include "robot_core/protocol.hpp"

namespace robot {

namespace {

std::string num(double v) { return fmt_digits(std::fabs(v) < 5e-6 ? 0.0 : v, 5); }

}  // namespace

bool StepTest::step(Wheel& left, Wheel& right, double dt) {
    if (t_ >= ms_ * 1e-3 - 1e-9) return false;
    Wheel& tested = wheel_ == 0 ? left : right;
    Wheel& other = wheel_ == 0 ? right : left;
    tested.set_target(speed_);
    other.set_target(0.0);
    tested.actuate(dt);
    other.actuate(dt);
    samples_.push_back({t_, tested.setpoint(), tested.speed(), tested.duty()});
    t_ += dt;
    return true;
}

// stepTest L|R SPEED MS samples=T,SETPOINT,SPEED,DUTY;... (seconds, wheel rad/s, duty -1..1)
std::string StepTest::result() const {
    std::string out = std::string("stepTest ") + (wheel_ == 0 ? "L " : "R ") + num(speed_) + " " +
                      std::to_string(ms_) + " samples=";
    for (std::size_t i = 0; i < samples_.size(); ++i) {
        const Sample& s = samples_[i];
        out += (i ? ";" : "") + num(s.t) + "," + num(s.setpoint) + "," + num(s.speed) + "," + num(s.duty);
    }
    return out;
}

bool SelfTest::step(Wheel& left, Wheel& right, double dt) {
    Wheel* wheels[2] = {&left, &right};
    measured_[0] = left.knows_direction();
    measured_[1] = right.knows_direction();
    if (started_) phases_[phase_].ticks += wheels[phase_ / 2]->ticks();  // the last period's
    started_ = true;
    const double phase_s = kDriveS + kPauseS;
    if (t_ >= phase_s - 1e-9) {
        t_ = 0.0;
        if (++phase_ >= 4) {
            phase_ = 3;
            return false;
        }
    }
    Wheel& w = *wheels[phase_ / 2];
    const double sign = phase_ % 2 == 0 ? 1.0 : -1.0;
    const bool driving = t_ < kDriveS - 1e-9;
    w.drive_open(driving ? sign * kDuty : 0.0);
    if (driving) phases_[phase_].seconds += dt;
    wheels[1 - phase_ / 2]->drive_open(0.0);
    t_ += dt;
    return true;
}

// selfTest L pulses=F,B dir=ok|reversed|driven|none ppr=N R ...: per wheel, the pulses counted
// forward and backward, which way the count went, and the pulses a motor turn estimated
// from the no-load speed at kDuty (feedforward's static_duty and full_duty_speed).
std::string SelfTest::result() const {
    const double wheel_speed = std::max(0.0, (kDuty - cfg_.static_duty) / (1.0 - cfg_.static_duty)) *
                               cfg_.full_duty_speed;
    std::string out = "selfTest";
    for (int w = 0; w < 2; ++w) {
        const Phase& f = phases_[2 * w];
        const Phase& b = phases_[2 * w + 1];
        const char* dir = f.ticks == 0 && b.ticks == 0 ? "none"
                        : !measured_[w]                ? "driven"
                        : f.ticks > 0 && b.ticks < 0   ? "ok"
                        : f.ticks < 0 && b.ticks > 0   ? "reversed"
                                                       : "unclear";
        const double turns = wheel_speed / cfg_.gear_ratio * (f.seconds + b.seconds) / (2.0 * kPi);
        const double ppr = turns > 0 ? (std::llabs(f.ticks) + std::llabs(b.ticks)) / turns : 0.0;
        out += std::string(w == 0 ? " L" : " R") + " pulses=" + std::to_string(f.ticks) + "," +
               std::to_string(b.ticks) + " dir=" + dir + " ppr=" + num(ppr);
    }
    return out + " configured_ppr=" + std::to_string(cfg_.encoder_pulses);
}

}  // namespace robot
