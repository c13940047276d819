// robot-sim's lidar: an LD06 on the robot's axle, 0° ahead, turning clockwise seen from above
// at 10 turns a second, 4500 points a second in 47-byte packets of 12 on a 230400-baud UART.
// Each point is a ray cast in the true world from the true pose of its packet's time, with
// the sensor's noise, no return past 12 m, and returns lost at grazing angles. The bytes wait
// in a UART receive buffer that the core reads (robot::ByteSource), as on the ESP32.
#pragma once

#include <atomic>
#include <cstdint>
#include <deque>
#include <mutex>
#include <random>

#include "robot_core/hal.hpp"
#include "robot_core/lidar.hpp"
#include "robot_core/odometry.hpp"
#include "world_map.hpp"

namespace sim {

struct LidarParams {
    double turns_per_s = 10.0;
    double points_per_s = 4500.0;
    double sigma_m = 0.015;          // range noise: the LD06's ±45 mm as three sigma
    double dropout = 0.01;           // share of returns lost anyway
    double grazing_cos = 0.2;        // below this cosine of incidence (about 78°) returns fade out
    std::size_t uart_buffer = 4096;  // the ESP32 UART driver's receive buffer, bytes
};

class SimLidar : public robot::ByteSource {
public:
    SimLidar(LidarParams p, uint32_t seed) : p_(p), rng_(seed) {}
    // Physics thread: emit the packets due by now_us, seen from the true pose. stopped: the
    // head does not turn (no packets); noisy: one byte in 200 arrives flipped.
    void advance(uint64_t now_us, const robot::Pose& pose, const WorldMap* world, bool stopped = false,
                 bool noisy = false);
    std::size_t read(uint8_t* out, std::size_t max) override;  // the core's thread
    uint64_t packets() const { return packets_.load(); }
    uint64_t overflowed() const { return overflowed_.load(); }

private:
    void emit(const robot::LidarPacket& p, bool noisy);
    LidarParams p_;
    std::mt19937 rng_;
    uint64_t next_us_ = 0;
    double head_deg_ = 0.0;
    std::mutex mutex_;
    std::deque<uint8_t> fifo_;
    std::atomic<uint64_t> packets_{0}, overflowed_{0};
};

}  // namespace sim
