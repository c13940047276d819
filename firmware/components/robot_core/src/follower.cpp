#include "robot_core/follower.hpp"

#include <algorithm>
#include <cmath>

namespace robot {

Twist Follower::step(const Pose& pose) {
    while (index_ < path_.size()) {
        const bool last = index_ + 1 == path_.size();
        const double dx = path_[index_].x - pose.x, dy = path_[index_].y - pose.y;
        const double dist = std::hypot(dx, dy);
        if (dist > (last ? p_.goal_tolerance : p_.waypoint_tolerance)) break;
        ++index_;
    }
    if (index_ >= path_.size()) return {};
    const bool last = index_ + 1 == path_.size();
    const Waypoint& wp = path_[index_];
    const double dx = wp.x - pose.x, dy = wp.y - pose.y;
    const double dist = std::hypot(dx, dy);
    const double err = normalize_angle(std::atan2(dy, dx) - pose.theta);
    Twist t;
    t.w = std::clamp(p_.k_heading * err, -p_.max_yaw_rate, p_.max_yaw_rate);
    if (std::fabs(err) > p_.turn_in_place) return t;
    double v = p_.cruise * std::cos(err);
    if (last) v = std::min(v, p_.k_slow * dist);
    // Near a waypoint the heading error grows fast; slow down so the turn stays tight.
    t.v = std::max(0.0, v);
    return t;
}

}  // namespace robot
