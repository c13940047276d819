#include "robot_core/test_commands.hpp"

#include <cmath>
#include <memory>
#include <string>

#include "robot_core/robot.hpp"
#include "robot_core/wheel_test.hpp"

namespace robot {

namespace {

Reply started(const std::optional<std::string>& refused) {
    return refused ? Reply::error(*refused) : Reply::ok();
}

}  // namespace

Reply TestCommands::self_test() {
    return started(robot_.start_test(std::make_unique<SelfTest>(robot_.config())));
}

Reply TestCommands::step_test(const std::vector<std::string_view>& w) {
    if (w[1] != "L" && w[1] != "R") return Reply::error("out of range: stepTest takes the wheel L or R");
    double v[2];
    if (auto err = parse_numbers(w, 2, 2, v)) return *err;
    const double top = robot_.config().max_wheel_speed;
    if (std::fabs(v[0]) > top || v[0] == 0.0)
        return Reply::error("out of range: stepTest takes a speed of 0 < |SPEED| <= top_speed (" + fmt(top) + ")");
    if (v[1] < 100 || v[1] > 5000 || v[1] != std::floor(v[1]))
        return Reply::error("out of range: stepTest takes whole milliseconds 100..5000");
    return started(robot_.start_test(std::make_unique<StepTest>(w[1] == "L" ? 0 : 1, v[0],
                                                                static_cast<uint32_t>(v[1]))));
}

}  // namespace robot
