// Mutual authentication and the protected session of one connection (docs/SECURITY.md).
// `hello` gives the robot's nonce; `auth CNONCE TAG` carries the client's nonce and its proof;
// `ok PROOF` is the robot's. From then on every line, both ways, is sealed by SealedChannel.
// Until then only ping, help, hello, auth and close are served. The crypto is the platform's.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "robot_core/sealed_channel.hpp"

namespace robot {

class AuthGate {
public:
    // Serve: run `body`. Reply: answer `text`. Authenticated: answer `text` (ok PROOF), the
    // session is sealed from the next line. Fail/FailClose: a wrong key, answer late.
    // Broken: a line failed its seal; answer `text` unsealed, stop and close.
    enum class Verdict { Serve, Reply, Authenticated, Fail, FailClose, Broken };
    struct Result {
        Verdict verdict;
        std::string text;
        std::string body;  // for Serve: the command, unsealed
    };
    static constexpr int kMaxFailures = 3;
    static constexpr std::size_t kNonceBytes = 16;

    // An empty key leaves the link open: every command is served and `hello` answers `open`.
    AuthGate(std::string_view key, AuthCrypto* crypto) : key_(key), crypto_(crypto) {}
    Result on_request(std::string_view line);
    // A reply on its way out: sealed once the session is.
    std::string outgoing(std::string_view text);
    bool required() const { return !key_.empty(); }
    bool authenticated() const { return key_.empty() || authenticated_; }
    bool sealed() const { return channel_.has_value(); }
    int failures() const { return failures_; }
    // The longest raw line a sealed session may send for a body of max_line bytes.
    static std::size_t raw_limit(std::size_t max_line) { return max_line + SealedChannel::kOverhead; }

private:
    Result unseal(std::string_view line);
    Result hello();
    Result auth(std::string_view client_nonce, std::string_view tag_hex, std::size_t words);
    Result fail();

    std::string key_;
    AuthCrypto* crypto_;
    std::string nonce_;  // hex text of the open challenge; empty when none is open
    bool authenticated_ = false;
    int failures_ = 0;
    std::optional<SealedChannel> channel_;
};

// The handshake's messages (domain-separated, so one can never stand in for another):
// HMAC-SHA256(key, "pathbot-auth1 " ROLE " " ROBOT_NONCE " " CLIENT_NONCE), ROLE one of
// client (the client's proof), robot (the robot's proof), session (the session key).
std::string handshake_message(std::string_view role, std::string_view robot_nonce,
                              std::string_view client_nonce);

}  // namespace robot
