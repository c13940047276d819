// simFault: robot-sim's injected faults, to rehearse what the firmware detects
// (docs/PROTOCOL.md, *robot-sim*).
#pragma once

#include <string_view>
#include <vector>

#include "robot_core/protocol.hpp"
#include "sim_hal.hpp"

namespace sim {

// simFault encoder-dead L|R, encoder-reversed L|R, slip F, radius L|R F, track F,
// lidar-stopped, lidar-noise, clear; with no
// argument, the faults in force. two_channel: the robot counts with --encoder ab.
robot::Reply fault_command(SimFaults& faults, bool two_channel, const std::vector<std::string_view>& w);

}  // namespace sim
