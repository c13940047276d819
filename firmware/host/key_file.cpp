#include "key_file.hpp"

#include "input_file.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>

namespace sim {

namespace {
constexpr std::size_t kMaxKeyBytes = 4096;
}

std::string read_key_file(const std::string& path) {
    std::string text;
    try {
        text = read_input_file(path, kMaxKeyBytes + 2);
    } catch (const std::runtime_error& e) {
        if (std::string(e.what()).find("larger than") == std::string::npos) throw;
        throw std::runtime_error(path + ": key longer than 4096 bytes");
    }
    if (!text.empty() && text.back() == '\n') text.pop_back();
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (text.size() > kMaxKeyBytes) throw std::runtime_error(path + ": key longer than 4096 bytes");
    if (text.find_first_of("\r\n") != std::string::npos)
        throw std::runtime_error(path + ": a key file holds one line");
    if (text.empty()) throw std::runtime_error(path + ": the key is empty");
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && (st.st_mode & (S_IRGRP | S_IROTH)))
        std::fprintf(stderr, "robot-sim: warning: %s can be read by other users: chmod 600 %s\n",
                     path.c_str(), path.c_str());
    if (text.size() < 16)
        std::fprintf(stderr, "robot-sim: warning: %s: a key of %zu bytes can be guessed; make one "
                     "of 128 bits with: pathbot keygen FILE\n", path.c_str(), text.size());
    return text;
}

}  // namespace sim
