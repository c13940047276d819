// Waypoint follower for auto mode: go-to-point with heading control, turning in place
// when the next waypoint is well off the nose, slowing for the last waypoint.
#pragma once

#include <cstddef>
#include <vector>

#include "robot_core/kinematics.hpp"
#include "robot_core/odometry.hpp"

namespace robot {

struct Waypoint {
    double x;
    double y;
};

struct FollowerParams {
    double cruise = 0.25;          // m/s
    double max_yaw_rate = 3.0;     // rad/s
    double k_heading = 4.0;        // yaw rate per radian of heading error
    double k_slow = 1.5;           // 1/s: speed = k_slow * distance near the goal
    double turn_in_place = 0.7;    // rad: beyond this heading error, turn without driving
    double waypoint_tolerance = 0.04;
    double goal_tolerance = 0.015;
};

class Follower {
public:
    explicit Follower(FollowerParams p = {}) : p_(p) {}

    void set_path(std::vector<Waypoint> path) { path_ = std::move(path); index_ = 0; }
    void clear() { path_.clear(); index_ = 0; }
    // The twist to drive now; marks waypoints passed. Zero once arrived.
    Twist step(const Pose& pose);
    bool arrived() const { return !path_.empty() && index_ >= path_.size(); }
    std::size_t index() const { return index_; }
    std::size_t size() const { return path_.size(); }
    const std::vector<Waypoint>& path() const { return path_; }
    FollowerParams& params() { return p_; }

private:
    FollowerParams p_;
    std::vector<Waypoint> path_;
    std::size_t index_ = 0;
};

}  // namespace robot
