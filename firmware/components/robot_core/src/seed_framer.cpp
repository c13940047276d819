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
        ends_.clear();
        overflow_ = false;
        lines_.feed(before, sink);
        lines_.feed(data, len, sink);
        return false;
    }
    keep(data, len);
    return true;
}

void ConnectionFramer::keep(const char* data, std::size_t len) {
    // enough for LineFramer to see a line too long, for each of the reads kept
    const std::size_t cap = kMaxSeedReads * (max_line_ + 2);
    for (std::size_t i = 0; i < len; ++i) {
        if (framing_ == Framing::Seed && (data[i] == '\n' || data[i] == '\r')) continue;
        if (chunk_.size() < cap) chunk_.push_back(data[i]);
        else overflow_ = true;
    }
    if (ends_.size() < kMaxSeedReads) ends_.push_back(chunk_.size());
    else ends_.back() = chunk_.size();  // more reads than kept: the last ones are one command
}

// Seed framing: \r and \n are ignored anywhere; then the line rules (length, control bytes).
FrameError ConnectionFramer::check(std::string_view cmd, bool cut) const {
    for (std::size_t i = 0; i < cmd.size() && i < max_line_; ++i)
        if (is_control_byte(static_cast<unsigned char>(cmd[i]))) return FrameError::BadByte;
    return cut || cmd.size() > max_line_ ? FrameError::TooLong : FrameError::None;
}

void ConnectionFramer::pause(const LineFramer::Sink& sink) {
    if (framing_ == Framing::Line || !waiting()) return;
    framing_ = Framing::Seed;
    std::string chunk;
    chunk.swap(chunk_);
    std::vector<std::size_t> ends;
    ends.swap(ends_);
    const bool cut = overflow_;
    overflow_ = false;
    std::size_t from = 0;
    for (std::size_t i = 0; i < ends.size(); ++i) {  // each read, one command
        std::string cmd = chunk.substr(from, ends[i] - from);
        from = ends[i];
        cmd.erase(std::remove(cmd.begin(), cmd.end(), '\r'), cmd.end());  // the first chunk's
        const FrameError err = check(cmd, cut && i + 1 == ends.size());
        if (cmd.empty() && err == FrameError::None) continue;
        sink(err == FrameError::None ? cmd : std::string(), err);
    }
}

}  // namespace robot
