// Request lines to words and numbers, with the exact error texts of docs/PROTOCOL.md.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace robot {

// Words of a line split on spaces and tabs; empty words are dropped.
std::vector<std::string_view> split_words(std::string_view line);

// A number that parses in full and is finite, or nothing.
std::optional<double> parse_number(std::string_view word);

// Formats a double the way every reply does (fixed, 6 decimals; -0 becomes 0).
std::string fmt(double v);
// A double to `digits` significant digits (%g; -0 becomes 0): the compact replies.
std::string fmt_digits(double v, int digits);

struct Reply {
    std::string text;      // without the newline
    bool close = false;    // close the connection after sending
    static Reply ok() { return {"ok", false}; }
    static Reply error(std::string_view reason) { return {"error " + std::string(reason), false}; }
};

// Parses w[first], w[first + 1], ... into out[0..n); on failure, the error reply
// (`bad number: WORD`). The caller has counted the words.
std::optional<Reply> parse_numbers(const std::vector<std::string_view>& w, std::size_t first,
                                   std::size_t n, double* out);

}  // namespace robot
