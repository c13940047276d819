#include "robot_core/auth.hpp"

#include "robot_core/protocol.hpp"

namespace robot {

namespace {

// Served before authentication: enough to find, greet, prove and leave.
bool always_served(std::string_view cmd) {
    return cmd == "ping" || cmd == "help" || cmd == "close";
}

}  // namespace

std::string handshake_message(std::string_view role, std::string_view robot_nonce,
                              std::string_view client_nonce) {
    std::string m = "pathbot-auth1 ";
    m += role;
    m += ' ';
    m += robot_nonce;
    m += ' ';
    m += client_nonce;
    return m;
}

AuthGate::Result AuthGate::on_request(std::string_view line) {
    if (channel_) return unseal(line);
    const auto w = split_words(line);
    const std::string_view cmd = w.empty() ? std::string_view() : w[0];
    if (cmd == "hello") return hello();
    if (cmd == "auth")
        return auth(w.size() > 1 ? w[1] : std::string_view(), w.size() > 2 ? w[2] : std::string_view(),
                    w.size());
    if (authenticated() || always_served(cmd) || w.empty()) return {Verdict::Serve, {}, std::string(line)};
    return {Verdict::Reply, "error unauthorized", {}};
}

std::string AuthGate::outgoing(std::string_view text) {
    return channel_ ? channel_->seal(text) : std::string(text);
}

AuthGate::Result AuthGate::unseal(std::string_view line) {
    Result r{Verdict::Serve, {}, {}};
    if (!channel_->open(line, r.body))
        return {Verdict::Broken, "error session broken: a line failed its seal", {}};
    const auto w = split_words(r.body);
    if (!w.empty() && (w[0] == "hello" || w[0] == "auth"))
        return {Verdict::Reply, "error already authenticated", {}};
    return r;
}

AuthGate::Result AuthGate::hello() {
    if (!required()) return {Verdict::Reply, "open", {}};
    uint8_t bytes[kNonceBytes];
    crypto_->random(bytes, sizeof bytes);
    nonce_ = to_hex(bytes, sizeof bytes);
    return {Verdict::Reply, "nonce " + nonce_, {}};
}

// `auth CNONCE TAG`. Every nonce answers one attempt, right or wrong: a tag is never accepted
// twice. The reply proves the key back, and both nonces give the session key.
AuthGate::Result AuthGate::auth(std::string_view client_nonce, std::string_view tag_hex,
                                std::size_t words) {
    if (!required()) return {Verdict::Reply, "ok", {}};
    if (words == 2)  // the one-way form of protocol 3: it cannot prove the robot, so refused
        return {Verdict::Reply, "error auth needs mutual authentication: update the client", {}};
    const std::string nonce = std::move(nonce_);
    nonce_.clear();
    uint8_t cn[kNonceBytes], tag[AuthCrypto::kMacBytes];
    if (words != 3 || nonce.empty() || !from_hex(client_nonce, cn, sizeof cn) ||
        !from_hex(tag_hex, tag, sizeof tag) ||
        !crypto_->verify(key_, handshake_message("client", nonce, client_nonce), tag))
        return fail();
    uint8_t proof[AuthCrypto::kMacBytes], session[AuthCrypto::kMacBytes];
    if (!crypto_->mac(key_, handshake_message("robot", nonce, client_nonce), proof) ||
        !crypto_->mac(key_, handshake_message("session", nonce, client_nonce), session))
        return fail();
    authenticated_ = true;
    channel_.emplace(crypto_, std::string(reinterpret_cast<const char*>(session), sizeof session),
                     'c', 'r');
    return {Verdict::Authenticated, "ok " + to_hex(proof, sizeof proof), {}};
}

AuthGate::Result AuthGate::fail() {
    ++failures_;
    return {failures_ >= kMaxFailures ? Verdict::FailClose : Verdict::Fail, "error auth failed", {}};
}

}  // namespace robot
