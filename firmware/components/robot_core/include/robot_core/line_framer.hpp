// Splits a byte stream into request lines, bounding their length and rejecting control bytes.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

namespace robot {

enum class FrameError { None, TooLong, BadByte };

// A byte no request may hold: control bytes other than tab and \r, and DEL.
inline bool is_control_byte(unsigned char c) { return (c < 0x20 && c != '\t' && c != '\r') || c == 0x7f; }

class LineFramer {
public:
    // on_line gets each complete line (without \n or a trailing \r) and the error, if any,
    // that made the line invalid: an invalid line is reported once, with an empty text.
    using Sink = std::function<void(std::string_view line, FrameError error)>;

    explicit LineFramer(std::size_t max_line = 256) : max_line_(max_line) {}
    void feed(const char* data, std::size_t len, const Sink& sink);
    void feed(std::string_view data, const Sink& sink) { feed(data.data(), data.size(), sink); }
    std::size_t buffered() const { return buf_.size(); }

private:
    std::size_t max_line_;
    std::string buf_;
    FrameError error_ = FrameError::None;  // error of the line being read, if any
};

}  // namespace robot
