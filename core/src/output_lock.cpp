#include <celkit/core/output_lock.h>

#include <cerrno>
#include <cstring>
#include <string>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <celkit/core/atomic_write.h>
#include <celkit/core/error.h>

namespace celkit {

OutputLock::OutputLock(const std::filesystem::path& folder, Mode mode) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) throw InputError(folder.string() + ": cannot create folder: " + ec.message());
  const std::filesystem::path path = folder / ".celkit.lock";
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw InputError(folder.string() + ": cannot write here: " + std::strerror(errno));
  const bool shared = mode == Mode::Shared;
  if (::flock(fd_, (shared ? LOCK_SH : LOCK_EX) | LOCK_NB) != 0) {
    // A shared lock is refused only by an exclusive holder, whose pid is in the file; an exclusive
    // one also by shard builds, which a shared probe tells apart.
    const bool shards = !shared && ::flock(fd_, LOCK_SH | LOCK_NB) == 0;
    char pid[32] = {};
    const ssize_t n = shards ? 0 : ::pread(fd_, pid, sizeof pid - 1, 0);
    ::close(fd_);
    const std::string who = n > 0 ? " (process " + std::string(pid, static_cast<std::size_t>(n)) + ")" : "";
    throw InputError(folder.string() + (shards ? ": shard builds are writing here" : ": another celkit run" + who + " is writing here") +
                     "; wait for it to end or choose another folder");
  }
  if (shared) return;
  // Held: no other run writes here, so what a killed run left half-written can go.
  remove_stale_temporaries(folder);
  const std::string me = std::to_string(::getpid());
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, me.data(), me.size(), 0) != static_cast<ssize_t>(me.size())) {
    // The pid is only for the message; the lock is held either way.
  }
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

}  // namespace celkit
