#pragma once
// Atomic file writes: nothing celkit writes is ever seen half-written. Output goes to a
// temporary name in the same folder (same extension, so format detection still works),
// then is renamed over the final name, which POSIX makes atomic.
#include <filesystem>
#include <functional>
#include <string_view>
#include <utility>
#include <vector>

namespace celkit {

// Calls write(temporary_path), then renames the temporary to `path`. Creates the parent
// folder if needed. If write throws, the temporary is removed and the exception propagates.
// Throws InputError if the folder cannot be created or the rename fails.
void write_atomically(const std::filesystem::path& path,
                      const std::function<void(const std::filesystem::path& tmp)>& write);

// Writes text (e.g. JSON, SVG) atomically.
void write_text_atomically(const std::filesystem::path& path, std::string_view text);

// Files that replace an earlier run's together: each is written under a staging name beside its
// final one (hidden, marked as a temporary, same extension), and commit() renames them all into
// place once every one is written. A batch destroyed before commit() removes what it staged, so
// a run that fails part-way (a full disk) leaves the earlier run's files as they were, not a mix
// of old and new. A kill between the renames leaves complete files only.
class OutputBatch {
 public:
  OutputBatch() = default;
  OutputBatch(const OutputBatch&) = delete;
  OutputBatch& operator=(const OutputBatch&) = delete;
  ~OutputBatch();

  // The name to write `path` under until commit().
  std::filesystem::path stage(const std::filesystem::path& path);
  // Renames every staged file into place, in the order staged. Throws InputError if one fails.
  void commit();

 private:
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> staged_;  // staging, final
};

// Removes temporaries left in `dir` and its subfolders by a process that was killed while
// writing. Returns how many were removed.
int remove_stale_temporaries(const std::filesystem::path& dir);

}  // namespace celkit
