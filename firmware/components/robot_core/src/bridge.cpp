#include "robot_core/bridge.hpp"

#include <algorithm>
#include <cmath>

#include "robot_core/config.hpp"

namespace robot {

namespace {
double high_share(uint32_t duty, bool invert) {
    const double on = static_cast<double>(duty) / kPwmFullScale;
    return invert ? 1.0 - on : on;
}
}  // namespace

double BridgeDuty::high_in1() const { return high_share(in1, invert); }
double BridgeDuty::high_in2() const { return high_share(in2, invert); }

BridgeDuty bridge_duty(double duty, const BridgeConfig& cfg) {
    if (!(duty == duty)) duty = 0.0;  // NaN never reaches a pin
    duty = std::clamp(duty, -1.0, 1.0);
    const auto counts = static_cast<uint32_t>(std::lround(std::fabs(duty) * kPwmFullScale));
    BridgeDuty out;
    out.invert = cfg.invert;
    const bool on_in1 = (duty >= 0) != cfg.reversed;
    (on_in1 ? out.in1 : out.in2) = counts;
    return out;
}

double bridge_voltage(const BridgeDuty& d, double supply_v) {
    // Each output follows its input; equal levels brake (no voltage across the motor).
    return (d.high_in1() - d.high_in2()) * supply_v;
}

}  // namespace robot
