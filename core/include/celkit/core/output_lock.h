#pragma once
// One run at a time per output folder. A run that writes a folder holds an exclusive flock(2) on
// OUT/.celkit.lock while it writes; a second run into the same folder is refused at once with the
// first one's process id. The kernel drops the lock with the process however it ends, kill -9
// included, so no lock is ever left stale: the file stays and the next run takes it over, and
// removes the temporaries (atomic_write.h) that a killed run left in the folder.
#include <filesystem>

namespace celkit {

class OutputLock {
 public:
  // Creates the folder if needed and takes its lock. Throws InputError naming the folder if it
  // cannot be created or another run holds it.
  explicit OutputLock(const std::filesystem::path& folder);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace celkit
