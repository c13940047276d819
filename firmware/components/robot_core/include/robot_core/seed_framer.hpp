// Framing of one connection, chosen by how the client talks. A client whose first bytes end
// in a newline is newline-framed (LineFramer); so is one whose first byte is a newline (pathbot's
// clients send one before their first line, so that no segmentation of that line can be
// mistaken for seed commands; newlines before the first command are skipped). The thesis's clients send one command per TCP
// write with no newline and read whatever one recv returns: a connection whose first bytes
// stop without a newline and are then followed by a pause is served in seed framing, where
// replies carry no newline and each read is one command, as the thesis robot read them (one
// recv, one command): the thesis simulator's Connect sends `ping` and `setMode auto` well
// within the first pause, and they stay two commands.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "robot_core/line_framer.hpp"

namespace robot {

enum class Framing { Undecided, Line, Seed };

class ConnectionFramer {
public:
    // Without seed framing (a key is set: seed clients cannot authenticate), every connection
    // is newline-framed from the first byte.
    explicit ConnectionFramer(std::size_t max_line = 256, bool seed_allowed = true)
        : max_line_(max_line), lines_(max_line),
          framing_(seed_allowed ? Framing::Undecided : Framing::Line) {}

    // Bytes arrived. In line framing, complete lines go to sink at once. Returns true when
    // the caller must (re)arm the pause timer: bytes wait for a pause to end their chunk.
    bool feed(const char* data, std::size_t len, const LineFramer::Sink& sink);
    // The connection was silent for the pause: each read waiting is one command.
    void pause(const LineFramer::Sink& sink);
    static constexpr std::size_t kMaxSeedReads = 16;  // reads kept before a pause, at most
    Framing framing() const { return framing_; }
    bool waiting() const { return !chunk_.empty() || overflow_; }

private:
    void keep(const char* data, std::size_t len);
    FrameError check(std::string_view cmd, bool cut) const;  // cut: bytes past the cap were lost

    std::size_t max_line_;
    LineFramer lines_;
    Framing framing_;
    // Bytes before the pause, as they came while undecided (they may yet be read as a line),
    // without \n and \r in seed framing; at most max_line_ + 2, overflow_ once more came.
    std::string chunk_;
    std::vector<std::size_t> ends_;  // where each read ended in chunk_ (kMaxSeedReads at most)
    bool overflow_ = false;
    bool started_ = false;  // a byte other than a newline has come
};

}  // namespace robot
