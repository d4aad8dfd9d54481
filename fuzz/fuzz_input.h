#pragma once
// What every fuzz target shares: celkit's readers take files, so each input is written to a file
// of this process (with the extension the reader goes by) and read back through the real entry
// point. Bad input must end in celkit::InputError, the contract the CLI turns into one line and
// exit 2; any other exception, a crash, a hang or a sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include <celkit/core/error.h>

namespace celkit::fuzz {

// The input as a file of this process, `name` its file name (e.g. "key.json"); rewritten each call.
std::filesystem::path input_file(std::string_view bytes, const std::string& name);
inline std::filesystem::path input_file(const std::uint8_t* data, std::size_t size, const std::string& name) {
  return input_file(std::string_view(reinterpret_cast<const char*>(data), size), name);
}

// Runs `read`; celkit::InputError is the expected end of bad input, anything else escapes to
// libFuzzer, which reports it.
template <class Read>
void expect_clean(Read read) {
  try {
    read();
  } catch (const InputError&) {
  }
}

}  // namespace celkit::fuzz
