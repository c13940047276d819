// The robot's commands as one table (commands.cpp), as params.cpp's rows are: each row is a
// command's name, its number of arguments, its help word and its handler. `help`, the
// argument check and the seed dialect's leniency are read from it; docs/PROTOCOL.md is
// checked against it (tests/test_protocol_doc.py).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "robot_core/protocol.hpp"

namespace robot {

class Robot;
using Words = std::vector<std::string_view>;

constexpr int kAnyArgs = -1;  // the handler counts them itself (path, getScan)

struct Command {
    std::string_view name;
    int args;                // the number of arguments after the name, or kAnyArgs
    std::string_view usage;  // the help word: setPose(X,Y,THETA)
    // nullptr: answered before the robot sees the line (hello and auth: the server's gate)
    Reply (*run)(Robot& robot, int client, const Words& w);
};

const std::vector<Command>& command_table();
const Command* find_command(std::string_view name);
// The help line: "commands: " and every row's usage.
std::string help_text();

}  // namespace robot
