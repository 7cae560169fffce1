#pragma once
// The lock a shard holds on its files in a sweep folder while it runs, so that two processes
// cannot write one shard's record, summary and tables at once (two sweeps given one --out-dir
// both ended with success and left a mixed folder). Internal to the sweep library.

#include <string>

namespace musclesim::sweep::detail {

/// An advisory lock (flock) on `path`, which holds the holder's host and process id. The
/// constructor throws std::invalid_argument naming the holder if another process holds it; the
/// lock is released when this object is destroyed or the process ends (killed too: a lock is
/// never stale). On a file system without flock the lock is not taken and the run goes on.
class ShardLock {
public:
    ShardLock(const std::string& path, const std::string& what);
    ~ShardLock();
    ShardLock(const ShardLock&) = delete;
    ShardLock& operator=(const ShardLock&) = delete;

private:
    int m_fd = -1;
};

} // namespace musclesim::sweep::detail
