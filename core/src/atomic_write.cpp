#include <celkit/core/atomic_write.h>

#include <atomic>
#include <fstream>
#include <string>
#include <system_error>
#include <unistd.h>

#include <celkit/core/error.h>

namespace celkit {
namespace fs = std::filesystem;

namespace {

constexpr std::string_view kTempMarker = ".celkit-tmp-";

fs::path temporary_name(const fs::path& path) {
  static std::atomic<unsigned> counter{0};
  const std::string unique = std::to_string(::getpid()) + "-" + std::to_string(counter++);
  // ".name.celkit-tmp-PID-N.ext": hidden, same folder, same extension.
  std::string name(1, '.');
  name += path.stem().string();
  name += kTempMarker;
  name += unique;
  name += path.extension().string();
  return path.parent_path() / name;
}

}  // namespace

void write_atomically(const fs::path& path, const std::function<void(const fs::path&)>& write) {
  std::error_code ec;
  if (path.has_parent_path()) {
    fs::create_directories(path.parent_path(), ec);
    if (ec) throw InputError(path.parent_path().string() + ": cannot create folder: " + ec.message());
  }
  const fs::path tmp = temporary_name(path);
  try {
    write(tmp);
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError(path.string() + ": cannot write: " + ec.message());
  }
}

void write_text_atomically(const fs::path& path, std::string_view text) {
  write_atomically(path, [&](const fs::path& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) throw InputError(path.string() + ": cannot write file");
  });
}

OutputBatch::~OutputBatch() {
  std::error_code ec;
  for (const auto& [staging, final_path] : staged_) fs::remove(staging, ec);
}

fs::path OutputBatch::stage(const fs::path& path) {
  staged_.emplace_back(temporary_name(path), path);
  return staged_.back().first;
}

void OutputBatch::commit() {
  std::error_code ec;
  for (const auto& [staging, final_path] : staged_) {
    fs::rename(staging, final_path, ec);
    if (ec) throw InputError(final_path.string() + ": cannot write: " + ec.message());
  }
  staged_.clear();
}

int remove_stale_temporaries(const fs::path& dir) {
  std::error_code ec;
  int removed = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with(".") && name.find(kTempMarker) != std::string::npos &&
        fs::remove(entry.path(), ec)) {
      ++removed;
    }
  }
  return removed;
}

}  // namespace celkit
