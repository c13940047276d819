#include "param_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>

namespace sim {

namespace {

bool write_all(int fd, const std::string& s) {
    std::size_t done = 0;
    while (done < s.size()) {
        const ssize_t n = ::write(fd, s.data() + done, s.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        done += static_cast<std::size_t>(n);
    }
    return true;
}

bool sync_dir(const std::string& dir) {
    const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
    if (fd < 0) return false;
    const bool ok = ::fsync(fd) == 0;
    ::close(fd);
    return ok;
}

}  // namespace

FileParamStorage::FileParamStorage(std::string dir) : dir_(std::move(dir)), path_(dir_ + "/params.txt") {}

// A file bigger than any blob is read only that far: decode_params then refuses it.
std::optional<std::string> FileParamStorage::read() {
    std::FILE* f = std::fopen(path_.c_str(), "rb");
    if (f == nullptr) return std::nullopt;
    std::string out(robot::kMaxParamBlob + 1, '\0');
    const std::size_t n = std::fread(out.data(), 1, out.size(), f);
    std::fclose(f);
    out.resize(n);
    return out;
}

bool FileParamStorage::write(const std::string& blob) {
    const std::string tmp = path_ + ".tmp";
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) return false;
    const bool ok = write_all(fd, blob) && ::fsync(fd) == 0;
    ::close(fd);
    if (!ok || std::rename(tmp.c_str(), path_.c_str()) != 0) {
        std::remove(tmp.c_str());
        return false;
    }
    return sync_dir(dir_);
}

bool FileParamStorage::erase() {
    if (std::remove(path_.c_str()) != 0 && errno != ENOENT) return false;
    return sync_dir(dir_);
}

}  // namespace sim
