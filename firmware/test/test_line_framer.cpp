#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "robot_core/line_framer.hpp"

using robot::FrameError;
using robot::LineFramer;

namespace {
struct Collect {
    std::vector<std::string> lines;
    std::vector<FrameError> errors;
    LineFramer::Sink sink() {
        return [this](std::string_view l, FrameError e) {
            lines.emplace_back(l);
            errors.push_back(e);
        };
    }
};
}  // namespace

TEST(LineFramer, SplitAcrossReads) {
    LineFramer f;
    Collect c;
    f.feed("pi", c.sink());
    EXPECT_TRUE(c.lines.empty());
    f.feed("ng\r", c.sink());
    f.feed("\n", c.sink());
    ASSERT_EQ(c.lines.size(), 1u);
    EXPECT_EQ(c.lines[0], "ping");
    EXPECT_EQ(c.errors[0], FrameError::None);
}

TEST(LineFramer, CoalescedAndByteAtATime) {
    LineFramer f;
    Collect c;
    f.feed("ping\nstop\r\ngetPose\n", c.sink());
    const std::string s = "a b\nc\n";
    for (char ch : s) f.feed(&ch, 1, c.sink());
    EXPECT_EQ(c.lines, (std::vector<std::string>{"ping", "stop", "getPose", "a b", "c"}));
}

TEST(LineFramer, OversizedLineIsOneErrorThenRecovers) {
    LineFramer f(256);
    Collect c;
    f.feed(std::string(256, 'x') + "\n", c.sink());
    EXPECT_EQ(c.errors.back(), FrameError::None);
    EXPECT_EQ(c.lines.back().size(), 256u);
    f.feed(std::string(256, 'x') + "\r\n", c.sink());
    EXPECT_EQ(c.errors.back(), FrameError::None);
    f.feed(std::string(1000000, 'y'), c.sink());
    EXPECT_LE(f.buffered(), 257u);
    f.feed("more\nping\n", c.sink());
    ASSERT_EQ(c.lines.size(), 4u);
    EXPECT_EQ(c.errors[2], FrameError::TooLong);
    EXPECT_EQ(c.lines[3], "ping");
    EXPECT_EQ(c.errors[3], FrameError::None);
}

TEST(LineFramer, NulAndControlBytesAreRejected) {
    LineFramer f;
    Collect c;
    f.feed(std::string("pi\0ng\n", 6), c.sink());
    f.feed("a\x01" "b\n", c.sink());
    f.feed("x\ry\n", c.sink());
    f.feed("tab\tok\n", c.sink());
    f.feed("\x7f\n", c.sink());
    ASSERT_EQ(c.errors.size(), 5u);
    EXPECT_EQ(c.errors[0], FrameError::BadByte);
    EXPECT_EQ(c.errors[1], FrameError::BadByte);
    EXPECT_EQ(c.errors[2], FrameError::BadByte);
    EXPECT_EQ(c.errors[3], FrameError::None);
    EXPECT_EQ(c.errors[4], FrameError::BadByte);
}

TEST(LineFramer, EmptyLinesAreLines) {
    LineFramer f;
    Collect c;
    f.feed("\n\r\n", c.sink());
    EXPECT_EQ(c.lines, (std::vector<std::string>{"", ""}));
}

#include "robot_core/seed_framer.hpp"

namespace {

// What a framer gave: each command's text, or "ERR" for a framing error.
struct Got {
    std::vector<std::string> got;
    robot::LineFramer::Sink sink() {
        return [this](std::string_view l, robot::FrameError e) {
            got.push_back(e == robot::FrameError::None ? std::string(l) : "ERR");
        };
    }
};

}  // namespace

TEST(ConnectionFramer, UnterminatedChunkThenPauseIsSeedFraming) {
    robot::ConnectionFramer f(16);
    Got g;
    auto& got = g.got;
    const auto sink = g.sink();
    EXPECT_TRUE(f.feed("ping", 4, sink));
    f.pause(sink);
    EXPECT_EQ(f.framing(), robot::Framing::Seed);
    EXPECT_TRUE(f.feed("setMode auto", 12, sink));
    f.pause(sink);
    f.feed("bad\x01", 4, sink);
    f.pause(sink);
    f.feed("0123456789abcdefg", 17, sink);
    f.pause(sink);
    f.pause(sink);  // a pause with nothing waiting answers nothing
    EXPECT_EQ(got, (std::vector<std::string>{"ping", "setMode auto", "ERR", "ERR"}));
}

// The thesis simulator's Connect: `ping`, then `setMode auto`, each one send, well within the
// first pause. The thesis robot read one command a recv; so does seed framing (they used to
// be merged into "pingsetMode auto": Unknow command, and the robot stayed in manual mode).
TEST(ConnectionFramer, EachReadBeforeThePauseIsOneSeedCommand) {
    robot::ConnectionFramer f(16);
    Got g;
    auto& got = g.got;
    const auto sink = g.sink();
    EXPECT_TRUE(f.feed("ping", 4, sink));
    EXPECT_TRUE(f.feed("setMode auto", 12, sink));
    EXPECT_TRUE(got.empty());  // nothing before the pause decides the framing
    f.pause(sink);
    EXPECT_EQ(f.framing(), robot::Framing::Seed);
    EXPECT_TRUE(f.feed("forward", 7, sink));
    EXPECT_TRUE(f.feed("0123456789abcdefg", 17, sink));  // one read too long: that one refused
    EXPECT_TRUE(f.feed("noMovment", 9, sink));
    f.pause(sink);
    EXPECT_EQ(got, (std::vector<std::string>{"ping", "setMode auto", "forward", "ERR", "noMovment"}));
    for (int i = 0; i < 40; ++i) f.feed("x", 1, sink);  // more reads than kept: the last ones are one
    got.clear();
    f.pause(sink);
    EXPECT_EQ(got.size(), robot::ConnectionFramer::kMaxSeedReads);
    EXPECT_EQ(got.front(), "x");
    EXPECT_EQ(got.back(), "ERR");  // 25 reads' x's: longer than a line
}

TEST(ConnectionFramer, ABadByteBeforeTheFirstNewlineStillSpoilsThatLine) {
    robot::ConnectionFramer f(64);
    Got g;
    auto& got = g.got;
    const auto sink = g.sink();
    f.feed("\x01st", 3, sink);
    f.feed("op\nping\n", 8, sink);
    EXPECT_EQ(got, (std::vector<std::string>{"ERR", "ping"}));
}

TEST(ConnectionFramer, NewlineBeforeAnyPauseIsLineFramingForGood) {
    robot::ConnectionFramer f(64);
    std::vector<std::string> got;
    auto sink = [&](std::string_view l, robot::FrameError) { got.emplace_back(l); };
    EXPECT_TRUE(f.feed("pi", 2, sink));
    EXPECT_FALSE(f.feed("ng\nget", 6, sink));
    EXPECT_EQ(f.framing(), robot::Framing::Line);
    f.pause(sink);  // ignored in line framing: "get" waits for its newline
    f.feed("Pose\n", 5, sink);
    EXPECT_EQ(got, (std::vector<std::string>{"ping", "getPose"}));
}
