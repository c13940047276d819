#include "robot_core/odometry.hpp"

#include <cmath>

#include "robot_core/pose_history.hpp"

namespace robot {

Pose integrate_arc(const Pose& p, double dl, double dr, double track_width) {
    const double ds = (dl + dr) / 2.0;
    const double dth = (dl - dr) / track_width;  // left faster turns towards +y
    Pose out = p;
    if (std::fabs(dth) < 1e-9) {
        out.x += ds * std::cos(p.theta + dth / 2.0);
        out.y += ds * std::sin(p.theta + dth / 2.0);
    } else {
        const double radius = ds / dth;
        out.x += radius * (std::sin(p.theta + dth) - std::sin(p.theta));
        out.y -= radius * (std::cos(p.theta + dth) - std::cos(p.theta));
    }
    out.theta = normalize_angle(p.theta + dth);
    return out;
}

void Odometry::update(int64_t dticks_left, int64_t dticks_right) {
    const double per_rev = 2.0 * kPi / static_cast<double>(ticks_);
    raw_ = integrate_arc(raw_, static_cast<double>(dticks_left) * per_rev * rl_,
                         static_cast<double>(dticks_right) * per_rev * rr_, b_);
    pose_ = compose(offset_, raw_);
}

void Odometry::update(int64_t dticks_left, int64_t dticks_right, double dtheta) {
    const double per_rev = 2.0 * kPi / static_cast<double>(ticks_);
    const double ds = (static_cast<double>(dticks_left) * rl_ + static_cast<double>(dticks_right) * rr_) *
                      per_rev / 2.0;
    const double mid = raw_.theta + dtheta / 2.0;
    raw_ = {raw_.x + ds * std::cos(mid), raw_.y + ds * std::sin(mid), normalize_angle(raw_.theta + dtheta)};
    pose_ = compose(offset_, raw_);
}

namespace {
// The offset that shows `raw` as `p`: offset ∘ raw = p.
Pose offset_for(const Pose& p, const Pose& raw) {
    const double th = normalize_angle(p.theta - raw.theta), c = std::cos(th), s = std::sin(th);
    return {p.x - (c * raw.x - s * raw.y), p.y - (s * raw.x + c * raw.y), th};
}
}  // namespace

void Odometry::set_pose(const Pose& p) {
    offset_ = offset_for(p, raw_);
    pose_ = compose(offset_, raw_);
}

void Odometry::correct(const Pose& raw_then, const Pose& measured, double gain) {
    const Pose then = compose(offset_, raw_then);
    const Pose target{then.x + gain * (measured.x - then.x), then.y + gain * (measured.y - then.y),
                      then.theta + gain * normalize_angle(measured.theta - then.theta)};
    offset_ = offset_for(target, raw_then);
    pose_ = compose(offset_, raw_);
}

}  // namespace robot
