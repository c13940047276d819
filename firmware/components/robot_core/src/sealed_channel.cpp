#include "robot_core/sealed_channel.hpp"

namespace robot {

namespace {

int hex_value(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    return -1;
}

}  // namespace

std::string to_hex(const uint8_t* data, std::size_t n) {
    static const char digits[] = "0123456789abcdef";
    std::string s(2 * n, '0');
    for (std::size_t i = 0; i < n; ++i) {
        s[2 * i] = digits[data[i] >> 4];
        s[2 * i + 1] = digits[data[i] & 0xF];
    }
    return s;
}

bool from_hex(std::string_view hex, uint8_t* out, std::size_t n) {
    if (hex.size() != 2 * n) return false;
    for (std::size_t i = 0; i < n; ++i) {
        const int hi = hex_value(hex[2 * i]), lo = hex_value(hex[2 * i + 1]);
        if (hi < 0 || lo < 0) return false;
        out[i] = static_cast<uint8_t>(hi << 4 | lo);
    }
    return true;
}

bool AuthCrypto::verify(std::string_view key, std::string_view message, const uint8_t* tag,
                        std::size_t n) {
    uint8_t expected[kMacBytes];
    return n <= kMacBytes && mac(key, message, expected) && equal(expected, tag, n);
}

std::string SealedChannel::tag_input(char dir, uint64_t seq, std::string_view body) const {
    std::string m(1, dir);
    m += ' ';
    m += std::to_string(seq);
    m += ' ';
    m += body;
    return m;
}

// Exactly "SEQ TAG BODY" with SEQ the next expected number in its shortest decimal form.
bool SealedChannel::open(std::string_view line, std::string& body) {
    const std::string seq = std::to_string(next_in_);
    const std::size_t tag_at = seq.size() + 1, body_at = tag_at + 2 * kTagBytes + 1;
    if (line.size() < body_at || line.compare(0, seq.size(), seq) != 0 ||
        line[seq.size()] != ' ' || line[body_at - 1] != ' ')
        return false;
    uint8_t tag[kTagBytes];
    if (!from_hex(line.substr(tag_at, 2 * kTagBytes), tag, kTagBytes)) return false;
    const std::string_view b = line.substr(body_at);
    if (!crypto_->verify(key_, tag_input(in_, next_in_, b), tag, kTagBytes)) return false;
    ++next_in_;
    body.assign(b);
    return true;
}

std::string SealedChannel::seal(std::string_view body) {
    uint8_t mac[AuthCrypto::kMacBytes] = {};
    // if the library fails, the all-zero tag fails the peer's check, which ends the session
    (void)crypto_->mac(key_, tag_input(out_, next_out_, body), mac);
    std::string line = std::to_string(next_out_++);
    line += ' ';
    line += to_hex(mac, kTagBytes);
    line += ' ';
    line += body;
    return line;
}

}  // namespace robot
