#include "magsph/io/directory_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cerrno>
#include <cstring>

#include "magsph/core/error.hpp"

namespace magsph {

DirectoryLock::DirectoryLock(const std::filesystem::path& dir, const std::string& file_name,
                             const std::string& busy_message) {
  const std::string path = (dir / file_name).string();
  fd_ = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw IoError(fmt::format("cannot open {}: {}", path, std::strerror(errno)));
  if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    close(fd_);
    throw IoError(busy_message);
  }
}

DirectoryLock::~DirectoryLock() {
  close(fd_);
}

bool lock_is_held(const std::filesystem::path& dir, const std::string& file_name) {
  const int fd = open((dir / file_name).c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0)
    return false;
  const bool held = flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  close(fd); // drops the probe's own lock, if it took one
  return held;
}

} // namespace magsph
