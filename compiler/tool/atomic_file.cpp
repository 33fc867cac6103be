#include "atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

namespace hsfanim::tool {
namespace {

std::string errno_text(const char* step, int err) {
    std::string s = std::strerror(err);
    if (step != nullptr) s = std::string(step) + ": " + s;
    return s;
}

// A write(2) loop: write may be partial and may be interrupted.
bool write_all(int fd, const std::uint8_t* data, std::size_t size) {
    while (size > 0) {
        const ssize_t n = ::write(fd, data, size);
        if (n < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        data += n;
        size -= static_cast<std::size_t>(n);
    }
    return true;
}

int close_once(int fd) {
    // Linux closes the descriptor even when close reports EINTR; retrying
    // could close another thread's new descriptor, so never retry.
    return ::close(fd);
}

}  // namespace

mode_t default_file_mode() {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    return static_cast<mode_t>(0666) & ~mask;
}

std::optional<std::string> write_file_atomically(const std::string& path, std::span<const std::uint8_t> bytes,
                                                 mode_t mode) {
    namespace fs = std::filesystem;
    const fs::path target(path);
    // The temporary file lives in the target's directory: rename(2) cannot
    // cross file systems (EXDEV), and the directory is what must be synced.
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    const std::string temp_name = (dir / ("." + target.filename().string() + ".XXXXXX")).string();
    std::vector<char> temp(temp_name.begin(), temp_name.end());
    temp.push_back('\0');

    const int fd = ::mkstemp(temp.data());
    if (fd < 0) return errno_text(nullptr, errno);
    const auto fail = [&](const char* step, int err, bool open) -> std::optional<std::string> {
        if (open) (void)close_once(fd);
        (void)::unlink(temp.data());
        return errno_text(step, err);
    };
    if (!write_all(fd, bytes.data(), bytes.size())) return fail(nullptr, errno, true);
    // Without fsync before rename a crash can leave an empty or zero-filled
    // file under the new name (Pillai et al., OSDI 2014).
    if (::fsync(fd) != 0) return fail("fsync", errno, true);
    // mkstemp creates 0600; give the file the mode any new file would get.
    if (::fchmod(fd, mode) != 0) return fail("fchmod", errno, true);
    if (close_once(fd) != 0) return fail("close", errno, false);
    if (::rename(temp.data(), path.c_str()) != 0) return fail("rename", errno, false);

    // The rename is durable only once the directory is synced.
    const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd < 0) return errno_text("open directory", errno);
    const int synced = ::fsync(dfd);
    const int err = errno;
    (void)::close(dfd);
    // Some file systems cannot sync a directory (EINVAL); there is nothing more to do there.
    if (synced != 0 && err != EINVAL) return errno_text("fsync directory", err);
    return std::nullopt;
}

}  // namespace hsfanim::tool
