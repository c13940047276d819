// The auth gate's state machine, with the real Mbed TLS crypto and a scripted one.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "robot_core/auth.hpp"
#include "robot_crypto/crypto.hpp"

using robot::AuthGate;
using V = AuthGate::Verdict;

namespace {

std::string digest(const std::string& key, const std::string& nonce) {
    uint8_t mac[32];
    EXPECT_TRUE(robot_crypto::hmac_sha256(key, nonce, mac));
    return robot::to_hex(mac, sizeof mac);
}

std::string nonce_of(const AuthGate::Result& r) {
    EXPECT_EQ(r.verdict, V::Reply);
    EXPECT_EQ(r.text.rfind("nonce ", 0), 0u) << r.text;
    return r.text.substr(6);
}

}  // namespace

TEST(Hmac, MatchesRfc4231Case2) {
    uint8_t mac[32];
    ASSERT_TRUE(robot_crypto::hmac_sha256("Jefe", "what do ya want for nothing?", mac));
    EXPECT_EQ(robot::to_hex(mac, 32),
              "5bdcc146bf60754e6a042426089575c75a003f089d2739839dec58b964ec3843");
}

TEST(Hex, RoundTripAndStrictness) {
    uint8_t b[2];
    EXPECT_TRUE(robot::from_hex("0aff", b, 2));
    EXPECT_EQ(robot::to_hex(b, 2), "0aff");
    EXPECT_FALSE(robot::from_hex("0AFF", b, 2));   // lowercase only
    EXPECT_FALSE(robot::from_hex("0af", b, 2));
    EXPECT_FALSE(robot::from_hex("0afg", b, 2));
}

TEST(AuthGate, OpenWithoutKey) {
    AuthGate g("", nullptr);
    EXPECT_EQ(g.on_request("setMode auto").verdict, V::Serve);
    EXPECT_EQ(g.on_request("hello").text, "open");
    EXPECT_EQ(g.on_request("auth 00").text, "ok");
    EXPECT_FALSE(g.required());
}

TEST(AuthGate, OnlyGreetingsBeforeAuth) {
    robot_crypto::PlatformCrypto c;
    AuthGate g("key", &c);
    for (const char* line : {"ping", "help", "close", "  ping  "}) EXPECT_EQ(g.on_request(line).verdict, V::Serve) << line;
    for (const char* line : {"getStatus", "forward", "setMode auto", "simTruePose", "pingx"}) {
        auto r = g.on_request(line);
        EXPECT_EQ(r.verdict, V::Reply) << line;
        EXPECT_EQ(r.text, "error unauthorized");
    }
}

TEST(AuthGate, RightDigestAuthenticates) {
    robot_crypto::PlatformCrypto c;
    AuthGate g("s3cret key", &c);
    const std::string n = nonce_of(g.on_request("hello"));
    EXPECT_EQ(n.size(), 32u);  // 128 bits
    auto r = g.on_request("auth " + digest("s3cret key", n));
    EXPECT_EQ(r.verdict, V::Reply);
    EXPECT_EQ(r.text, "ok");
    EXPECT_TRUE(g.authenticated());
    EXPECT_EQ(g.on_request("forward").verdict, V::Serve);
}

TEST(AuthGate, NoncesAreFreshAndSingleUse) {
    robot_crypto::PlatformCrypto c;
    AuthGate a("k", &c), b("k", &c);
    const std::string na = nonce_of(a.on_request("hello"));
    const std::string nb = nonce_of(b.on_request("hello"));
    EXPECT_NE(na, nb);
    // a digest for another connection's nonce is refused
    EXPECT_EQ(a.on_request("auth " + digest("k", nb)).verdict, V::Fail);
    // the nonce was used up by that attempt: its own digest no longer works either
    EXPECT_EQ(a.on_request("auth " + digest("k", na)).verdict, V::Fail);
    EXPECT_FALSE(a.authenticated());
}

TEST(AuthGate, ThirdFailureCloses) {
    robot_crypto::PlatformCrypto c;
    AuthGate g("k", &c);
    const std::string n = nonce_of(g.on_request("hello"));
    EXPECT_EQ(g.on_request("auth " + digest("wrong", n)).verdict, V::Fail);
    EXPECT_EQ(g.on_request("auth").verdict, V::Fail);           // no digest, no nonce
    auto r = g.on_request("auth " + std::string(64, 'A'));      // uppercase hex: malformed
    EXPECT_EQ(r.verdict, V::FailClose);
    EXPECT_EQ(r.text, "error auth failed");
    EXPECT_EQ(g.failures(), 3);
}

TEST(AuthGate, DigestOfTheKeyTextWithoutLineEnd) {
    robot_crypto::PlatformCrypto c;
    AuthGate g("k", &c);
    const std::string n = nonce_of(g.on_request("hello"));
    EXPECT_EQ(g.on_request("auth " + digest("k\n", n)).verdict, V::Fail);
}
