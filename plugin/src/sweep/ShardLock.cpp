#include "ShardLock.h"

#include <array>
#include <cerrno>
#include <fcntl.h>
#include <stdexcept>
#include <sys/file.h>
#include <unistd.h>

namespace musclesim::sweep::detail {

namespace {

std::string hostName() {
    std::array<char, 256> name{};
    if (gethostname(name.data(), name.size() - 1) != 0 || name[0] == '\0') {
        return "an unknown host";
    }
    return name.data();
}

/// What the holder wrote into the lock file: "host <name> pid <pid>".
std::string holderOf(int fd) {
    std::array<char, 512> text{};
    const ssize_t n = pread(fd, text.data(), text.size() - 1, 0);
    std::string holder = n > 0 ? std::string(text.data(), static_cast<std::size_t>(n)) : "";
    while (!holder.empty() && (holder.back() == '\n' || holder.back() == '\0')) {
        holder.pop_back();
    }
    return holder.empty() ? "another process" : holder;
}

} // namespace

ShardLock::ShardLock(const std::string& path, const std::string& what) {
    m_fd = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (m_fd < 0) {
        return; // an unwritable folder fails at the shard's first write, with its own message
    }
    if (flock(m_fd, LOCK_EX | LOCK_NB) != 0) {
        const int error = errno;
        if (error == EWOULDBLOCK) {
            const std::string holder = holderOf(m_fd);
            close(m_fd);
            m_fd = -1;
            throw std::invalid_argument(what + " is being written by another sweep (" + holder +
                                        ", lock " + path +
                                        "); wait for it to end or give another --out-dir");
        }
        close(m_fd); // no flock on this file system: no lock, as before
        m_fd = -1;
        return;
    }
    const std::string holder = "host " + hostName() + " pid " + std::to_string(getpid()) + "\n";
    if (ftruncate(m_fd, 0) == 0) {
        [[maybe_unused]] const ssize_t written = pwrite(m_fd, holder.data(), holder.size(), 0);
    }
}

ShardLock::~ShardLock() {
    if (m_fd >= 0) {
        close(m_fd); // releases the flock
    }
}

} // namespace musclesim::sweep::detail
