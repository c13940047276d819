// A session protected by a message authentication code: every line is `SEQ TAG BODY`, TAG
// the first 16 bytes (hex) of HMAC-SHA256(session key, DIR " " SEQ " " BODY), DIR `c` for the
// client's lines and `r` for the robot's, SEQ counting each direction's lines from 0. A line
// injected, changed, replayed, reordered or dropped fails the next check (docs/SECURITY.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace robot {

// Randomness, HMAC-SHA256 and constant-time comparison of the platform (robot_crypto: Mbed TLS
// with esp_fill_random or getrandom). Nothing here is hand-written crypto.
class AuthCrypto {
public:
    static constexpr std::size_t kMacBytes = 32;
    virtual ~AuthCrypto() = default;
    virtual void random(uint8_t* out, std::size_t n) = 0;
    // out[kMacBytes] = HMAC-SHA256(key, message); false if the library failed.
    virtual bool mac(std::string_view key, std::string_view message, uint8_t* out) = 0;
    // True when a and b (n bytes) are equal; takes the same time whatever they hold.
    virtual bool equal(const uint8_t* a, const uint8_t* b, std::size_t n) = 0;
    // True when tag (n <= kMacBytes bytes) is the start of HMAC-SHA256(key, message).
    bool verify(std::string_view key, std::string_view message, const uint8_t* tag,
                std::size_t n = kMacBytes);
};

class SealedChannel {
public:
    static constexpr std::size_t kTagBytes = 16;
    // "SEQ TAG ": up to 20 digits, a space, the tag's hex, a space.
    static constexpr std::size_t kOverhead = 20 + 1 + 2 * kTagBytes + 1;

    // session_key: the raw bytes of the derived key; inbound/outbound: the direction letters.
    SealedChannel(AuthCrypto* crypto, std::string session_key, char inbound, char outbound)
        : crypto_(crypto), key_(std::move(session_key)), in_(inbound), out_(outbound) {}
    // The body of the next inbound line, or false if it is not exactly that.
    bool open(std::string_view line, std::string& body);
    std::string seal(std::string_view body);

private:
    std::string tag_input(char dir, uint64_t seq, std::string_view body) const;

    AuthCrypto* crypto_;
    std::string key_;
    char in_, out_;
    uint64_t next_in_ = 0, next_out_ = 0;
};

// Lowercase hex of bytes, and back (exactly 2*n lowercase hex digits, or false).
std::string to_hex(const uint8_t* data, std::size_t n);
bool from_hex(std::string_view hex, uint8_t* out, std::size_t n);

}  // namespace robot
