#include "robot_core/commands.hpp"

#include "robot_core/robot.hpp"

namespace robot {

const std::vector<Command>& command_table() { return Robot::commands(); }

const Command* find_command(std::string_view name) {
    for (const auto& c : command_table())
        if (c.name == name) return &c;
    return nullptr;
}

std::string help_text() {
    std::string out = "commands:";
    for (const auto& c : command_table()) out += " " + std::string(c.usage);
    return out;
}

}  // namespace robot
