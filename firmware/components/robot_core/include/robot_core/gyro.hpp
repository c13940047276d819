// A rate gyro fused into the heading: each control step's heading change is the gyro's rate
// less its zero-rate bias, the bias learned while the wheels stand still (a MEMS gyro's
// offset of up to a few degrees a second would otherwise turn the pose as the robot stands).
#pragma once

#include <cstdint>

#include "robot_core/hal.hpp"

namespace robot {

class GyroHeading {
public:
    static constexpr double kBiasGain = 0.05;   // per still control step: about 2 s to settle
    static constexpr uint32_t kSettleSteps = 20;
    explicit GyroHeading(RateGyro& gyro) : gyro_(gyro) {}
    // The heading change over dt; nothing when the gyro gave no reading or its bias is not
    // known yet (the wheels' difference is used then). still: no wheel turned this step.
    bool dtheta(double dt, bool still, double& out);
    double bias() const { return bias_; }
    bool settled() const { return still_steps_ >= kSettleSteps; }

private:
    RateGyro& gyro_;
    double bias_ = 0.0;
    uint32_t still_steps_ = 0;
};

}  // namespace robot
