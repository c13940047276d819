#include "key_file.hpp"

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
    std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "rb"), std::fclose);
    if (!f) throw std::runtime_error(path + ": " + std::strerror(errno));
    std::string text(kMaxKeyBytes + 3, '\0');
    text.resize(std::fread(text.data(), 1, text.size(), f.get()));
    if (std::ferror(f.get())) throw std::runtime_error(path + ": read error");
    if (!text.empty() && text.back() == '\n') text.pop_back();
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (text.size() > kMaxKeyBytes) throw std::runtime_error(path + ": key longer than 4096 bytes");
    if (text.find_first_of("\r\n") != std::string::npos)
        throw std::runtime_error(path + ": a key file holds one line");
    if (text.empty()) throw std::runtime_error(path + ": the key is empty");
    return text;
}

}  // namespace sim
