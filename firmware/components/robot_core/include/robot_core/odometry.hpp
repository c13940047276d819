// Dead reckoning from encoder tick deltas with exact arc integration. The raw pose is the
// dead reckoning alone, never corrected; the pose is it seen through a map-from-odometry
// offset that setPose and position fixes move (as ROS's map -> odom transform).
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
    // The same with the heading's change measured by a gyro instead of the wheels' difference
    // (which a track-width error or a slipping wheel distorts); the distance stays the wheels'.
    void update(int64_t dticks_left, int64_t dticks_right, double dtheta);
    void set_pose(const Pose& p);
    // The pose was `measured` when the raw pose read `raw_then`: take `gain` (0..1) of the
    // difference to what was believed then, and keep the motion driven since.
    void correct(const Pose& raw_then, const Pose& measured, double gain);
    const Pose& pose() const { return pose_; }
    const Pose& raw() const { return raw_; }

private:
    double rl_, rr_, b_;
    double ticks_;
    Pose raw_{};
    Pose offset_{};  // map from odometry
    Pose pose_{};    // offset_ ∘ raw_
};

}  // namespace robot
