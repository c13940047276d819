// The odometry's recent poses by robot time, so that a pose measured some time ago (a scan
// matched on the laptop, a camera fix) can be applied where the robot was then.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "robot_core/odometry.hpp"

namespace robot {

// a ∘ b: the pose b, given in a's frame, in the frame a is given in.
Pose compose(const Pose& a, const Pose& b);
// a⁻¹ ∘ b: where b is seen from a.
Pose relative(const Pose& a, const Pose& b);

class PoseHistory {
public:
    static constexpr std::size_t kCapacity = 128;  // 12.8 s at the 100 ms control period

    void push(uint64_t t_us, const Pose& p);
    // The pose at t_us, interpolated between the two samples around it; nothing when t_us is
    // older than the oldest sample or newer than the newest.
    std::optional<Pose> at(uint64_t t_us) const;
    std::size_t size() const { return size_; }
    uint64_t oldest_us() const;
    uint64_t newest_us() const;

private:
    struct Sample {
        uint64_t t_us;
        Pose pose;
    };
    const Sample& nth(std::size_t i) const { return ring_[(head_ + kCapacity - size_ + i) % kCapacity]; }
    std::array<Sample, kCapacity> ring_{};
    std::size_t head_ = 0, size_ = 0;  // head_: where the next sample goes
};

}  // namespace robot
