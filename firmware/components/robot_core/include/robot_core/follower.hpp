// Waypoint follower for auto mode. It keeps the robot in the corridor of the polyline it was
// sent: it steers to a look-ahead point on the current segment (never past its end, so it
// never cuts a corner), slows to a stop before a corner sharper than corner_angle and turns
// on the spot to the next segment, and slows for the last waypoint.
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
    double spot_yaw_rate = 1.5;    // rad/s, turning on the spot
    double k_heading = 4.0;        // yaw rate per radian of heading error
    double k_slow = 1.5;           // 1/s: speed = k_slow * distance before a stop
    double min_speed = 0.02;       // m/s: the crawl that finishes a stop
    double lookahead = 0.08;       // m: the aim point's lead on the segment
    double turn_in_place = 0.7;    // rad: beyond this heading error, turn without driving
    double corner_angle = 0.3;     // rad: a sharper corner is taken stopped, on the spot
    double align_tolerance = 0.05; // rad: turning on the spot ends within this
    double waypoint_tolerance = 0.04;  // m: at most this far from a corner that is passed
    double stop_tolerance = 0.01;  // m: a corner taken stopped is passed this short of it
    double goal_tolerance = 0.01;
};

class Follower {
public:
    explicit Follower(FollowerParams p = {}) : p_(p) {}

    void set_path(std::vector<Waypoint> path);
    void clear() { set_path({}); }
    // The twist to drive now; marks waypoints passed. Zero once arrived.
    Twist step(const Pose& pose);
    // Whether both wheels stand still now (the robot tells it before each step): a turn on the
    // spot starts and ends at a standstill, so that neither wheel reverses while it turns.
    void set_still(bool still) { still_ = still; }
    bool arrived() const { return !path_.empty() && index_ >= path_.size(); }
    std::size_t index() const { return index_; }
    std::size_t size() const { return path_.size(); }
    const std::vector<Waypoint>& path() const { return path_; }
    FollowerParams& params() { return p_; }
    // The signed distance of pose from the segment driven now (positive on its +y side,
    // which seen from above is right of the direction of travel); 0 with nothing to follow.
    double cross_track(const Pose& pose) const;

private:
    bool passed(const Pose& pose) const;
    void advance(const Pose& pose);
    double turn_at(std::size_t i) const;  // the heading change at waypoint i (0 at the last)
    Twist track(const Pose& pose) const;

    FollowerParams p_;
    std::vector<Waypoint> path_;
    std::size_t index_ = 0;
    Waypoint from_{0, 0};    // the current segment runs from_ -> path_[index_]
    bool started_ = false;
    bool aligning_ = false;  // turning on the spot after a stop at a corner
    bool turning_ = false;   // the turn has started (the robot stood still first)
    bool still_ = true;
};

}  // namespace robot
