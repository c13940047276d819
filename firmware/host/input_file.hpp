// robot-sim's input files (--map, --key-file): regular files only, opened without
// blocking (a FIFO would wait for a writer for ever), read with a bound.
#pragma once

#include <cstddef>
#include <string>

namespace sim {

// The bytes of `path`, at most `limit`; std::runtime_error("PATH: reason") if it cannot be
// opened, is not a regular file after following symlinks, or holds more than `limit` (with
// `cut`, its first `limit` bytes instead).
std::string read_input_file(const std::string& path, std::size_t limit, bool cut = false);

}  // namespace sim
