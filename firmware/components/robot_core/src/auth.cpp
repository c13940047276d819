#include "robot_core/auth.hpp"

#include "robot_core/protocol.hpp"

namespace robot {

namespace {

// Served before authentication: enough to find, greet, prove and leave.
bool always_served(std::string_view cmd) {
    return cmd == "ping" || cmd == "help" || cmd == "close";
}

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

AuthGate::Result AuthGate::on_request(std::string_view line) {
    const auto w = split_words(line);
    const std::string_view cmd = w.empty() ? std::string_view() : w[0];
    if (cmd == "hello") return hello();
    if (cmd == "auth") return auth(w.size() > 1 ? w[1] : std::string_view(), w.size() == 2);
    if (authenticated() || always_served(cmd) || w.empty()) return {Verdict::Serve, {}};
    return {Verdict::Reply, "error unauthorized"};
}

AuthGate::Result AuthGate::hello() {
    if (!required()) return {Verdict::Reply, "open"};
    uint8_t bytes[kNonceBytes];
    crypto_->random(bytes, sizeof bytes);
    nonce_ = to_hex(bytes, sizeof bytes);
    return {Verdict::Reply, "nonce " + nonce_};
}

// Every nonce answers one auth attempt, right or wrong: a digest is never accepted twice.
AuthGate::Result AuthGate::auth(std::string_view digest_hex, bool one_argument) {
    if (!required()) return {Verdict::Reply, "ok"};
    uint8_t mac[AuthCrypto::kMacBytes];
    const std::string nonce = std::move(nonce_);
    nonce_.clear();
    if (!one_argument || nonce.empty() || !from_hex(digest_hex, mac, sizeof mac) ||
        !crypto_->verify(key_, nonce, mac))
        return fail();
    authenticated_ = true;
    return {Verdict::Reply, "ok"};
}

AuthGate::Result AuthGate::fail() {
    ++failures_;
    return {failures_ >= kMaxFailures ? Verdict::FailClose : Verdict::Fail, "error auth failed"};
}

}  // namespace robot
