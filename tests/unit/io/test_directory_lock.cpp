// DirectoryLock: one holder at a time, the file created, the lock gone with its holder.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "magsph/core/error.hpp"
#include "magsph/io/directory_lock.hpp"
#include "support/temp_dir.hpp"

namespace magsph {
namespace {

using testing_support::TempDir;

TEST(DirectoryLock, RefusesASecondHolderWithItsMessageAndFreesTheFileWhenItEnds) {
  TempDir dir;
  {
    const DirectoryLock first(dir.path(), ".test.lock", "busy");
    EXPECT_TRUE(std::filesystem::exists(dir.path() / ".test.lock"));
    // flock belongs to the open file, so a second open in the same process is refused too.
    try {
      const DirectoryLock second(dir.path(), ".test.lock", "the directory is busy");
      FAIL() << "a second lock was granted";
    } catch (const IoError& e) {
      EXPECT_EQ(std::string(e.what()), "the directory is busy");
    }
    // Another file in the same directory is another lock.
    EXPECT_NO_THROW(DirectoryLock(dir.path(), ".other.lock", "busy"));
  }
  EXPECT_NO_THROW(DirectoryLock(dir.path(), ".test.lock", "busy"));
}

TEST(DirectoryLock, SaysWhichFileItCannotOpen) {
  TempDir dir;
  try {
    const DirectoryLock lock(dir.path() / "missing", ".test.lock", "busy");
    FAIL() << "a lock in a missing directory was granted";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("missing/.test.lock"), std::string::npos) << e.what();
  }
}

} // namespace
} // namespace magsph
