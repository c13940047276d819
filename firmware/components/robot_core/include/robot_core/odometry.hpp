// Dead reckoning from encoder tick deltas with exact arc integration.
#pragma once

#include <cstdint>

#include "robot_core/kinematics.hpp"

namespace robot {

struct Pose {
    double x = 0.0;
    double y = 0.0;
    double theta = 0.0;
};

// Advance a pose along the arc that wheel travels dl and dr (metres) describe.
Pose integrate_arc(const Pose& p, double dl, double dr, double track_width);

class Odometry {
public:
    Odometry(double wheel_radius, double track_width, double ticks_per_rev)
        : rl_(wheel_radius), rr_(wheel_radius), b_(track_width), ticks_(ticks_per_rev) {}
    // New dimensions (runtime parameters, calibration); the pose is kept.
    void set_geometry(double left_radius, double right_radius, double track_width) {
        rl_ = left_radius, rr_ = right_radius, b_ = track_width;
    }

    void update(int64_t dticks_left, int64_t dticks_right);
    void set_pose(const Pose& p) { pose_ = p; pose_.theta = normalize_angle(p.theta); }
    const Pose& pose() const { return pose_; }

private:
    double rl_, rr_, b_;
    double ticks_;
    Pose pose_{};
};

}  // namespace robot
