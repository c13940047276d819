#include "param_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <stdexcept>

#include "input_file.hpp"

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

// Read as every input is (input_file: a regular file, never blocking on a FIFO, bounded):
// a file that cannot be read is said on stderr and the built-in parameters are used.
std::optional<std::string> FileParamStorage::read() {
    struct stat st {};
    if (::stat(path_.c_str(), &st) != 0 && errno == ENOENT) return std::nullopt;  // nothing stored
    try {
        return read_input_file(path_, robot::kMaxParamBlob + 1, true);  // longer: decode refuses it
    } catch (const std::runtime_error& e) {
        std::fprintf(stderr, "robot-sim: saved parameters not read: %s\n", e.what());
        return std::nullopt;
    }
}

// A fresh temporary name (mkstemp: created, never an existing file or a symlink followed),
// synced, then renamed over the old file: rename replaces a symlink there, never its target.
bool FileParamStorage::write(const std::string& blob) {
    std::string tmp = path_ + ".XXXXXX";
    const int fd = ::mkostemp(tmp.data(), O_CLOEXEC);
    if (fd < 0) return false;
    const bool ok = ::fchmod(fd, 0644) == 0 && write_all(fd, blob) && ::fsync(fd) == 0;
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
