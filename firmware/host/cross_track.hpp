// robot-sim's measure of how well the robot keeps to its path: the largest distance of the
// true pose from the polyline of the run being driven (from where it started, through its
// waypoints), where that was, and how long the run took in simulated time. simStats reports
// them as xtrack_max_m, xtrack_x, xtrack_y and run_s.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "robot_core/robot.hpp"

namespace sim {

// Distance (metres) from (x, y) to the polyline through points (to the point if only one).
template <typename Point>
double polyline_distance(const std::vector<Point>& points, double x, double y) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Point& a = points[i];
        const Point& b = points[i + 1 < points.size() ? i + 1 : i];
        const double sx = b.x - a.x, sy = b.y - a.y, len2 = sx * sx + sy * sy;
        const double t = len2 > 0 ? std::clamp(((x - a.x) * sx + (y - a.y) * sy) / len2, 0.0, 1.0) : 0.0;
        best = std::min(best, std::hypot(a.x + t * sx - x, a.y + t * sy - y));
    }
    return best;
}

class CrossTrack {
public:
    // After each control step: a new auto run starts a new polyline; while driving, the
    // true pose is measured against it.
    void step(const robot::Robot& bot, const robot::Pose& truth, uint64_t now_us) {
        const bool driving = bot.mode() == robot::Mode::Auto && bot.state() == robot::State::Driving;
        if (driving && !driving_) {
            reset();
            path_ = {{bot.pose().x, bot.pose().y}};
            path_.insert(path_.end(), bot.path().begin(), bot.path().end());
            start_us_ = now_us;
        }
        if (driving_) end_us_ = now_us;  // the step that ended the run counts too
        driving_ = driving;
        if (!driving || path_.size() < 2) return;
        const double d = polyline_distance(path_, truth.x, truth.y);
        if (d > max_) {
            max_ = d;
            at_ = truth;
        }
    }
    void reset() { max_ = 0.0; at_ = {}; start_us_ = end_us_ = 0; }
    double max() const { return max_; }
    double run_seconds() const { return end_us_ > start_us_ ? (end_us_ - start_us_) / 1e6 : 0.0; }
    const robot::Pose& at() const { return at_; }

private:
    std::vector<robot::Waypoint> path_;
    bool driving_ = false;
    double max_ = 0.0;
    robot::Pose at_{};
    uint64_t start_us_ = 0, end_us_ = 0;
};

}  // namespace sim
