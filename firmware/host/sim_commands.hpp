// robot-sim's own commands (simTruePose, simKidnap, simStats, ...: docs/PROTOCOL.md,
// "robot-sim only") as one table, and the state beside the robot that they read: the true
// pose's history, the control loop's statistics, the cross-track measure, a map upload.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <string_view>
#include <vector>

#include "cross_track.hpp"
#include "lockstep.hpp"
#include "map_upload.hpp"
#include "robot_core/pose_history.hpp"
#include "robot_core/robot.hpp"
#include "sim_hal.hpp"

namespace sim {

struct PeriodStats {
    uint64_t count = 0;
    double sum = 0, min = 1e9, max = 0;
    void add(double ms);
};

// What robot-sim knows beside the robot; main() builds it, the sim commands use it.
struct SimSession {
    SimSession(SimWorld& w, robot::Robot& b, SimPositionFix& f) : world(w), bot(b), fix(f) {}
    SimWorld& world;
    robot::Robot& bot;
    SimPositionFix& fix;
    bool two_channel = false;          // --encoder ab
    double time_scale = 1.0;
    LockStep* clock = nullptr;         // set once the clock runs
    std::function<void()> control_step;  // simStall's late step
    robot::PoseHistory true_history;   // simTruePose T_US, since the robot was last placed
    PeriodStats stats;
    uint64_t watchdog_trips = 0;
    CrossTrack xtrack;
    MapUpload upload;
    int client = -1;                   // whose sim command is served now
    std::atomic<uint32_t> turns{0};    // the core's newest lidar turn, after each step

    // --scan-pace: a client reading the lidar (the newest turn it was served) is more than
    // kScanLag turns behind, and has been served one within the last second of real time.
    static constexpr uint32_t kScanLag = 3;
    bool scan_behind(uint32_t served);

    uint32_t last_served_ = 0;
    std::chrono::steady_clock::time_point served_at_{};

    // The true robot is put at p (setPose, simKidnap): no pose is interpolated across it.
    void place_true(const robot::Pose& p);
};

struct SimCommand {
    std::string_view name;
    robot::Reply (*run)(SimSession& s, const robot::Words& w);
};

const std::vector<SimCommand>& sim_command_table();
// The robot's extension (Robot::set_extension): true when w was a sim command (of `client`).
bool serve_sim_command(SimSession& s, int client, const robot::Words& w, robot::Reply& reply);

}  // namespace sim
