#include "robot_core/pose_history.hpp"

#include <cmath>

namespace robot {

Pose compose(const Pose& a, const Pose& b) {
    const double c = std::cos(a.theta), s = std::sin(a.theta);
    return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, normalize_angle(a.theta + b.theta)};
}

Pose relative(const Pose& a, const Pose& b) {
    const double c = std::cos(a.theta), s = std::sin(a.theta);
    const double dx = b.x - a.x, dy = b.y - a.y;
    return {c * dx + s * dy, -s * dx + c * dy, normalize_angle(b.theta - a.theta)};
}

void PoseHistory::push(uint64_t t_us, const Pose& p) {
    if (size_ > 0 && t_us <= newest_us()) {  // the same instant again: the newer pose wins
        ring_[(head_ + kCapacity - 1) % kCapacity] = {newest_us(), p};
        return;
    }
    ring_[head_] = {t_us, p};
    head_ = (head_ + 1) % kCapacity;
    if (size_ < kCapacity) ++size_;
}

uint64_t PoseHistory::oldest_us() const { return size_ ? nth(0).t_us : 0; }
uint64_t PoseHistory::newest_us() const { return size_ ? nth(size_ - 1).t_us : 0; }

std::optional<Pose> PoseHistory::at(uint64_t t_us) const {
    if (size_ == 0 || t_us < oldest_us() || t_us > newest_us()) return std::nullopt;
    std::size_t lo = 0, hi = size_ - 1;  // nth(lo).t <= t <= nth(hi).t
    while (hi - lo > 1) {
        const std::size_t mid = (lo + hi) / 2;
        (nth(mid).t_us <= t_us ? lo : hi) = mid;
    }
    const Sample& a = nth(lo);
    const Sample& b = nth(hi);
    if (b.t_us == a.t_us) return b.pose;
    const double f = static_cast<double>(t_us - a.t_us) / static_cast<double>(b.t_us - a.t_us);
    return Pose{a.pose.x + f * (b.pose.x - a.pose.x), a.pose.y + f * (b.pose.y - a.pose.y),
                normalize_angle(a.pose.theta + f * normalize_angle(b.pose.theta - a.pose.theta))};
}

}  // namespace robot
