#include "robot_core/odometry.hpp"

#include <cmath>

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
    pose_ = integrate_arc(pose_, static_cast<double>(dticks_left) * per_rev * rl_,
                          static_cast<double>(dticks_right) * per_rev * rr_, b_);
}

}  // namespace robot
