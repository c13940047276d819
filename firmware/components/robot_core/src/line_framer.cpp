#include "robot_core/line_framer.hpp"

namespace robot {

void LineFramer::feed(const char* data, std::size_t len, const Sink& sink) {
    for (std::size_t i = 0; i < len; ++i) {
        const unsigned char c = static_cast<unsigned char>(data[i]);
        if (c == '\n') {
            std::string_view line(buf_);
            if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
            if (error_ == FrameError::None && line.find('\r') != std::string_view::npos)
                error_ = FrameError::BadByte;
            sink(error_ == FrameError::None ? line : std::string_view{}, error_);
            buf_.clear();
            error_ = FrameError::None;
            continue;
        }
        if (error_ != FrameError::None) continue;  // discard up to the next newline
        if (is_control_byte(c)) {
            error_ = FrameError::BadByte;
            buf_.clear();
            continue;
        }
        // one extra byte of room for a \r that a \n may follow
        if (buf_.size() >= max_line_ + 1 || (buf_.size() == max_line_ && c != '\r')) {
            error_ = FrameError::TooLong;
            buf_.clear();
            continue;
        }
        buf_.push_back(static_cast<char>(c));
    }
}

}  // namespace robot
