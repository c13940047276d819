#include "sim_lidar.hpp"

#include <algorithm>
#include <cmath>

namespace sim {

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
}

void SimLidar::advance(uint64_t now_us, const robot::Pose& pose, const WorldMap* world, bool stopped,
                       bool noisy) {
    const double packet_s = robot::kLd06Points / p_.points_per_s;
    const double step_deg = 360.0 * p_.turns_per_s / p_.points_per_s;
    if (next_us_ == 0) next_us_ = now_us;
    if (stopped) {
        next_us_ = now_us;
        return;
    }
    std::normal_distribution<double> noise(0.0, p_.sigma_m);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    while (next_us_ <= now_us) {
        robot::LidarPacket pk;
        pk.speed_dps = static_cast<uint16_t>(std::lround(360.0 * p_.turns_per_s));
        pk.start_deg = head_deg_;
        pk.end_deg = std::fmod(head_deg_ + step_deg * (robot::kLd06Points - 1), 360.0);
        pk.stamp_ms = static_cast<uint16_t>((next_us_ / 1000) % robot::kLd06StampWrapMs);
        for (int i = 0; i < robot::kLd06Points; ++i) {
            const double deg = std::fmod(head_deg_ + step_deg * i, 360.0);
            robot::LidarPoint& q = pk.points[i];
            q.angle_deg = deg;
            double incidence = 1.0;
            const double max = robot::kLd06MaxRangeMm * 1e-3;
            const double a = pose.theta + deg * kDeg;
            const double r = world ? world->cast(pose.x, pose.y, a, max + 1.0, incidence) : max + 1.0;
            const bool lost = r > max || r < 0.02 || u(rng_) < p_.dropout ||
                              (incidence < p_.grazing_cos && u(rng_) > incidence / p_.grazing_cos);
            const double measured = std::clamp(r + noise(rng_), 0.02, max);
            q.range_mm = lost ? 0 : static_cast<uint16_t>(std::lround(measured * 1000.0));
            q.intensity = lost ? 0 : static_cast<uint8_t>(60 + 160 * incidence);
        }
        emit(pk, noisy);
        head_deg_ = std::fmod(head_deg_ + step_deg * robot::kLd06Points, 360.0);
        next_us_ += static_cast<uint64_t>(packet_s * 1e6);
    }
}

void SimLidar::emit(const robot::LidarPacket& p, bool noisy) {
    auto bytes = robot::encode_ld06(p);
    if (noisy)
        for (auto& b : bytes)
            if (std::uniform_int_distribution<int>(0, 199)(rng_) == 0) b ^= 0x5a;
    std::lock_guard<std::mutex> lock(mutex_);
    for (const uint8_t b : bytes) {
        if (fifo_.size() >= p_.uart_buffer) {
            ++overflowed_;
            continue;
        }
        fifo_.push_back(b);
    }
    ++packets_;
}

std::size_t SimLidar::read(uint8_t* out, std::size_t max) {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::size_t n = std::min(max, fifo_.size());
    std::copy(fifo_.begin(), fifo_.begin() + static_cast<long>(n), out);
    fifo_.erase(fifo_.begin(), fifo_.begin() + static_cast<long>(n));
    return n;
}

}  // namespace sim
