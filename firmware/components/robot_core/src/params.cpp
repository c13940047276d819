#include "robot_core/params.hpp"

#include <cmath>

#include "robot_core/protocol.hpp"

namespace robot {

namespace {

#define PARAM(NAME, UNIT, MIN, MAX, FIELD) \
    {NAME, UNIT, MIN, MAX, false, 1, [](const RobotConfig& c) { return static_cast<double>(c.FIELD); }, \
     [](RobotConfig& c, double v) { c.FIELD = v; }}
#define PARAM_INT(NAME, UNIT, MIN, MAX, FIELD, TYPE) \
    {NAME, UNIT, MIN, MAX, true, 1, [](const RobotConfig& c) { return static_cast<double>(c.FIELD); }, \
     [](RobotConfig& c, double v) { c.FIELD = static_cast<TYPE>(v); }}

}  // namespace

std::string fmt_exact(double v) { return fmt_digits(v, 17); }
std::string fmt_short(double v) { return fmt_digits(v, 6); }

const std::vector<ParamInfo>& param_table() {
    static const std::vector<ParamInfo> table = {
        PARAM("pid_kp", "%/(rad/s)", 0, 1000, pid.kp),
        PARAM("pid_ki", "%/rad", 0, 10000, pid.ki),
        PARAM("pid_kd", "%*s/rad", 0, 100, pid.kd),
        {"feedforward", "1", 0, 1, true, 1, [](const RobotConfig& c) { return c.feedforward ? 1.0 : 0.0; },
         [](RobotConfig& c, double v) { c.feedforward = v != 0.0; }},
        PARAM("accel", "rad/s^2", 0, 1000, max_wheel_accel),
        PARAM("top_speed", "rad/s", 0.5, 50, max_wheel_speed),
        PARAM("manual_speed", "rad/s", 0, 50, default_manual_speed),
        PARAM("manual_share", "1", 0.05, 1, manual_share),
        PARAM_INT("deadman_ms", "ms", 0, 60000, deadman_ms, uint32_t),
        PARAM("follower_speed", "m/s", 0.01, 2, follower_speed),
        PARAM("follower_turn_rate", "rad/s", 0.1, 10, follower_turn_rate),
        PARAM("follower_max_yaw", "rad/s", 0.1, 20, follower_max_yaw),
        PARAM("waypoint_tolerance", "m", 0.001, 0.5, waypoint_tolerance),
        PARAM("goal_tolerance", "m", 0.001, 0.5, goal_tolerance),
        PARAM("wheel_radius_left", "m", 0.005, 0.5, wheel_radius_left_m),
        PARAM("wheel_radius_right", "m", 0.005, 0.5, wheel_radius_right_m),
        PARAM("track_width", "m", 0.02, 2, track_width_m),
        PARAM("battery_low", "V", 3, 60, battery_low_v),
        PARAM("battery_cutoff", "V", 3, 60, battery_cutoff_v),
        PARAM("fault_duty", "1", 0.05, 1, fault_duty),
        PARAM_INT("fault_ms", "ms", 100, 5000, fault_ms, uint32_t),
        PARAM("runaway_margin", "rad/s", 0.5, 100, runaway_margin),
        PARAM("reverse_speed", "rad/s", 0.1, 50, reverse_speed),
        PARAM("fix_gain", "1", 0, 1, fix_gain),
        PARAM("correction_gain", "1", 0, 1, correction_gain),
    };
    return table;
}

const ParamInfo* find_param(std::string_view name) {
    for (const auto& p : param_table())
        if (name == p.name) return &p;
    return nullptr;
}

std::optional<std::string> check_value(const ParamInfo& p, double v) {
    if (!std::isfinite(v) || v < p.min || v > p.max || (p.integer && v != std::floor(v)))
        return "out of range: " + std::string(p.name) + " takes " + (p.integer ? "whole " : "") +
               fmt_short(p.min) + ".." + fmt_short(p.max) + " " + p.unit;
    return std::nullopt;
}

std::optional<std::string> check_config(const RobotConfig& c) {
    if (c.battery_cutoff_v >= c.battery_low_v)
        return std::string("out of range: battery_cutoff must be below battery_low");
    return std::nullopt;
}

bool is_kinematic(const ParamInfo& p) {
    const std::string_view n = p.name;
    return n == "wheel_radius_left" || n == "wheel_radius_right" || n == "track_width";
}

std::optional<std::string> check_physical(const ParamInfo& p, double value, const RobotConfig& hardware) {
    const double built_in = p.get(hardware);
    if (!is_kinematic(p) || built_in <= 0 ||
        (value >= built_in / kPhysicalBand && value <= built_in * kPhysicalBand))
        return std::nullopt;
    return "unconfirmed: " + std::string(p.name) + " " + fmt_short(value) + " " + p.unit +
           " is far from the hardware's " + fmt_short(built_in) + " " + p.unit + "; confirmParam " +
           p.name + " " + fmt_short(value) + " sets it";
}

std::string describe(const ParamInfo& p, const RobotConfig& cfg) {
    return std::string(p.name) + "=" + fmt(p.get(cfg)) + ":" + p.unit + ":" + fmt_short(p.min) + ":" + fmt_short(p.max);
}

}  // namespace robot
