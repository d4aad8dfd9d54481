#include "image_headers.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>

#include <celkit/core/error.h>

namespace celkit {
namespace {

[[noreturn]] void refuse(const std::filesystem::path& path, const char* format, const char* what, std::intmax_t size,
                         std::uintmax_t file_size) {
  throw InputError(path.string() + ": corrupt " + format + " header (" + what + " of " + std::to_string(size) +
                   " bytes in a file of " + std::to_string(file_size) + ")");
}

// OpenEXR reads each header attribute at the size the file declares for it, allocating and
// filling that much first: a 700-byte file declaring a 1.7 GB string took 6 s and 1.7 GB before
// failing (found by fuzzing). The headers are walked (up to their first megabyte) instead.
void check_exr_headers(const std::filesystem::path& path, std::ifstream& in, std::uintmax_t file_size) {
  std::string head(1 << 20, '\0');
  in.seekg(0);
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  std::uint32_t version = 0;
  std::memcpy(&version, head.data() + 4, 4);
  // Names are read as OpenEXR reads them: up to 32 characters (256 with the long-names flag),
  // stopping after a null or at the limit, so that a longer name is split where OpenEXR splits
  // it and the size it then reads is the one checked (found by fuzzing: a 44-character name
  // made OpenEXR read the type's letters as a 1.7 GB size).
  const std::size_t limit = (version & 0x400) ? 256 : 32;
  std::size_t at = 8;
  const auto name = [&] {  // a name's length; npos at the buffer's end
    std::size_t length = 0;
    while (length < limit) {
      if (at >= head.size()) return std::string::npos;
      if (head[at++] == '\0') return length;
      ++length;
    }
    return length;
  };
  while (at < head.size()) {
    const std::size_t attribute = name();
    if (attribute == std::string::npos) return;
    if (attribute == 0) {  // the end of a header; an empty one ends a multi-part file's list
      if (at < head.size() && head[at] == '\0') return;
      continue;
    }
    if (name() == std::string::npos || at + 4 > head.size()) return;
    std::int32_t size = 0;
    std::memcpy(&size, head.data() + at, 4);  // little-endian, as x86 and ARM store it
    at += 4;
    if (size < 0 || static_cast<std::uintmax_t>(size) > file_size - std::min<std::uintmax_t>(file_size, at))
      refuse(path, "EXR", "an attribute", size, file_size);
    at += static_cast<std::size_t>(size);
  }
}

// libpng allocates each chunk at its declared length before reading it: a 1.3 kB file whose
// tEXt chunk declared 1.7 GB took 10 s and 1.8 GB before failing (found by fuzzing). The chunk
// list is walked by its lengths, one seek per chunk, to IEND.
void check_png_chunks(const std::filesystem::path& path, std::ifstream& in, std::uintmax_t file_size) {
  std::uintmax_t at = 8;
  while (at + 8 <= file_size) {
    std::array<unsigned char, 8> head{};
    in.seekg(static_cast<std::streamoff>(at));
    if (!in.read(reinterpret_cast<char*>(head.data()), head.size())) return;
    const std::uintmax_t length = std::uintmax_t{head[0]} << 24 | std::uintmax_t{head[1]} << 16 |
                                  std::uintmax_t{head[2]} << 8 | head[3];
    if (length + 12 > file_size - at) refuse(path, "PNG", "a chunk", static_cast<std::intmax_t>(length), file_size);
    if (std::memcmp(head.data() + 4, "IEND", 4) == 0) return;
    at += length + 12;  // length, type, data, CRC
  }
}

}  // namespace

void check_declared_sizes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::array<char, 8> magic{};
  if (!in.read(magic.data(), magic.size())) return;
  const std::uintmax_t file_size = std::filesystem::file_size(path);
  if (std::memcmp(magic.data(), "\x76\x2f\x31\x01", 4) == 0) check_exr_headers(path, in, file_size);
  if (std::memcmp(magic.data(), "\x89PNG\r\n\x1a\n", 8) == 0) check_png_chunks(path, in, file_size);
}

}  // namespace celkit
