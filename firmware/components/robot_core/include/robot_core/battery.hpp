// The pack's state from its voltage: a moving average of the readings, ok / low / cutoff
// with hysteresis, and a charge estimate from a Li-ion cell's discharge curve.
#pragma once

#include <cstddef>
#include <vector>

#include "robot_core/config.hpp"

namespace robot {

enum class BatteryLevel { Unknown, Ok, Low, Cutoff };
const char* to_string(BatteryLevel l);

// The pack's voltage, already scaled through the divider (the ESP's ADC, robot-sim's pack).
class BatterySensor {
public:
    virtual ~BatterySensor() = default;
    virtual double volts() = 0;  // a non-finite or negative reading is ignored
};

// Charge in percent of one Li-ion cell at rest, from its voltage (piecewise linear), and
// the inverse: the resting voltage at a charge (robot-sim's pack).
double cell_percent(double cell_volts);
double cell_volts(double percent);

class Battery {
public:
    explicit Battery(const RobotConfig& cfg) : cfg_(cfg), window_(cfg.battery_samples > 0 ? cfg.battery_samples : 1) {}
    void sample(double volts);           // one reading per control period
    bool known() const { return count_ > 0; }
    double volts() const;                // the smoothed pack voltage
    double percent() const { return cell_percent(volts() / cfg_.battery_cells); }
    BatteryLevel level() const { return level_; }

private:
    void update_level();

    const RobotConfig& cfg_;
    std::vector<double> window_;
    std::size_t next_ = 0, count_ = 0;
    BatteryLevel level_ = BatteryLevel::Unknown;
};

}  // namespace robot
