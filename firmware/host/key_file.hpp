// robot-sim's --key-file: one line of text, whose bytes without the line end are the key.
#pragma once

#include <string>

namespace sim {

// The key, or throws std::runtime_error with a one-line reason.
std::string read_key_file(const std::string& path);

}  // namespace sim
