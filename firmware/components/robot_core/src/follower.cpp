#include "robot_core/follower.hpp"

#include <algorithm>
#include <cmath>

namespace robot {

namespace {

double heading(const Waypoint& a, const Waypoint& b) { return std::atan2(b.y - a.y, b.x - a.x); }

}  // namespace

void Follower::set_path(std::vector<Waypoint> path) {
    path_ = std::move(path);
    index_ = 0;
    started_ = false;
    aligning_ = turning_ = false;
}

double Follower::turn_at(std::size_t i) const {
    if (i + 1 >= path_.size()) return 0.0;
    const Waypoint& a = i == 0 ? from_ : path_[i - 1];
    return std::fabs(normalize_angle(heading(path_[i], path_[i + 1]) - heading(a, path_[i])));
}

// The last waypoint is reached within goal_tolerance. A corner taken stopped is passed when
// the robot's projection on the segment is within stop_tolerance of it (and the robot within
// waypoint_tolerance); one taken at speed, when the projection reaches it.
bool Follower::passed(const Pose& pose) const {
    const Waypoint& b = path_[index_];
    const double dist = std::hypot(b.x - pose.x, b.y - pose.y);
    if (index_ + 1 == path_.size()) return dist <= p_.goal_tolerance;
    const double sx = b.x - from_.x, sy = b.y - from_.y;
    const double len = std::hypot(sx, sy);
    if (len < 1e-9) return dist <= p_.waypoint_tolerance;
    const double s = ((pose.x - from_.x) * sx + (pose.y - from_.y) * sy) / len;
    if (turn_at(index_) > p_.corner_angle)
        return dist <= p_.waypoint_tolerance && s >= len - p_.stop_tolerance;
    return s >= len || dist <= p_.waypoint_tolerance;
}

void Follower::advance(const Pose& pose) {
    const bool first = !started_;
    if (first) {  // the first segment runs from where the robot is
        from_ = {pose.x, pose.y};
        started_ = true;
    }
    while (index_ < path_.size() && passed(pose)) {
        aligning_ = turn_at(index_) > p_.corner_angle;
        turning_ = false;
        from_ = path_[index_];
        ++index_;
    }
    if (first) aligning_ = true;  // and the robot turns to it on the spot first
}

Twist Follower::step(const Pose& pose) {
    if (path_.empty()) return {};
    advance(pose);
    if (index_ >= path_.size()) return {};
    const Waypoint& b = path_[index_];
    if (aligning_) {
        const double err = normalize_angle(heading(from_, b) - pose.theta);
        if (!turning_ && std::fabs(err) <= p_.align_tolerance) aligning_ = false;  // no turn needed
        else if (!turning_ && !still_) return {};  // stop first
        else if (std::fabs(err) > p_.align_tolerance) {
            turning_ = true;
            return {0.0, std::clamp(p_.k_heading * err, -p_.spot_yaw_rate, p_.spot_yaw_rate)};
        } else if (!still_) {
            return {};  // turned: stand still again before driving on
        } else {
            aligning_ = turning_ = false;
        }
    }
    return track(pose);
}

// Steer to the point lookahead metres ahead of the robot's projection on the segment, clipped
// to the segment's end; drive at cruise, slowed by the heading error and before a stop.
Twist Follower::track(const Pose& pose) const {
    const Waypoint& b = path_[index_];
    const double sx = b.x - from_.x, sy = b.y - from_.y;
    const double len = std::hypot(sx, sy);
    double ax = b.x, ay = b.y, remaining = std::hypot(b.x - pose.x, b.y - pose.y);
    if (len > 1e-9) {
        const double ux = sx / len, uy = sy / len;
        const double s = std::clamp((pose.x - from_.x) * ux + (pose.y - from_.y) * uy, 0.0, len);
        const double aim = std::min(len, s + p_.lookahead);
        ax = from_.x + ux * aim;
        ay = from_.y + uy * aim;
        remaining = std::max(len - s, 0.0);
    }
    const double err = normalize_angle(std::atan2(ay - pose.y, ax - pose.x) - pose.theta);
    Twist t;
    t.w = std::clamp(p_.k_heading * err, -p_.max_yaw_rate, p_.max_yaw_rate);
    if (std::fabs(err) > p_.turn_in_place) return t;
    double v = p_.cruise * std::cos(err);
    const bool stop_at_end = index_ + 1 == path_.size() || turn_at(index_) > p_.corner_angle;
    if (stop_at_end) v = std::min(v, p_.k_slow * remaining + p_.min_speed);
    t.v = std::max(0.0, v);
    return t;
}

double Follower::cross_track(const Pose& pose) const {
    if (!started_ || index_ >= path_.size()) return 0.0;
    const Waypoint& b = path_[index_];
    const double dx = b.x - from_.x, dy = b.y - from_.y;
    const double len = std::hypot(dx, dy);
    if (len < 1e-9) return 0.0;
    return (dx * (pose.y - from_.y) - dy * (pose.x - from_.x)) / len;
}

}  // namespace robot
