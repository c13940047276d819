#include "robot_core/battery.hpp"

#include <cmath>

namespace robot {

namespace {

// A Li-ion cell at rest: volts, percent of charge (a typical NMC/INR discharge curve).
constexpr double kCurve[][2] = {{3.20, 0},  {3.40, 5},  {3.50, 10}, {3.60, 20}, {3.70, 35},
                                {3.80, 50}, {3.90, 65}, {4.00, 80}, {4.10, 90}, {4.20, 100}};
constexpr std::size_t kPoints = sizeof kCurve / sizeof kCurve[0];

}  // namespace

double cell_volts(double percent) {
    if (!(percent > kCurve[0][1])) return kCurve[0][0];
    for (std::size_t i = 1; i < kPoints; ++i)
        if (percent <= kCurve[i][1])
            return kCurve[i - 1][0] + (percent - kCurve[i - 1][1]) / (kCurve[i][1] - kCurve[i - 1][1]) *
                                          (kCurve[i][0] - kCurve[i - 1][0]);
    return kCurve[kPoints - 1][0];
}

const char* to_string(BatteryLevel l) {
    switch (l) {
        case BatteryLevel::Ok: return "ok";
        case BatteryLevel::Low: return "low";
        case BatteryLevel::Cutoff: return "cutoff";
        case BatteryLevel::Unknown: break;
    }
    return "unknown";
}

double cell_percent(double v) {
    if (!(v > kCurve[0][0])) return 0.0;
    for (std::size_t i = 1; i < kPoints; ++i)
        if (v <= kCurve[i][0])
            return kCurve[i - 1][1] + (v - kCurve[i - 1][0]) / (kCurve[i][0] - kCurve[i - 1][0]) *
                                          (kCurve[i][1] - kCurve[i - 1][1]);
    return 100.0;
}

void Battery::sample(double volts) {
    if (!std::isfinite(volts) || volts < 0 || volts > 100) return;
    window_[next_] = volts;
    next_ = (next_ + 1) % window_.size();
    if (count_ < window_.size()) ++count_;
    update_level();
}

double Battery::volts() const {
    if (count_ == 0) return 0.0;
    double sum = 0;
    for (std::size_t i = 0; i < count_; ++i) sum += window_[i];
    return sum / static_cast<double>(count_);
}

// Down at once; up from low only past the threshold plus the hysteresis; cutoff latches
// until the pack reads above the low threshold plus the hysteresis (charged or replaced): a
// sagging pack recovers a little when the motors stop, and that must not restart them.
void Battery::update_level() {
    const double v = volts(), h = cfg_.battery_hysteresis_v;
    BatteryLevel next = v <= cfg_.battery_cutoff_v ? BatteryLevel::Cutoff
                      : v <= cfg_.battery_low_v   ? BatteryLevel::Low
                                                  : BatteryLevel::Ok;
    if (level_ == BatteryLevel::Cutoff && v < cfg_.battery_low_v + h) next = BatteryLevel::Cutoff;
    if (level_ == BatteryLevel::Low && next == BatteryLevel::Ok && v < cfg_.battery_low_v + h)
        next = BatteryLevel::Low;
    level_ = next;
}

}  // namespace robot
