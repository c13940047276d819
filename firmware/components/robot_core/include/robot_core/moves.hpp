// The auto-mode queue: waypoints from `path add` and the thesis's relative moves
// (addForwardPath CM, addBackwardPath CM, addTurnLeftPath DEG, addTurnRightPath DEG), in
// the order they were sent. Consecutive waypoints are followed as one polyline; a relative
// move starts from the pose where the leg before it ended.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "robot_core/follower.hpp"
#include "robot_core/kinematics.hpp"
#include "robot_core/odometry.hpp"

namespace robot {

enum class LegKind { Waypoint, Straight, Turn };

struct Leg {
    LegKind kind;
    Waypoint wp{};       // Waypoint
    double amount = 0;   // Straight: metres, negative backwards; Turn: radians, positive left
};

// Drives one relative move from the pose it started at.
class RelativeMove {
public:
    RelativeMove(const Leg& leg, const Pose& start, double speed, double yaw_rate);
    Twist step(const Pose& pose);  // zero once done
    bool done() const { return done_; }

private:
    Leg leg_;
    Pose start_;
    double speed_, yaw_rate_;
    double last_theta_;
    double turned_ = 0.0;  // radians, positive left
    bool done_ = false;
};

class MoveQueue {
public:
    void clear();
    void add(const Leg& leg) { legs_.push_back(leg); }
    std::size_t size() const { return legs_.size(); }
    std::size_t done() const { return done_; }
    bool finished() const { return started_ && done_ >= legs_.size(); }
    void start(Follower& follower);
    // The twist for this step; advances through the legs.
    Twist step(const Pose& pose, Follower& follower, double speed, double yaw_rate);

private:
    void begin_leg(Follower& follower);

    std::vector<Leg> legs_;
    std::size_t done_ = 0;
    std::size_t group_end_ = 0;           // end of the waypoint group being followed
    std::optional<RelativeMove> move_;
    bool started_ = false;
};

}  // namespace robot
