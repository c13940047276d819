// The wheel-test commands: stepTest L|R SPEED MS, selfTest, testResult (wheel_test.hpp).
#pragma once

#include <string_view>
#include <vector>

#include "robot_core/protocol.hpp"

namespace robot {

class Robot;

class TestCommands {
public:
    explicit TestCommands(Robot& robot) : robot_(robot) {}
    // The commands' answers (the robot's command table counted their arguments).
    Reply step_test(const std::vector<std::string_view>& w);
    Reply self_test();

private:
    Robot& robot_;
};

}  // namespace robot
