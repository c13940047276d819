#include "robot_core/lidar.hpp"

#include <algorithm>
#include <cmath>

#include "robot_core/protocol.hpp"

namespace robot {

namespace {

constexpr double kDeg = kPi / 180.0;

std::array<uint8_t, 256> crc_table() {
    std::array<uint8_t, 256> t{};
    for (int i = 0; i < 256; ++i) {
        uint8_t c = static_cast<uint8_t>(i);
        for (int b = 0; b < 8; ++b) c = static_cast<uint8_t>((c & 0x80) ? (c << 1) ^ 0x4D : c << 1);
        t[i] = c;
    }
    return t;
}

uint16_t le16(const uint8_t* p) { return static_cast<uint16_t>(p[0] | (p[1] << 8)); }

// What a real packet holds: angles below 360°, twelve points spanning less than 30° (a turn
// of at most 30 Hz), a stamp below the wrap. CRC-8 alone passes one random packet in 256.
bool plausible(const uint8_t* b) {
    const int start = le16(b + 4), end = le16(b + 42);
    if (start >= 36000 || end >= 36000 || le16(b + 44) >= kLd06StampWrapMs) return false;
    return (end - start + 36000) % 36000 < 3000;
}

void put16(uint8_t* p, uint16_t v) {
    p[0] = static_cast<uint8_t>(v & 0xff);
    p[1] = static_cast<uint8_t>(v >> 8);
}

uint16_t centideg(double deg) {
    double d = std::fmod(deg, 360.0);
    if (d < 0) d += 360.0;
    return static_cast<uint16_t>(std::lround(d * 100.0) % 36000);
}

LidarPacket decode(const uint8_t* b) {
    LidarPacket p;
    p.speed_dps = le16(b + 2);
    p.start_deg = le16(b + 4) / 100.0;
    p.end_deg = le16(b + 42) / 100.0;
    p.stamp_ms = le16(b + 44);
    double span = p.end_deg - p.start_deg;
    if (span < 0) span += 360.0;  // the packet crosses 0°
    for (int i = 0; i < kLd06Points; ++i) {
        const uint8_t* q = b + 6 + 3 * i;
        double a = p.start_deg + span * i / (kLd06Points - 1);
        if (a >= 360.0) a -= 360.0;
        p.points[i] = {a, le16(q), q[2]};
    }
    return p;
}

}  // namespace

uint8_t ld06_crc(const uint8_t* data, std::size_t n) {
    static const std::array<uint8_t, 256> table = crc_table();
    uint8_t crc = 0;
    for (std::size_t i = 0; i < n; ++i) crc = table[(crc ^ data[i]) & 0xff];
    return crc;
}

std::array<uint8_t, kLd06PacketSize> encode_ld06(const LidarPacket& p) {
    std::array<uint8_t, kLd06PacketSize> b{};
    b[0] = kLd06Header;
    b[1] = kLd06VerLen;
    put16(&b[2], p.speed_dps);
    put16(&b[4], centideg(p.start_deg));
    for (int i = 0; i < kLd06Points; ++i) {
        put16(&b[6 + 3 * i], p.points[i].range_mm);
        b[8 + 3 * i] = p.points[i].intensity;
    }
    put16(&b[42], centideg(p.end_deg));
    put16(&b[44], static_cast<uint16_t>(p.stamp_ms % kLd06StampWrapMs));
    b[46] = ld06_crc(b.data(), kLd06PacketSize - 1);
    return b;
}

bool Ld06Parser::push(uint8_t byte) {
    if (len_ == 0 && byte != kLd06Header) {
        ++skipped_;
        return false;
    }
    if (len_ == 1 && byte != kLd06VerLen) {
        ++skipped_;
        len_ = byte == kLd06Header ? 1 : 0;  // a header may follow a stray 0x54
        return false;
    }
    buf_[len_++] = byte;
    if (len_ < kLd06PacketSize) return false;
    if (ld06_crc(buf_.data(), kLd06PacketSize - 1) != buf_[kLd06PacketSize - 1] || !plausible(buf_.data())) {
        ++crc_errors_;
        resync();
        return false;
    }
    len_ = 0;
    packet_ = decode(buf_.data());
    ++packets_;
    return true;
}

void Ld06Parser::resync() {
    for (std::size_t i = 1; i + 1 < kLd06PacketSize; ++i)
        if (buf_[i] == kLd06Header && buf_[i + 1] == kLd06VerLen) {
            std::copy(buf_.begin() + i, buf_.end(), buf_.begin());
            len_ = kLd06PacketSize - i;
            skipped_ += static_cast<uint32_t>(i);
            return;
        }
    skipped_ += kLd06PacketSize;
    len_ = buf_[kLd06PacketSize - 1] == kLd06Header ? 1 : 0;
}

bool ScanAssembler::add(const LidarPacket& p, uint64_t t_us, const Pose& pose) {
    const bool wrapped = started_ && p.start_deg < last_start_;
    if (wrapped) finish();
    if (!started_ || wrapped) {
        started_ = true;
        n_ = 0;
        first_ = pose;
    }
    last_start_ = p.start_deg;
    last_pose_ = pose;
    last_us_ = t_us;
    const Pose in_first = relative(first_, pose);
    const double c = std::cos(in_first.theta), s = std::sin(in_first.theta);
    for (const LidarPoint& q : p.points) {
        if (q.range_mm == 0 || q.range_mm > kLd06MaxRangeMm || n_ >= kMaxPoints) continue;
        const double r = q.range_mm * 1e-3, a = q.angle_deg * kDeg;
        const double lx = r * std::cos(a), ly = r * std::sin(a);
        xs_[n_] = static_cast<float>(in_first.x + c * lx - s * ly);
        ys_[n_] = static_cast<float>(in_first.y + s * lx + c * ly);
        ++n_;
    }
    return wrapped;
}

// Every point of the turn seen from where the robot was at its last packet.
void ScanAssembler::finish() {
    scan_.seq += 1;
    scan_.stamp_us = last_us_;
    scan_.raw_pose = last_pose_;
    scan_.range_mm.fill(0);
    const Pose end = relative(first_, last_pose_);  // the last pose in the first's frame
    const double c = std::cos(end.theta), s = std::sin(end.theta);
    for (std::size_t i = 0; i < n_; ++i) {
        const double dx = xs_[i] - end.x, dy = ys_[i] - end.y;
        const double x = c * dx + s * dy, y = -s * dx + c * dy;
        const double r = std::hypot(x, y);
        if (r < 1e-3 || r * 1000.0 > kLd06MaxRangeMm) continue;
        double deg = std::atan2(y, x) / kDeg;
        if (deg < 0) deg += 360.0;
        const int beam = static_cast<int>(std::lround(deg)) % Scan::kBeams;
        const uint16_t mm = static_cast<uint16_t>(std::lround(r * 1000.0));
        uint16_t& slot = scan_.range_mm[beam];
        if (slot == 0 || mm < slot) slot = mm;
    }
}

// The sensor's stamp to robot time: the newest packet in the UART arrived at most a few ms
// before it was read, so the smallest (read time - stamp) seen is the offset between the two
// clocks; it may grow slowly (1 ms a second) to follow a sensor clock that runs slow.
uint64_t Lidar::robot_time(uint16_t stamp_ms, uint64_t now_us) {
    if (!clock_known_) {
        unwrapped_ms_ = stamp_ms;
        offset_us_ = static_cast<int64_t>(now_us) - static_cast<int64_t>(stamp_ms) * 1000;
        offset_at_us_ = now_us;
        clock_known_ = true;
    } else {
        unwrapped_ms_ += (stamp_ms + kLd06StampWrapMs - last_stamp_) % kLd06StampWrapMs;
    }
    last_stamp_ = stamp_ms;
    return static_cast<uint64_t>(static_cast<int64_t>(unwrapped_ms_) * 1000 + offset_us_);
}

bool Lidar::poll(uint64_t now_us, const PoseHistory& history, const Pose& raw_now) {
    uint8_t buf[256];
    bool turned = false;
    std::size_t n;
    // what one step can hold: 230400 baud for 100 ms is 2880 bytes; the rest waits in the UART
    for (int reads = 0; reads < 32 && (n = port_.read(buf, sizeof buf)) > 0; ++reads)
        for (std::size_t i = 0; i < n; ++i) {
            if (!parser_.push(buf[i])) continue;
            const LidarPacket& p = parser_.packet();
            const uint64_t t = std::min(robot_time(p.stamp_ms, now_us), now_us);
            const auto pose = history.at(t);
            if (assembler_.add(p, t, pose ? *pose : raw_now)) {
                ++scans_;
                last_turn_us_ = now_us;
                turned = true;
            }
        }
    if (clock_known_) {  // the last packet read arrived just now: tighten the offset
        const int64_t candidate = static_cast<int64_t>(now_us) - static_cast<int64_t>(unwrapped_ms_) * 1000;
        const int64_t relaxed = offset_us_ + static_cast<int64_t>((now_us - offset_at_us_) / 1000);
        offset_us_ = (candidate < relaxed || candidate - offset_us_ > 1'000'000) ? candidate : relaxed;
        offset_at_us_ = now_us;
    }
    if (last_turn_us_ == 0) last_turn_us_ = now_us;  // stalled counts from the first poll
    return turned;
}

const char* Lidar::state(uint64_t now_us) const {
    if (silent_us(now_us) > kStalledUs) return "stalled";
    return scans_ == 0 ? "waiting" : "ok";
}

namespace {
std::string base64(const uint8_t* d, std::size_t n) {
    static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((n + 2) / 3 * 4);
    for (std::size_t i = 0; i < n; i += 3) {
        const uint32_t v = (d[i] << 16) | ((i + 1 < n ? d[i + 1] : 0) << 8) | (i + 2 < n ? d[i + 2] : 0);
        out += k[(v >> 18) & 63];
        out += k[(v >> 12) & 63];
        out += i + 1 < n ? k[(v >> 6) & 63] : '=';
        out += i + 2 < n ? k[v & 63] : '=';
    }
    return out;
}
}  // namespace

std::string scan_reply(const Scan& s) {
    uint8_t bytes[2 * Scan::kBeams];
    for (int i = 0; i < Scan::kBeams; ++i) put16(bytes + 2 * i, s.range_mm[i]);
    return std::to_string(s.seq) + " " + std::to_string(s.stamp_us) + " " + fmt(s.raw_pose.x) + " " +
           fmt(s.raw_pose.y) + " " + fmt(s.raw_pose.theta) + " " + base64(bytes, sizeof bytes);
}

}  // namespace robot
