#include "robot_core/seed_framer.hpp"

#include <algorithm>
#include <cstring>

namespace robot {

bool ConnectionFramer::feed(const char* data, std::size_t len, const LineFramer::Sink& sink) {
    if (!started_) {  // newlines before the first command: skipped, and they mean line framing
        std::size_t skip = 0;
        while (skip < len && (data[skip] == '\n' || data[skip] == '\r')) ++skip;
        if (skip > 0 && framing_ == Framing::Undecided) framing_ = Framing::Line;
        data += skip;
        len -= skip;
        if (len == 0) return false;
        started_ = true;
    }
    if (framing_ == Framing::Line) {
        lines_.feed(data, len, sink);
        return false;
    }
    if (framing_ == Framing::Undecided && std::memchr(data, '\n', len) != nullptr) {
        // a newline before any pause: newline framing from the first byte on
        framing_ = Framing::Line;
        std::string before;
        before.swap(chunk_);
        overflow_ = false;
        lines_.feed(before, sink);
        lines_.feed(data, len, sink);
        return false;
    }
    keep(data, len);
    return true;
}

void ConnectionFramer::keep(const char* data, std::size_t len) {
    const std::size_t cap = max_line_ + 2;  // enough for LineFramer to see a line too long
    for (std::size_t i = 0; i < len; ++i) {
        if (framing_ == Framing::Seed && (data[i] == '\n' || data[i] == '\r')) continue;
        if (chunk_.size() < cap) chunk_.push_back(data[i]);
        else overflow_ = true;
    }
}

// Seed framing: \r and \n are ignored anywhere; then the line rules (length, control bytes).
FrameError ConnectionFramer::check(std::string_view cmd) const {
    for (std::size_t i = 0; i < cmd.size() && i < max_line_; ++i)
        if (is_control_byte(static_cast<unsigned char>(cmd[i]))) return FrameError::BadByte;
    return overflow_ || cmd.size() > max_line_ ? FrameError::TooLong : FrameError::None;
}

void ConnectionFramer::pause(const LineFramer::Sink& sink) {
    if (framing_ == Framing::Line || !waiting()) return;
    framing_ = Framing::Seed;
    chunk_.erase(std::remove(chunk_.begin(), chunk_.end(), '\r'), chunk_.end());  // first chunk
    const FrameError err = check(chunk_);
    const std::string text = err == FrameError::None ? chunk_ : std::string();
    chunk_.clear();
    overflow_ = false;
    sink(text, err);
}

}  // namespace robot
