#include "robot_core/protocol.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace robot {

std::vector<std::string_view> split_words(std::string_view line) {
    std::vector<std::string_view> words;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        std::size_t j = i;
        while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
        if (j > i) words.push_back(line.substr(i, j - i));
        i = j;
    }
    return words;
}

std::optional<Reply> parse_numbers(const std::vector<std::string_view>& w, std::size_t first,
                                   std::size_t n, double* out) {
    for (std::size_t i = 0; i < n; ++i) {
        auto v = parse_number(w[first + i]);
        if (!v) return Reply::error("bad number: " + std::string(w[first + i].substr(0, 32)));
        out[i] = *v;
    }
    return std::nullopt;
}

std::optional<double> parse_number(std::string_view word) {
    if (word.empty() || word.size() > 64) return std::nullopt;
    for (char c : word) {
        // decimal only: no hex floats, no "nan"/"inf" words, no spaces
        if (!((c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E'))
            return std::nullopt;
    }
    std::string text(word);
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size() || !std::isfinite(v)) return std::nullopt;
    return v;
}

std::string fmt(double v) {
    char buf[48];
    if (std::fabs(v) < 5e-7) v = 0.0;
    std::snprintf(buf, sizeof buf, "%.6f", v);
    return buf;
}

std::string fmt_digits(double v, int digits) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.*g", digits, v == 0.0 ? 0.0 : v);
    return buf;
}

}  // namespace robot
