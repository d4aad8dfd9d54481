#include "libsvm_text.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <unistd.h>

#include <celkit/core/error.h>

namespace celkit::segment {
namespace {

// A uniquely named temporary file, removed when this goes out of scope.
struct TemporaryFile {
  std::string path;
  TemporaryFile() {
    path = (std::filesystem::temp_directory_path() / "celkit-svm-XXXXXX").string();
    const int fd = ::mkstemp(path.data());
    if (fd < 0) throw Error("cannot create a temporary file in " + std::filesystem::temp_directory_path().string());
    ::close(fd);
  }
  ~TemporaryFile() { std::remove(path.c_str()); }
};

}  // namespace

std::string libsvm_model_text(const svm_model* model) {
  TemporaryFile file;
  if (svm_save_model(file.path.c_str(), model) != 0) throw Error("libsvm could not save its model");
  std::ifstream in(file.path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

svm_model* libsvm_model_from_text(const std::string& text) {
  TemporaryFile file;
  {
    std::ofstream out(file.path);
    out << text;
  }
  return svm_load_model(file.path.c_str());
}

void silence_libsvm() {
  static std::once_flag once;
  std::call_once(once, [] { svm_set_print_string_function([](const char*) {}); });
}

}  // namespace celkit::segment
