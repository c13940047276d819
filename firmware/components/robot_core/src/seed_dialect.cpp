// The thesis firmware's answers, for the connections in its seed framing (its robot.py and
// console.py): it ignored arguments it did not need, took any setMode word and any number
// for setWheelRadialSpeed (atof), and answered what it did not know with "Unknow command".
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "robot_core/robot.hpp"

namespace robot {

namespace {

// atof's reading: the longest leading number, 0 when there is none (and for inf or nan).
double thesis_atof(std::string_view word) {
    const std::string text(word.substr(0, 64));
    const double v = std::strtod(text.c_str(), nullptr);
    return std::isfinite(v) ? v : 0.0;
}

}  // namespace

Reply Robot::seed_handle(int client, std::vector<std::string_view> w) {
    const Reply unknown{"Unknow command"};
    const Command* c = find_command(w[0]);
    if (c != nullptr && c->args != kAnyArgs) {
        const auto n = static_cast<std::size_t>(c->args);
        if (w.size() - 1 < n) return unknown;  // the thesis: `setMode` alone fell through
        w.resize(n + 1);                        // extra arguments were never looked at
    }
    if (w[0] == "setMode" && w[1] != "manual" && w[1] != "auto") return Reply::ok();  // kept the mode
    if (w[0] == "setWheelRadialSpeed") {
        manual_speed_ = std::clamp(thesis_atof(w[1]), -cfg_.max_wheel_speed, cfg_.max_wheel_speed);
        return Reply::ok();
    }
    Reply r = dispatch(client, w, c);
    if (r.text.rfind("error unknown command", 0) == 0) return unknown;
    return r;
}

}  // namespace robot
