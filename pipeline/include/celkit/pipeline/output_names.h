#pragma once
// Names of the numbered outputs the jobs write, one per inbetween: stem_01.ext, stem_02.ext, ...
#include <cstdio>
#include <string>

namespace celkit::pipeline {

inline std::string numbered(const std::string& stem, std::size_t i, const std::string& ext) {
  char name[96];
  std::snprintf(name, sizeof name, "%s_%02zu.%s", stem.c_str(), i + 1, ext.c_str());
  return name;
}

}  // namespace celkit::pipeline
