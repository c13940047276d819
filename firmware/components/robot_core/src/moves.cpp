#include "robot_core/moves.hpp"

#include <algorithm>
#include <cmath>

namespace robot {

namespace {
constexpr double kStraightTolerance = 0.005;  // m
constexpr double kTurnTolerance = 0.02;       // rad
constexpr double kHeadingGain = 3.0;          // yaw rate per radian off the line
}  // namespace

RelativeMove::RelativeMove(const Leg& leg, const Pose& start, double speed, double yaw_rate)
    : leg_(leg), start_(start), speed_(speed), yaw_rate_(yaw_rate), last_theta_(start.theta) {}

Twist RelativeMove::step(const Pose& pose) {
    if (done_) return {};
    Twist t;
    if (leg_.kind == LegKind::Straight) {
        // progress along the start heading; hold that heading
        const double along = (pose.x - start_.x) * std::cos(start_.theta) +
                             (pose.y - start_.y) * std::sin(start_.theta);
        const double left = std::fabs(leg_.amount) - std::fabs(along);
        if (left <= kStraightTolerance) { done_ = true; return {}; }
        const double dir = leg_.amount >= 0 ? 1.0 : -1.0;
        t.v = dir * std::min(speed_, std::max(0.03, 1.5 * left));
        t.w = std::clamp(kHeadingGain * normalize_angle(start_.theta - pose.theta), -yaw_rate_, yaw_rate_);
    } else {
        // a left turn is towards -y: a negative yaw rate in the map frame
        turned_ += -normalize_angle(pose.theta - last_theta_);  // accumulated, any size
        last_theta_ = pose.theta;
        const double left = leg_.amount - turned_;
        if (std::fabs(left) <= kTurnTolerance) { done_ = true; return {}; }
        const double rate = std::min(yaw_rate_, std::max(0.3, 3.0 * std::fabs(left)));
        t.w = left > 0 ? -rate : rate;
    }
    return t;
}

void MoveQueue::clear() {
    legs_.clear();
    done_ = group_end_ = 0;
    move_.reset();
    started_ = false;
}

void MoveQueue::start(Follower& follower) {
    done_ = group_end_ = 0;
    move_.reset();
    started_ = true;
    begin_leg(follower);
}

// A waypoint group goes to the follower; a relative move takes its start pose on its first step.
void MoveQueue::begin_leg(Follower& follower) {
    move_.reset();
    if (done_ >= legs_.size()) return;
    if (legs_[done_].kind == LegKind::Waypoint) {
        std::vector<Waypoint> group;
        group_end_ = done_;
        while (group_end_ < legs_.size() && legs_[group_end_].kind == LegKind::Waypoint)
            group.push_back(legs_[group_end_++].wp);
        follower.set_path(std::move(group));
    }
}

Twist MoveQueue::step(const Pose& pose, Follower& follower, double speed, double yaw_rate) {
    while (started_ && done_ < legs_.size()) {
        if (legs_[done_].kind == LegKind::Waypoint) {
            const std::size_t first = group_end_ - follower.size();
            const Twist t = follower.step(pose);
            done_ = first + follower.index();
            if (!follower.arrived()) return t;
            done_ = group_end_;
        } else {
            if (!move_) move_.emplace(legs_[done_], pose, speed, yaw_rate);
            const Twist out = move_->step(pose);
            if (!move_->done()) return out;
            ++done_;
        }
        begin_leg(follower);
    }
    return {};
}

}  // namespace robot
