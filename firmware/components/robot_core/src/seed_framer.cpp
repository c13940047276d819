#include "robot_core/seed_framer.hpp"

namespace robot {

bool ConnectionFramer::feed(const char* data, std::size_t len, const LineFramer::Sink& sink) {
    if (framing_ == Framing::Line) {
        lines_.feed(data, len, sink);
        return false;
    }
    if (framing_ == Framing::Undecided) {
        for (std::size_t i = 0; i < len; ++i) {
            if (data[i] != '\n') continue;
            // a newline before any pause: newline framing from the first byte on
            framing_ = Framing::Line;
            const std::string before = chunk_;
            chunk_.clear();
            chunk_error_ = FrameError::None;
            lines_.feed(before, sink);
            lines_.feed(data, len, sink);
            return false;
        }
    }
    seed_bytes(data, len);
    return true;
}

void ConnectionFramer::seed_bytes(const char* data, std::size_t len) {
    for (std::size_t i = 0; i < len; ++i) {
        const unsigned char c = static_cast<unsigned char>(data[i]);
        if (chunk_error_ != FrameError::None) continue;
        if (framing_ == Framing::Seed && (c == '\n' || c == '\r')) continue;  // tolerated ends
        if ((c < 0x20 && c != '\t' && c != '\r') || c == 0x7f) {
            chunk_error_ = FrameError::BadByte;
            chunk_.clear();
        } else if (chunk_.size() >= max_line_) {
            chunk_error_ = FrameError::TooLong;
            chunk_.clear();
        } else {
            chunk_.push_back(static_cast<char>(c));
        }
    }
}

void ConnectionFramer::pause(const LineFramer::Sink& sink) {
    if (framing_ == Framing::Line || !waiting()) return;
    framing_ = Framing::Seed;
    std::string_view cmd(chunk_);
    while (!cmd.empty() && cmd.back() == '\r') cmd.remove_suffix(1);
    if (chunk_error_ == FrameError::None && cmd.find('\r') != std::string_view::npos)
        chunk_error_ = FrameError::BadByte;
    const FrameError err = chunk_error_;
    const std::string text(err == FrameError::None ? cmd : std::string_view{});
    chunk_.clear();
    chunk_error_ = FrameError::None;
    sink(text, err);
}

}  // namespace robot
