#include "robot_crypto/crypto.hpp"

#include <mbedtls/md.h>
// Mbed TLS 2.28 (Debian 12) declares mbedtls_ct_memcmp without C linkage guards; 3.6 has them.
extern "C" {
#include <mbedtls/constant_time.h>
}

#include <cstdlib>

#ifdef ESP_PLATFORM
#include <esp_random.h>
#else
#include <sys/random.h>
#endif

namespace robot_crypto {

bool hmac_sha256(std::string_view key, std::string_view message, uint8_t* out) {
    const mbedtls_md_info_t* md = mbedtls_md_info_from_type(MBEDTLS_MD_SHA256);
    return md != nullptr &&
           mbedtls_md_hmac(md, reinterpret_cast<const unsigned char*>(key.data()), key.size(),
                           reinterpret_cast<const unsigned char*>(message.data()), message.size(),
                           out) == 0;
}

bool PlatformCrypto::mac(std::string_view key, std::string_view message, uint8_t* out) {
    return hmac_sha256(key, message, out);
}

bool PlatformCrypto::equal(const uint8_t* a, const uint8_t* b, std::size_t n) {
    return mbedtls_ct_memcmp(a, b, n) == 0;
}

#ifdef ESP_PLATFORM
void PlatformCrypto::random(uint8_t* out, std::size_t n) { esp_fill_random(out, n); }
#else
// A nonce without real randomness would make the challenge replayable: never fall back.
void PlatformCrypto::random(uint8_t* out, std::size_t n) {
    std::size_t got = 0;
    while (got < n) {
        const ssize_t r = getrandom(out + got, n - got, 0);
        if (r <= 0) std::abort();
        got += static_cast<std::size_t>(r);
    }
}
#endif

}  // namespace robot_crypto
