// A 360° lidar of the LDROBOT LD06 / LD19 class on a UART: bytes to packets (CRC-8 checked,
// resynchronised after garbage or a cut packet), packets to whole turns stamped with the
// robot's clock and the raw odometry pose at that time, each point de-skewed by the motion
// during the turn. Portable: the platform hands over the UART's bytes (hal.hpp ByteSource).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "robot_core/hal.hpp"
#include "robot_core/odometry.hpp"
#include "robot_core/pose_history.hpp"

namespace robot {

constexpr std::size_t kLd06PacketSize = 47;
constexpr int kLd06Points = 12;
constexpr uint8_t kLd06Header = 0x54, kLd06VerLen = 0x2C;
constexpr uint32_t kLd06StampWrapMs = 30000;  // the sensor's millisecond stamp wraps here
constexpr uint16_t kLd06MaxRangeMm = 12000;

// CRC-8 of the LD06 packet: polynomial 0x4D, initial 0, no reflection, no final xor.
uint8_t ld06_crc(const uint8_t* data, std::size_t n);

struct LidarPoint {
    double angle_deg = 0;   // clockwise seen from above, 0 ahead: the map frame's +theta
    uint16_t range_mm = 0;  // 0: no return
    uint8_t intensity = 0;
};

struct LidarPacket {
    uint16_t speed_dps = 0;  // the head's turn rate, degrees a second
    double start_deg = 0, end_deg = 0;
    uint16_t stamp_ms = 0;   // the sensor's clock, 0..29999
    std::array<LidarPoint, kLd06Points> points{};
};

// The 47 bytes of one packet (robot-sim's lidar writes them; tests build them).
std::array<uint8_t, kLd06PacketSize> encode_ld06(const LidarPacket& p);

class Ld06Parser {
public:
    // One byte in; true when it completed a packet with a right CRC (then packet() is it).
    bool push(uint8_t byte);
    const LidarPacket& packet() const { return packet_; }
    uint32_t packets() const { return packets_; }
    uint32_t crc_errors() const { return crc_errors_; }
    uint32_t skipped() const { return skipped_; }  // bytes dropped while looking for a header

private:
    void resync();  // after a bad CRC: the next header inside the bytes held, if any
    std::array<uint8_t, kLd06PacketSize> buf_{};
    std::size_t len_ = 0;
    LidarPacket packet_;
    uint32_t packets_ = 0, crc_errors_ = 0, skipped_ = 0;
};

// One turn, 1° a beam in the robot's frame at its stamp: beam i looks i degrees clockwise of
// ahead; its range is the nearest return that fell within half a degree of it.
struct Scan {
    static constexpr int kBeams = 360;
    uint32_t seq = 0;
    uint64_t stamp_us = 0;   // robot time of the turn's last packet
    Pose raw_pose;           // the raw odometry (never corrected) at stamp_us
    std::array<uint16_t, kBeams> range_mm{};
};

class ScanAssembler {
public:
    static constexpr std::size_t kMaxPoints = 720;  // an LD06 turn at 10 Hz has about 450
    // A packet that the robot received at robot time t_us, the raw pose then being `pose`.
    // True when this packet started a new turn and the one before it is complete (scan()).
    bool add(const LidarPacket& p, uint64_t t_us, const Pose& pose);
    const Scan& scan() const { return scan_; }

private:
    void finish();
    std::array<float, kMaxPoints> xs_{}, ys_{};  // in the frame of the turn's first pose
    std::size_t n_ = 0;
    Pose first_{}, last_pose_{};
    uint64_t last_us_ = 0;
    double last_start_ = -1;
    bool started_ = false;
    Scan scan_;
};

// The lidar as the robot sees it: reads the UART each control step, maps the sensor's clock
// to the robot's, and keeps the newest whole turn.
class Lidar {
public:
    static constexpr uint64_t kStalledUs = 1'000'000;  // no turn this long: the head stopped
    explicit Lidar(ByteSource& port) : port_(port) {}
    // Everything the UART holds now; true if a turn completed.
    bool poll(uint64_t now_us, const PoseHistory& history, const Pose& raw_now);
    bool has_scan() const { return scans_ > 0; }
    const Scan& scan() const { return assembler_.scan(); }
    uint32_t scans() const { return scans_; }
    const Ld06Parser& parser() const { return parser_; }
    // waiting (no turn yet), ok, or stalled (no turn for kStalledUs)
    const char* state(uint64_t now_us) const;
    uint64_t silent_us(uint64_t now_us) const { return now_us - last_turn_us_; }

private:
    uint64_t robot_time(uint16_t stamp_ms, uint64_t now_us);
    ByteSource& port_;
    Ld06Parser parser_;
    ScanAssembler assembler_;
    uint32_t scans_ = 0;
    uint64_t last_turn_us_ = 0;
    bool clock_known_ = false;
    uint16_t last_stamp_ = 0;
    uint64_t unwrapped_ms_ = 0;  // the sensor's clock, unwrapped
    int64_t offset_us_ = 0;      // robot time minus sensor time
    uint64_t offset_at_us_ = 0;
};

// getScan's reply: SEQ T_US X Y THETA and the 360 ranges as base64 of little-endian uint16 mm.
std::string scan_reply(const Scan& s);

}  // namespace robot
