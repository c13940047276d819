// The thesis's relative moves: addForwardPath CM, addBackwardPath CM, addTurnLeftPath DEG,
// addTurnRightPath DEG. They queue in auto mode, with path add, and run on start.
#include <cmath>
#include <string>

#include "robot_core/robot.hpp"

namespace robot {

Reply Robot::relative_move(const std::vector<std::string_view>& w, LegKind kind, double sign) {
    const std::string cmd(w[0]);
    if (mode_ != Mode::Auto) return Reply::error("wrong mode: " + cmd + " needs setMode auto");
    const auto v = parse_number(w[1]);
    if (!v) return Reply::error("bad number: " + std::string(w[1].substr(0, 32)));
    if (kind == LegKind::Straight) {
        if (*v < 0 || *v > 10000) return Reply::error("out of range: " + cmd + " takes 0..10000 cm");
        return queue_leg({LegKind::Straight, {}, sign * *v / 100.0});
    }
    if (*v < 0 || *v > 3600) return Reply::error("out of range: " + cmd + " takes 0..3600 degrees");
    return queue_leg({LegKind::Turn, {}, sign * *v * kPi / 180.0});
}

}  // namespace robot
