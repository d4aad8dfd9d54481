#pragma once
// One run at a time per output folder. A run that writes a folder holds an exclusive flock(2) on
// OUT/.celkit.lock while it writes; a second run into the same folder is refused at once with the
// first one's process id. The kernel drops the lock with the process however it ends, kill -9
// included, so no lock is ever left stale: the file stays and the next run takes it over, and
// removes the temporaries (atomic_write.h) that a killed run left in the folder.
//
// Shard builds (`library build --shard I/N`) write one folder together: each holds a shared lock
// on it, so they run side by side while a run that needs the folder alone (an unsharded build, the
// merge) is refused, and a shard is refused while such a run holds it. A shared holder leaves
// temporaries alone, since another holder may be writing them; the next exclusive holder sweeps.
#include <filesystem>

namespace celkit {

class OutputLock {
 public:
  enum class Mode { Exclusive, Shared };
  // Creates the folder if needed and takes its lock. Throws InputError naming the folder if it
  // cannot be created or another run holds it in a conflicting mode.
  explicit OutputLock(const std::filesystem::path& folder, Mode mode = Mode::Exclusive);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace celkit
