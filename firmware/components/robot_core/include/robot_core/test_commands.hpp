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
    bool handle(const std::vector<std::string_view>& w, Reply& reply);

private:
    Reply step_test(const std::vector<std::string_view>& w);
    Robot& robot_;
};

}  // namespace robot
