#pragma once
// Atomic file writes: nothing celkit writes is ever seen half-written. Output goes to a
// temporary name in the same folder (same extension, so format detection still works),
// then is renamed over the final name, which POSIX makes atomic.
#include <filesystem>
#include <functional>
#include <string_view>

namespace celkit {

// Calls write(temporary_path), then renames the temporary to `path`. Creates the parent
// folder if needed. If write throws, the temporary is removed and the exception propagates.
// Throws InputError if the folder cannot be created or the rename fails.
void write_atomically(const std::filesystem::path& path,
                      const std::function<void(const std::filesystem::path& tmp)>& write);

// Writes text (e.g. JSON, SVG) atomically.
void write_text_atomically(const std::filesystem::path& path, std::string_view text);

// Removes temporaries left in `dir` and its subfolders by a process that was killed while
// writing. Returns how many were removed.
int remove_stale_temporaries(const std::filesystem::path& dir);

}  // namespace celkit
