// robot-sim's clock: physics, motor watchdog and control steps advance in lock-step in
// simulated time. Simulated time is paced to real time (times the time scale) when the host
// keeps up; when it does not, simulated time falls behind and the run is the same, only
// slower. Only a control step that is really skipped (simStall) trips the watchdog.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>

#include "robot_core/watchdog.hpp"
#include "sim_hal.hpp"

namespace sim {

class LockStep {
public:
    // post_step must run one control step on the io thread and then call step_done().
    LockStep(SimWorld& world, robot::MotorWatchdog& wd, double time_scale, uint32_t period_ms,
             std::function<void()> post_step);
    ~LockStep();
    LockStep(const LockStep&) = delete;
    LockStep& operator=(const LockStep&) = delete;

    void step_done();
    // The control task stalls for sim_us of simulated time: the caller (the io thread) is
    // blocked while physics and watchdog go on and control steps are skipped.
    void stall(uint64_t sim_us);
    double behind_ms() const { return behind_us_.load() / 1000.0; }  // simulated ms lost to load
    uint64_t skipped_steps() const { return skipped_.load(); }
    double real_seconds() const;
    // A freeze of the whole process longer than kFreezeMs of real time (SIGSTOP, a host that
    // stopped it) is the ESP32's task watchdog resetting the chip: the motors stop at once,
    // and the next control step reports it (take_freeze: its length in ms, once).
    static constexpr int64_t kFreezeMs = 1000;
    uint64_t take_freeze() { return freeze_ms_.exchange(0); }
    uint64_t freezes() const { return freezes_.load(); }
    // While hold() says so, simulated time waits (and is not counted behind): robot-sim's
    // --scan-pace, a client faster than real time still reading every lidar turn.
    void set_hold(std::function<bool()> hold) { hold_ = std::move(hold); }
    uint64_t held_ms() const { return held_us_.load() / 1000; }

private:
    void run();
    void control_boundary();
    bool stalled() const { return world_.clock.now_us() < stall_until_.load(); }

    SimWorld& world_;
    robot::MotorWatchdog& wd_;
    double scale_;
    uint64_t period_us_;
    std::function<void()> post_step_;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    std::atomic<uint64_t> behind_us_{0};
    std::atomic<uint64_t> skipped_{0};
    std::atomic<uint64_t> stall_until_{0};
    std::atomic<uint64_t> freeze_ms_{0};
    std::atomic<uint64_t> freezes_{0};
    std::atomic<uint64_t> held_us_{0};
    std::function<bool()> hold_;
    std::mutex mutex_;
    std::condition_variable cv_;
    uint64_t posted_ = 0, done_ = 0;  // control steps, under mutex_
    std::atomic<bool> running_{true};
    std::thread thread_;
};

}  // namespace sim
