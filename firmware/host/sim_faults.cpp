#include "sim_faults.hpp"

#include <string>

namespace sim {

namespace {

constexpr const char* kUsage =
    "out of range: simFault takes encoder-dead L|R, encoder-reversed L|R, slip F (0..0.9), "
    "radius L|R F (0.5..1.5), track F (0.5..1.5), lidar-stopped, lidar-noise or clear";

int wheel(std::string_view w) { return w == "L" ? 0 : w == "R" ? 1 : -1; }

std::string describe(const SimFaults& f) {
    std::string out;
    const char* side[2] = {"L", "R"};
    for (int i = 0; i < 2; ++i) {
        if (f.dead[i]) out += std::string(" encoder-dead:") + side[i];
        if (f.reversed[i]) out += std::string(" encoder-reversed:") + side[i];
        if (f.radius[i] != 1.0) out += std::string(" radius:") + side[i] + ":" + robot::fmt(f.radius[i]);
    }
    if (f.lidar_stopped) out += " lidar-stopped";
    if (f.lidar_noise) out += " lidar-noise";
    if (f.track != 1.0) out += " track:" + robot::fmt(f.track);
    if (f.slip != 0.0) out += " slip:" + robot::fmt(f.slip);
    return out.empty() ? "none" : out.substr(1);
}

}  // namespace

robot::Reply fault_command(SimFaults& f, bool two_channel, const std::vector<std::string_view>& w) {
    if (w.size() == 1) return {describe(f)};
    const std::string_view kind = w[1];
    if (kind == "clear" && w.size() == 2) {
        f.clear();
        return robot::Reply::ok();
    }
    if ((kind == "encoder-dead" || kind == "encoder-reversed") && w.size() == 3 && wheel(w[2]) >= 0) {
        if (kind == "encoder-dead") f.dead[wheel(w[2])] = true;
        else if (!two_channel)
            return robot::Reply::error("encoder-reversed needs two channels: channel A counts either way "
                                       "round (start robot-sim with --encoder ab)");
        else f.reversed[wheel(w[2])] = true;
        return robot::Reply::ok();
    }
    if ((kind == "lidar-stopped" || kind == "lidar-noise") && w.size() == 2) {
        (kind == "lidar-stopped" ? f.lidar_stopped : f.lidar_noise) = true;
        return robot::Reply::ok();
    }
    const double v = w.size() >= 3 ? robot::parse_number(w.back()).value_or(-1.0) : -1.0;
    if (kind == "slip" && w.size() == 3 && v >= 0 && v <= 0.9) {
        f.slip = v;
        return robot::Reply::ok();
    }
    if (kind == "track" && w.size() == 3 && v >= 0.5 && v <= 1.5) {
        f.track = v;
        return robot::Reply::ok();
    }
    if (kind == "radius" && w.size() == 4 && wheel(w[2]) >= 0 && v >= 0.5 && v <= 1.5) {
        f.radius[wheel(w[2])] = v;
        return robot::Reply::ok();
    }
    return robot::Reply::error(kUsage);
}

}  // namespace sim
