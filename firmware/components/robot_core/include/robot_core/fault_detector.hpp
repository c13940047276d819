// Faults of one wheel that stop the robot: a dead encoder (or a stalled wheel), a reversed
// encoder or motor, a runaway. Each must last fault_ms (RobotConfig) to count.
#pragma once

#include <cstdint>

#include "robot_core/config.hpp"

namespace robot {

enum class WheelFault { None, EncoderDead, Reversed, Runaway };
const char* to_string(WheelFault f);  // none, encoder_dead, reversed, runaway

class FaultDetector {
public:
    // One control period: the setpoint and duty that were in force over it, the speed
    // measured and the encoder ticks counted over it, dt its length in seconds.
    WheelFault step(const RobotConfig& cfg, double setpoint, double speed, double duty, int64_t ticks, double dt);
    void reset() { dead_s_ = reversed_s_ = runaway_s_ = 0.0; }

private:
    double dead_s_ = 0.0, reversed_s_ = 0.0, runaway_s_ = 0.0;  // how long each has held
};

}  // namespace robot
