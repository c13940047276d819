#include "lockstep.hpp"

#include <algorithm>
#include <chrono>

namespace sim {

namespace {
using Clock = std::chrono::steady_clock;
constexpr int64_t kSubStepUs = 1000;  // physics and watchdog check every simulated ms
}  // namespace

LockStep::LockStep(SimWorld& world, robot::MotorWatchdog& wd, double time_scale,
                   uint32_t period_ms, std::function<void()> post_step)
    : world_(world), wd_(wd), scale_(time_scale), period_us_(uint64_t{period_ms} * 1000),
      post_step_(std::move(post_step)), thread_([this] { run(); }) {}

LockStep::~LockStep() {
    running_ = false;
    cv_.notify_all();
    thread_.join();
}

double LockStep::real_seconds() const {
    return std::chrono::duration<double>(Clock::now() - start_).count();
}

void LockStep::step_done() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        ++done_;
    }
    cv_.notify_all();
}

void LockStep::stall(uint64_t sim_us) {
    const uint64_t until = world_.clock.now_us() + sim_us;
    stall_until_ = until;
    cv_.notify_all();  // the clock may be waiting for a step this thread cannot run now
    while (running_ && world_.clock.now_us() < until)
        std::this_thread::sleep_for(std::chrono::microseconds(200));
}

// Simulated time may run ahead of real time by at most one period; when the host cannot keep
// up, the shortfall is counted (behind_ms) and the pacing starts again from now.
void LockStep::run() {
    auto base_real = Clock::now();
    int64_t base_sim = static_cast<int64_t>(world_.clock.now_us());
    uint64_t next_step = world_.clock.now_us() + period_us_;
    const auto period = static_cast<int64_t>(period_us_);
    auto last_iteration = Clock::now();
    while (running_) {
        const auto t = Clock::now();
        const auto gap = std::chrono::duration_cast<std::chrono::milliseconds>(t - last_iteration).count();
        last_iteration = t;
        if (gap > kFreezeMs) {  // the whole process was frozen: the chip would have reset
            world_.left_motor.force_stop();
            world_.right_motor.force_stop();
            freeze_ms_ = static_cast<uint64_t>(gap);
            ++freezes_;
        }
        if (hold_ && hold_()) {  // simulated time waits; pacing starts again after
            std::this_thread::sleep_for(std::chrono::microseconds(200));
            const auto after = Clock::now();
            held_us_ += static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(after - t).count());
            base_real = after;
            base_sim = static_cast<int64_t>(world_.clock.now_us());
            continue;
        }
        const auto now = static_cast<int64_t>(world_.clock.now_us());
        const double real_us = std::chrono::duration<double, std::micro>(Clock::now() - base_real).count();
        const int64_t allowed = base_sim + static_cast<int64_t>(real_us * scale_);
        if (allowed > now + period) {
            behind_us_ += static_cast<uint64_t>(allowed - now - period);
            base_sim -= allowed - now - period;
        }
        if (allowed < now + kSubStepUs) {
            const double wait_us = static_cast<double>(now + kSubStepUs - allowed) / scale_;
            std::this_thread::sleep_for(std::chrono::microseconds(static_cast<int64_t>(std::max(50.0, wait_us))));
            continue;
        }
        for (int64_t n = (allowed - now) / kSubStepUs; n > 0 && running_; --n) {
            world_.advance(static_cast<uint64_t>(kSubStepUs));
            if (wd_.check(world_.clock.now_us())) {  // the control step is late: brake
                world_.left_motor.force_stop();
                world_.right_motor.force_stop();
            }
            if (world_.clock.now_us() >= next_step) {
                next_step += period_us_;
                control_boundary();
                break;  // the step took real time: look at the clock again
            }
        }
    }
}

// The control step runs now, in simulated time; the clock waits for it, unless the control
// task is stalled (then the step is skipped, and the watchdog sees it late).
void LockStep::control_boundary() {
    if (stalled()) {
        ++skipped_;
        return;
    }
    std::unique_lock<std::mutex> lock(mutex_);
    const uint64_t mine = ++posted_;
    lock.unlock();
    post_step_();
    lock.lock();
    while (!(done_ >= mine || !running_ || stalled()))
        cv_.wait_for(lock, std::chrono::milliseconds(1));  // a stall may begin meanwhile
}

}  // namespace sim
