// polyline_distance, for any point type with x and y.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

namespace sim {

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

}  // namespace sim
