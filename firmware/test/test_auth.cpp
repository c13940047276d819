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

const std::string kClientNonce(32, 'c');

std::string auth_line(const std::string& key, const std::string& rn, const std::string& cn = kClientNonce) {
    return "auth " + cn + " " + digest(key, robot::handshake_message("client", rn, cn));
}

// The client's end of the channel, from the same key and nonces.
robot::SealedChannel client_end(robot::AuthCrypto* c, const std::string& key, const std::string& rn) {
    uint8_t sk[32];
    EXPECT_TRUE(robot_crypto::hmac_sha256(key, robot::handshake_message("session", rn, kClientNonce), sk));
    return robot::SealedChannel(c, std::string(reinterpret_cast<char*>(sk), 32), 'r', 'c');
}

TEST(AuthGate, RightTagAuthenticatesAndTheRobotProvesTheKey) {
    robot_crypto::PlatformCrypto c;
    AuthGate g("s3cret key", &c);
    const std::string n = nonce_of(g.on_request("hello"));
    EXPECT_EQ(n.size(), 32u);  // 128 bits
    auto r = g.on_request(auth_line("s3cret key", n));
    EXPECT_EQ(r.verdict, V::Authenticated);
    EXPECT_EQ(r.text, "ok " + digest("s3cret key", robot::handshake_message("robot", n, kClientNonce)));
    EXPECT_TRUE(g.authenticated());
    EXPECT_TRUE(g.sealed());
}

TEST(AuthGate, TheOneWayFormIsRefused) {
    robot_crypto::PlatformCrypto c;
    AuthGate g("k", &c);
    const std::string n = nonce_of(g.on_request("hello"));
    auto r = g.on_request("auth " + digest("k", n));  // protocol 3: proves only the client
    EXPECT_EQ(r.verdict, V::Reply);
    EXPECT_EQ(r.text, "error auth needs mutual authentication: update the client");
    EXPECT_FALSE(g.authenticated());
}

TEST(AuthGate, NoncesAreFreshAndSingleUse) {
    robot_crypto::PlatformCrypto c;
    AuthGate a("k", &c), b("k", &c);
    const std::string na = nonce_of(a.on_request("hello"));
    const std::string nb = nonce_of(b.on_request("hello"));
    EXPECT_NE(na, nb);
    // a tag for another connection's nonce is refused
    EXPECT_EQ(a.on_request(auth_line("k", nb)).verdict, V::Fail);
    // the nonce was used up by that attempt: its own tag no longer works either
    EXPECT_EQ(a.on_request(auth_line("k", na)).verdict, V::Fail);
    EXPECT_FALSE(a.authenticated());
}

TEST(AuthGate, ARoleCannotStandInForAnother) {
    robot_crypto::PlatformCrypto c;
    AuthGate g("k", &c);
    const std::string n = nonce_of(g.on_request("hello"));
    // a relay that hands the robot's own proof (or the session key) back as the client's
    const std::string robot_proof = digest("k", robot::handshake_message("robot", n, kClientNonce));
    EXPECT_EQ(g.on_request("auth " + kClientNonce + " " + robot_proof).verdict, V::Fail);
}

TEST(AuthGate, ThirdFailureCloses) {
    robot_crypto::PlatformCrypto c;
    AuthGate g("k", &c);
    const std::string n = nonce_of(g.on_request("hello"));
    EXPECT_EQ(g.on_request(auth_line("wrong", n)).verdict, V::Fail);
    EXPECT_EQ(g.on_request("auth").verdict, V::Fail);  // no tag, no nonce
    auto r = g.on_request("auth " + kClientNonce + " " + std::string(64, 'A'));  // uppercase: malformed
    EXPECT_EQ(r.verdict, V::FailClose);
    EXPECT_EQ(r.text, "error auth failed");
    EXPECT_EQ(g.failures(), 3);
}

TEST(AuthGate, TagOfTheKeyTextWithoutLineEnd) {
    robot_crypto::PlatformCrypto c;
    AuthGate g("k", &c);
    const std::string n = nonce_of(g.on_request("hello"));
    EXPECT_EQ(g.on_request(auth_line("k\n", n)).verdict, V::Fail);
}

class Sealed : public ::testing::Test {
protected:
    void SetUp() override {
        rn = nonce_of(gate.on_request("hello"));
        ASSERT_EQ(gate.on_request(auth_line("k", rn)).verdict, V::Authenticated);
    }
    robot_crypto::PlatformCrypto c;
    AuthGate gate{"k", &c};
    std::string rn;
};

TEST_F(Sealed, SealedLinesAreServedInOrderAndRepliesSealed) {
    auto me = client_end(&c, "k", rn);
    auto r = gate.on_request(me.seal("getStatus"));
    EXPECT_EQ(r.verdict, V::Serve);
    EXPECT_EQ(r.body, "getStatus");
    EXPECT_EQ(gate.on_request(me.seal("forward")).body, "forward");
    std::string body;
    EXPECT_TRUE(me.open(gate.outgoing("state=idle"), body));
    EXPECT_EQ(body, "state=idle");
    EXPECT_TRUE(me.open(gate.outgoing("ok"), body));
    EXPECT_EQ(body, "ok");
}

TEST_F(Sealed, AnUnsealedLineBreaksTheSession) {
    auto r = gate.on_request("forward");
    EXPECT_EQ(r.verdict, V::Broken);
    EXPECT_EQ(r.text, "error session broken: a line failed its seal");
}

TEST_F(Sealed, AChangedLineBreaksIt) {
    auto me = client_end(&c, "k", rn);
    std::string line = me.seal("setSpeed 1 1");
    line.back() = '9';
    EXPECT_EQ(gate.on_request(line).verdict, V::Broken);
}

TEST_F(Sealed, AReplayedLineBreaksIt) {
    auto me = client_end(&c, "k", rn);
    const std::string line = me.seal("forward");
    EXPECT_EQ(gate.on_request(line).verdict, V::Serve);
    EXPECT_EQ(gate.on_request(line).verdict, V::Broken);
}

TEST_F(Sealed, AReorderedOrDroppedLineBreaksIt) {
    auto me = client_end(&c, "k", rn);
    const std::string first = me.seal("stop");
    const std::string second = me.seal("forward");
    (void)first;
    EXPECT_EQ(gate.on_request(second).verdict, V::Broken);
}

TEST_F(Sealed, ARobotReplyCannotBeReflectedAsACommand) {
    // the robot's own sealed line (direction r) sent back to it
    EXPECT_EQ(gate.on_request(gate.outgoing("forward")).verdict, V::Broken);
}

TEST_F(Sealed, ASecondHandshakeIsRefused) {
    auto me = client_end(&c, "k", rn);
    auto r = gate.on_request(me.seal("hello"));
    EXPECT_EQ(r.verdict, V::Reply);
    EXPECT_EQ(r.text, "error already authenticated");
}

TEST(SealedChannel, ALineFromAnotherSessionIsRefused) {
    robot_crypto::PlatformCrypto c;
    robot::SealedChannel a(&c, "key one", 'r', 'c'), b(&c, "key two", 'c', 'r');
    robot::SealedChannel same(&c, "key one", 'c', 'r');
    std::string body;
    const std::string line = a.seal("forward");
    EXPECT_FALSE(b.open(line, body));
    EXPECT_TRUE(same.open(line, body));
    EXPECT_EQ(body, "forward");
}

TEST(SealedChannel, StrictFormat) {
    robot_crypto::PlatformCrypto c;
    robot::SealedChannel out(&c, "k", 'x', 'c');
    const std::string good = out.seal("ping");
    std::string body;
    for (const std::string& bad : {"00" + good.substr(1), " " + good, good.substr(0, 33), std::string("0"),
                                   std::string(""), good.substr(0, 2) + std::string(32, 'A') + " ping"}) {
        robot::SealedChannel in(&c, "k", 'c', 'x');
        EXPECT_FALSE(in.open(bad, body)) << bad;
    }
    robot::SealedChannel in(&c, "k", 'c', 'x');
    EXPECT_TRUE(in.open(good, body));
}

namespace {

// Mbed TLS with a fixed nonce: the example in docs/PROTOCOL.md.
class DocumentedNonce : public robot_crypto::PlatformCrypto {
public:
    void random(uint8_t* out, std::size_t n) override {
        ASSERT_TRUE(robot::from_hex("5f0c7e0d9a3b4c2e8f1a6b7c8d9e0f12", out, n));
    }
};

}  // namespace

TEST(AuthGate, TheDocumentedExample) {
    DocumentedNonce c;
    AuthGate g("correct horse battery", &c);
    EXPECT_EQ(g.on_request("hello").text, "nonce 5f0c7e0d9a3b4c2e8f1a6b7c8d9e0f12");
    auto r = g.on_request("auth 0123456789abcdef0123456789abcdef "
                          "ca1c1029b6efaafb1f5752535f55f78f3823c3b4dd5b4e8e50faf3be9bfd2939");
    EXPECT_EQ(r.verdict, V::Authenticated);
    EXPECT_EQ(r.text, "ok 31c03e9ae414a65195c968d9b862f13505718a242ddb80c1bceb1e433190cccf");
    EXPECT_EQ(g.on_request("0 c64133f3474bc0ee73c6e69f56fe2dea setMode manual").body, "setMode manual");
    EXPECT_EQ(g.outgoing("ok"), "0 93e9f0620832b82c6b4f91a92d18f53d ok");
    EXPECT_EQ(g.on_request("1 cb591799f6c648fcddbfae3fce6040ca ping").body, "ping");
    EXPECT_EQ(g.outgoing("pong"), "1 d7e4a7567a52dc0b5adfaa35414b0327 pong");
}
