// The robot's runtime parameters: every tunable of RobotConfig by name, with its unit and
// range (docs/PROTOCOL.md, *Parameters*). setParam checks a value against its range here.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "robot_core/config.hpp"

namespace robot {

struct ParamInfo {
    const char* name;
    const char* unit;           // "1" for a plain number
    double min, max;
    bool integer;               // whole numbers only
    int since;                  // the schema version in which the name got its meaning
    double (*get)(const RobotConfig&);
    void (*set)(RobotConfig&, double);
};

// The version of the parameter set: raised whenever a parameter is added, removed, or
// changes its meaning or unit (then its `since` is raised with it).
constexpr int kParamSchema = 1;

const std::vector<ParamInfo>& param_table();
const ParamInfo* find_param(std::string_view name);

// Why a value does not fit (the reply's text after "error "), or nothing if it fits.
std::optional<std::string> check_value(const ParamInfo& p, double value);
// What a whole set must satisfy beyond each range (the battery cutoff below the low level).
std::optional<std::string> check_config(const RobotConfig& cfg);

// The parameters of the robot's geometry (wheel radii, track width): the odometry and the
// follower read them, so they cannot change while the robot moves, and a value far from the
// hardware's (outside kPhysicalBand times its built-in value) needs confirmParam.
bool is_kinematic(const ParamInfo& p);
constexpr double kPhysicalBand = 2.0;
// Why `value` needs confirming against the built-in set `hardware`, or nothing.
std::optional<std::string> check_physical(const ParamInfo& p, double value, const RobotConfig& hardware);

std::string fmt_exact(double v);  // every digit (%.17g): what is stored reads back the same
std::string fmt_short(double v);  // %g: the ranges in messages and listings

// "NAME=VALUE:UNIT:MIN:MAX" for one parameter, as `params` lists them.
std::string describe(const ParamInfo& p, const RobotConfig& cfg);

}  // namespace robot
