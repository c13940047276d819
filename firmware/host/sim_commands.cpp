#include "sim_commands.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "sim_faults.hpp"

namespace sim {

namespace {

using robot::Reply;
using robot::Words;

// Parses w[1..n] into v; false if there are not exactly n or one is not a number.
bool numbers(const Words& w, std::size_t n, double* v) {
    return w.size() == n + 1 && !robot::parse_numbers(w, 1, n, v);
}

// now, or at robot time T_US of the last 12.8 s (to measure a scan's estimate)
Reply true_pose(SimSession& s, const Words& w) {
    if (w.size() > 2) return Reply::error("wrong number of arguments: simTruePose takes [T_US]");
    std::optional<robot::Pose> p;
    if (w.size() == 1) p = s.world.true_pose();
    else if (const auto t = robot::parse_number(w[1]); t && *t >= 0 && *t <= 1.8e19)
        p = s.true_history.at(static_cast<uint64_t>(*t));
    if (!p)
        return Reply::error("out of range: simTruePose T_US is not in the last 12.8 s "
                            "(nor before the robot was last placed)");
    return {robot::fmt(p->x) + " " + robot::fmt(p->y) + " " + robot::fmt(p->theta)};
}

// the true robot is carried elsewhere; its odometry is not told
Reply kidnap(SimSession& s, const Words& w) {
    double v[3];
    if (!numbers(w, 3, v) || std::fabs(v[0]) > 1e5 || std::fabs(v[1]) > 1e5 || std::fabs(v[2]) > 1e5)
        return Reply::error("out of range: simKidnap takes X Y THETA (|x|,|y| <= 100000 m)");
    if (const auto map = s.world.world(); map && map->disc_hits(v[0], v[1], s.world.radius()))
        return Reply::error("out of range: simKidnap would put the robot in a wall");
    s.place_true({v[0], v[1], robot::normalize_angle(v[2])});
    return Reply::ok();
}

// block this (the io and control) thread; physics and watchdog go on
Reply stall(SimSession& s, const Words& w) {
    double ms;
    if (!numbers(w, 1, &ms) || ms < 0 || ms > 10000 || ms != std::floor(ms))
        return Reply::error("out of range: simStall takes whole milliseconds 0..10000");
    s.clock->stall(static_cast<uint64_t>(ms) * 1000);
    s.control_step();  // the task, running again, does its late step at once
    return Reply::ok();
}

// set the pack's charge by its open-circuit voltage (the 4S range, 12.8..16.8 V)
Reply battery(SimSession& s, const Words& w) {
    double v;
    if (!numbers(w, 1, &v) || v < 12.0 || v > 16.8) return Reply::error("out of range: simBattery takes volts 12.0..16.8");
    s.world.battery.set_open_circuit(v);
    return Reply::ok();
}

// N rays over FOV degrees around the true heading, up to RANGE metres
Reply scan(SimSession& s, const Words& w) {
    double v[3];
    if (!numbers(w, 3, v) || v[0] < 1 || v[0] > 360 || v[0] != std::floor(v[0]) || !(v[1] > 0 && v[1] <= 360) ||
        !(v[2] > 0 && v[2] <= 100))
        return Reply::error("out of range: simScan takes N (1..360) FOV (0..360 deg) RANGE (0..100 m)");
    const auto map = s.world.world();
    if (!map) return Reply::error("no map: start robot-sim with --map FILE or send one (simMapBegin)");
    const auto p = s.world.true_pose();
    const int n = static_cast<int>(v[0]);
    const double span = v[1] * 3.14159265358979323846 / 180.0;
    std::string out;
    for (int i = 0; i < n; ++i) {
        const double a = n == 1 ? p.theta
                       : v[1] >= 360 ? p.theta + span * i / n
                                     : p.theta - span / 2 + span * i / (n - 1);
        out += (i ? " " : "") + robot::fmt(map->cast(p.x, p.y, a, v[2]));
    }
    return {out};
}

// simMapBegin W H CELL [RADIUS], simMapRow Y X HEX, simMapEnd (map_upload.hpp).
Reply map_command(SimSession& s, const Words& w) {
    std::vector<double> n;
    const std::size_t count = w[0] == "simMapRow" ? 2 : w.size() - 1;
    for (std::size_t i = 1; i <= count && i < w.size(); ++i) {
        const auto v = robot::parse_number(w[i]);
        if (!v) return Reply::error("bad number: " + std::string(w[i].substr(0, 32)));
        n.push_back(*v);
    }
    std::string err;
    if (!s.upload.may(s.client))  // one upload at a time: its client owns it until simMapEnd
        return Reply::error("busy: another client is uploading a map");
    if (w[0] == "simMapBegin") {
        if (w.size() != 4 && w.size() != 5)
            return Reply::error("wrong number of arguments: simMapBegin takes W H CELL [RADIUS]");
        err = s.upload.begin(n[0], n[1], n[2], w.size() == 5 ? n[3] : s.world.radius());
        if (err.empty()) s.upload.own(s.client);
    } else if (w[0] == "simMapRow") {
        if (w.size() != 4) return Reply::error("wrong number of arguments: simMapRow takes Y X HEX");
        err = s.upload.row(n[0], n[1], w[3]);
    } else {
        if (w.size() != 1) return Reply::error("wrong number of arguments: simMapEnd takes 0");
        auto map = s.upload.finish(err);
        if (map) s.world.set_world(std::move(map), s.upload.radius());
        s.upload.release(s.client);
    }
    return err.empty() ? Reply::ok() : Reply::error(err);
}

Reply stats(SimSession& s, const Words& w) {
    if (w.size() > 2 || (w.size() == 2 && w[1] != "reset"))
        return Reply::error("out of range: simStats takes nothing or reset");
    const PeriodStats& st = s.stats;
    const double mean = st.count ? st.sum / st.count : 0.0;
    const Reply r{"steps=" + std::to_string(st.count) + " period_ms_mean=" + robot::fmt(mean) +
                  " period_ms_min=" + robot::fmt(st.count ? st.min : 0.0) +
                  " period_ms_max=" + robot::fmt(st.max) + " time_scale=" + robot::fmt(s.time_scale) +
                  " watchdog_trips=" + std::to_string(s.watchdog_trips) +
                  " skipped_steps=" + std::to_string(s.clock->skipped_steps()) +
                  " sim_s=" + robot::fmt((s.world.clock.now_us() - 1'000'000) / 1e6) +
                  " real_s=" + robot::fmt(s.clock->real_seconds()) +
                  " behind_ms=" + robot::fmt(s.clock->behind_ms()) +
                  " scan_held_ms=" + std::to_string(s.clock->held_ms()) +
                  " xtrack_max_m=" + robot::fmt(s.xtrack.max()) +
                  " xtrack_x=" + robot::fmt(s.xtrack.at().x) + " xtrack_y=" + robot::fmt(s.xtrack.at().y) +
                  " run_s=" + robot::fmt(s.xtrack.run_seconds()) +
                  " fixes=" + std::to_string(s.fix.fixes()) +
                  " lidar_packets=" + std::to_string(s.world.lidar.packets()) +
                  " lidar_overflow=" + std::to_string(s.world.lidar.overflowed()) +
                  " battery_ocv=" + robot::fmt(s.world.battery.open_circuit()) +
                  " battery_a=" + robot::fmt(s.world.battery.current()) +
                  " battery_charge=" + robot::fmt(s.world.battery.charge())};
    if (w.size() == 2) {
        s.stats = PeriodStats{};
        s.xtrack.reset();
    }
    return r;
}

}  // namespace

void PeriodStats::add(double ms) {
    ++count;
    sum += ms;
    min = std::min(min, ms);
    max = std::max(max, ms);
}

void SimSession::place_true(const robot::Pose& p) {
    world.set_true_pose(p);
    true_history = robot::PoseHistory{};
    true_history.push(world.clock.now_us(), world.true_pose());
}

bool SimSession::scan_behind(uint32_t served) {
    const auto now = std::chrono::steady_clock::now();
    if (served != last_served_) {
        last_served_ = served;
        served_at_ = now;
    }
    return served > 0 && turns.load() > served + kScanLag && now - served_at_ < std::chrono::seconds(1);
}

const std::vector<SimCommand>& sim_command_table() {
    static const std::vector<SimCommand> table = {
        {"simTruePose", true_pose},
        {"simKidnap", kidnap},
        {"simStats", stats},
        {"simBattery", battery},
        {"simLeds", [](SimSession& s, const Words& w) {
             return w.size() == 1 ? Reply{robot::describe(s.bot.leds(), s.bot.led_pattern())}
                                  : Reply::error("wrong number of arguments: simLeds takes 0");
         }},
        {"simScan", scan},
        {"simWifi", [](SimSession& s, const Words& w) {
             if (w.size() != 2 || (w[1] != "up" && w[1] != "down"))
                 return Reply::error("out of range: simWifi takes up or down");
             s.bot.set_network(false, w[1] == "up");
             return Reply::ok();
         }},
        {"simStall", stall},
        {"simMapBegin", map_command},
        {"simMapRow", map_command},
        {"simMapEnd", map_command},
        {"simFault", [](SimSession& s, const Words& w) { return fault_command(s.world.faults, s.two_channel, w); }},
    };
    return table;
}

bool serve_sim_command(SimSession& s, int client, const Words& w, Reply& reply) {
    for (const auto& c : sim_command_table())
        if (c.name == w[0]) {
            s.client = client;
            reply = c.run(s, w);
            return true;
        }
    return false;
}

}  // namespace sim
