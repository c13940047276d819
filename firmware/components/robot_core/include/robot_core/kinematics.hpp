// Differential drive in the map frame: x right, y down, heading from +x towards +y.
// A positive yaw rate turns towards +y, which seen from above is a right turn.
#pragma once

#include <algorithm>
#include <cmath>

namespace robot {

constexpr double kPi = 3.14159265358979323846;

inline double normalize_angle(double a) {
    a = std::fmod(a + kPi, 2.0 * kPi);
    if (a < 0) a += 2.0 * kPi;
    return a - kPi;
}

struct WheelSpeeds {
    double left = 0.0;   // rad/s, positive drives forward
    double right = 0.0;
};

struct Twist {
    double v = 0.0;      // m/s forward
    double w = 0.0;      // rad/s yaw rate, positive towards +y
};

// The two wheels' radii may differ (a calibrated robot, docs/CALIBRATION.md).
struct DiffDrive {
    double left_radius;
    double right_radius;
    double track_width;

    WheelSpeeds to_wheels(const Twist& t) const {
        return {(t.v + t.w * track_width / 2.0) / left_radius,
                (t.v - t.w * track_width / 2.0) / right_radius};
    }
    Twist to_twist(const WheelSpeeds& s) const {
        const double l = s.left * left_radius, r = s.right * right_radius;
        return {(l + r) / 2.0, (l - r) / track_width};
    }
};

// Scale both wheels down together so neither exceeds limit (keeps the path's curvature).
inline WheelSpeeds limit(WheelSpeeds s, double max_speed) {
    const double m = std::max(std::fabs(s.left), std::fabs(s.right));
    if (m > max_speed && m > 0) {
        s.left *= max_speed / m;
        s.right *= max_speed / m;
    }
    return s;
}

}  // namespace robot
