#include "robot_core/gyro.hpp"

#include <cmath>

namespace robot {

bool GyroHeading::dtheta(double dt, bool still, double& out) {
    double rate;
    if (!gyro_.rate(rate) || !std::isfinite(rate) || std::fabs(rate) > 35.0) return false;  // 2000 °/s
    if (still) {
        bias_ = still_steps_ == 0 ? rate : bias_ + kBiasGain * (rate - bias_);
        ++still_steps_;
        out = 0.0;
        return settled();
    }
    if (!settled()) return false;
    out = (rate - bias_) * dt;
    return true;
}

}  // namespace robot
