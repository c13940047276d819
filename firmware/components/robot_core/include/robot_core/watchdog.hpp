// The motor watchdog: the control step feeds it; another task (the esp_timer task on the
// ESP32, the physics thread in robot-sim) checks it and stops the motors itself when the
// control step is late, so a stalled control task cannot keep them running.
#pragma once

#include <atomic>
#include <cstdint>

namespace robot {

class MotorWatchdog {
public:
    explicit MotorWatchdog(uint64_t timeout_us) : timeout_us_(timeout_us) {}
    void feed(uint64_t now_us) { last_us_.store(now_us); }
    // The control step is running: feed first, so a check in between cannot trip again,
    // then say whether it tripped since the step before.
    bool step_ran(uint64_t now_us) {
        const uint64_t last = last_us_.load();
        gap_us_ = now_us > last ? now_us - last : 0;
        feed(now_us);
        return take_trip();
    }
    // True once the step is late; latched until take_trip().
    bool check(uint64_t now_us) {
        if (now_us > last_us_.load() + timeout_us_) tripped_.store(true);
        return tripped_.load();
    }
    bool tripped() const { return tripped_.load(); }
    // How long before the step that step_ran() was told of the step before it ran.
    uint64_t late_us() const { return gap_us_; }
    // The control task, running again, learns of the trip once.
    bool take_trip() { return tripped_.exchange(false); }

private:
    uint64_t timeout_us_;
    std::atomic<uint64_t> last_us_{0};
    std::atomic<bool> tripped_{false};
    uint64_t gap_us_ = 0;  // the control task's own
};

}  // namespace robot
