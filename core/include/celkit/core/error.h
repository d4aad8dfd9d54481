#pragma once
// The one error policy of celkit (docs/ARCHITECTURE.md, "Errors and outputs"): library code throws these; the CLI
// catches them at the top, prints `celkit: error: <what>` and exits 2 (InputError) or 1.
#include <stdexcept>
#include <string>

namespace celkit {

// Base of every error celkit throws on purpose. what() is one line naming the file or value.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The user's input is at fault: a missing or unreadable file, a wrong size, a bad option.
class InputError : public Error {
 public:
  using Error::Error;
};

// A numerical method failed (a solve did not converge, a result was not finite).
class NumericError : public Error {
 public:
  using Error::Error;
};

}  // namespace celkit
