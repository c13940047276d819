#include "robot_core/fault_detector.hpp"

#include <cmath>

namespace robot {

const char* to_string(WheelFault f) {
    switch (f) {
        case WheelFault::None: return "none";
        case WheelFault::EncoderDead: return "encoder_dead";
        case WheelFault::Reversed: return "reversed";
        case WheelFault::Runaway: return "runaway";
    }
    return "none";
}

namespace {

// Adds dt to the timer while the condition holds, clears it otherwise; true once it has
// held for the limit.
bool held(double& timer, bool condition, double dt, double limit_s) {
    timer = condition ? timer + dt : 0.0;
    return timer >= limit_s - 1e-9;
}

}  // namespace

WheelFault FaultDetector::step(const RobotConfig& cfg, double setpoint, double speed, double duty,
                               int64_t ticks, double dt) {
    const double limit = cfg.fault_ms * 1e-3;
    // driven hard, nothing counted: the encoder is dead, unplugged or the wheel is stalled
    if (held(dead_s_, std::fabs(duty) >= cfg.fault_duty && ticks == 0, dt, limit)) return WheelFault::EncoderDead;
    // driven one way, counted turning the other: a reversed encoder or motor (two channels)
    const bool wrong_way = setpoint * speed < 0 && std::fabs(speed) >= cfg.reverse_speed;
    if (held(reversed_s_, wrong_way, dt, limit)) return WheelFault::Reversed;
    // far faster than asked: a driver stuck on, or the speed loop lost
    const bool fast = std::fabs(speed) > std::fabs(setpoint) + cfg.runaway_margin;
    if (held(runaway_s_, fast, dt, limit)) return WheelFault::Runaway;
    return WheelFault::None;
}

}  // namespace robot
