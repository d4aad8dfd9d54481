#pragma once
// Private to segment/: moving libsvm models to and from their text form (libsvm reads and
// writes models only through files, so a temporary file carries the text).
#include <string>

#include <libsvm/svm.h>

namespace celkit::segment {

// The model in libsvm's text format.
std::string libsvm_model_text(const svm_model* model);
// Parses libsvm's text format; returns null if libsvm cannot read it.
svm_model* libsvm_model_from_text(const std::string& text);
// Silences libsvm's progress output (it prints to stdout otherwise). Idempotent.
void silence_libsvm();

}  // namespace celkit::segment
