#pragma once
// FNV-1a, 64 bits: the fingerprint celkit stamps outputs with (the model a library was built with,
// the frame list its shards share). Not for security; a change of the bytes changes it.
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace celkit {

inline constexpr std::uint64_t kFnv1aBasis = 1469598103934665603ull;

// Continues `hash` over `bytes`.
constexpr std::uint64_t fnv1a(std::string_view bytes, std::uint64_t hash = kFnv1aBasis) {
  for (const char c : bytes) hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return hash;
}

// Lower-case hex digits, without leading zeros.
inline std::string to_hex(std::uint64_t value) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%llx", static_cast<unsigned long long>(value));
  return hex;
}

}  // namespace celkit
