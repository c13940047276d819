// Challenge and response of one connection (docs/SECURITY.md). `hello` gives a fresh nonce;
// `auth HEX` must carry HMAC-SHA256(key, the nonce's hex text). Until then only ping, help,
// hello, auth and close are served. The crypto is the platform's (AuthCrypto).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace robot {

// Randomness and HMAC of the platform: Mbed TLS on both, plus esp_fill_random or getrandom.
class AuthCrypto {
public:
    static constexpr std::size_t kMacBytes = 32;
    virtual ~AuthCrypto() = default;
    virtual void random(uint8_t* out, std::size_t n) = 0;
    // True when mac is HMAC-SHA256(key, message); compares in constant time.
    virtual bool verify(std::string_view key, std::string_view message, const uint8_t* mac) = 0;
};

class AuthGate {
public:
    enum class Verdict { Serve, Reply, Fail, FailClose };
    struct Result {
        Verdict verdict;
        std::string text;  // the reply for Reply, Fail and FailClose
    };
    static constexpr int kMaxFailures = 3;
    static constexpr std::size_t kNonceBytes = 16;

    // An empty key leaves the link open: every command is served and `hello` answers `open`.
    AuthGate(std::string_view key, AuthCrypto* crypto) : key_(key), crypto_(crypto) {}
    Result on_request(std::string_view line);
    bool required() const { return !key_.empty(); }
    bool authenticated() const { return key_.empty() || authenticated_; }
    int failures() const { return failures_; }

private:
    Result hello();
    Result auth(std::string_view digest_hex, bool one_argument);
    Result fail();

    std::string key_;
    AuthCrypto* crypto_;
    std::string nonce_;  // hex text of the open challenge; empty when none is open
    bool authenticated_ = false;
    int failures_ = 0;
};

// Lowercase hex of bytes, and back (exactly 2*n lowercase hex digits, or false).
std::string to_hex(const uint8_t* data, std::size_t n);
bool from_hex(std::string_view hex, uint8_t* out, std::size_t n);

}  // namespace robot
