#pragma once
/// \file directory_lock.hpp
/// An exclusive advisory lock on a file in an output directory, held for the life of the
/// object: a run holds DIR/.run.lock and a sweep OUTPUT/.sweep.lock, so that a second process
/// cannot write into a directory that one is still writing. The system drops the lock when the
/// process ends, however it ends (flock), so a killed run leaves nothing to clean up.

#include <filesystem>
#include <string>

namespace magsph {

class DirectoryLock {
public:
  /// Locks \p dir / \p file_name, creating the file if need be (not the directory). Throws
  /// IoError "\p busy_message" when another process holds it, and IoError when the file cannot
  /// be opened.
  DirectoryLock(const std::filesystem::path& dir, const std::string& file_name,
                const std::string& busy_message);
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;
  ~DirectoryLock();

private:
  int fd_ = -1;
};

/// Whether a process holds the DirectoryLock \p dir / \p file_name now (false when the file
/// does not exist or cannot be opened). A probe, for reports: it takes a shared lock for a
/// moment.
bool lock_is_held(const std::filesystem::path& dir, const std::string& file_name);

} // namespace magsph
