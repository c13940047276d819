// The platform's AuthCrypto: HMAC-SHA256 and constant-time comparison from Mbed TLS (ESP-IDF's
// mbedtls component on the robot, Debian's libmbedtls on the host), randomness from
// esp_fill_random on the robot and getrandom() (the OS CSPRNG) on the host.
#pragma once

#include "robot_core/auth.hpp"

namespace robot_crypto {

class PlatformCrypto : public robot::AuthCrypto {
public:
    void random(uint8_t* out, std::size_t n) override;
    bool mac(std::string_view key, std::string_view message, uint8_t* out) override;
    bool equal(const uint8_t* a, const uint8_t* b, std::size_t n) override;
};

// HMAC-SHA256(key, message) into out[32]; false if Mbed TLS fails.
bool hmac_sha256(std::string_view key, std::string_view message, uint8_t* out);

}  // namespace robot_crypto
