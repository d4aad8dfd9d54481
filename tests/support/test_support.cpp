#include "support/test_support.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <celkit/core/image_io.h>
#include <celkit/pipeline/library_manifest.h>

namespace celkit::test {
namespace {

// The scratch folders this process made. They are removed when every test of the run passed,
// and kept (for a look at what a failing test wrote) when one failed.
std::vector<std::filesystem::path>& scratch_folders() {
  static std::vector<std::filesystem::path> folders;
  return folders;
}

class ScratchCleanup : public ::testing::Environment {
 public:
  void TearDown() override {
    if (!::testing::UnitTest::GetInstance()->Passed()) return;
    std::error_code ignored;
    for (const auto& dir : scratch_folders()) std::filesystem::remove_all(dir, ignored);
  }
};

[[maybe_unused]] const auto* const kScratchCleanup = ::testing::AddGlobalTestEnvironment(new ScratchCleanup);

}  // namespace

std::filesystem::path scratch_dir(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string test = info ? std::string(info->test_suite_name()) + "." + info->name() : "test";
  const auto dir = std::filesystem::temp_directory_path() /
                   ("celkit-" + test + "-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  if (std::find(scratch_folders().begin(), scratch_folders().end(), dir) == scratch_folders().end())
    scratch_folders().push_back(dir);
  return dir;
}

CommandResult run_celkit(const std::string& arguments) {
  CommandResult result;
  const std::string command = std::string("'") + CELKIT_BINARY + "' " + arguments + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return result;
  std::array<char, 4096> buffer{};
  for (std::size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) result.output.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

void expect_input_error(const CommandResult& r, const std::string& expect, const std::filesystem::path& output) {
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("celkit: error: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(expect), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_FALSE(std::filesystem::exists(output)) << output;
}

void expect_input_errors(const std::vector<BadInput>& cases, const std::filesystem::path& output) {
  for (const BadInput& c : cases) {
    SCOPED_TRACE(c.arguments);
    expect_input_error(run_celkit(c.arguments), c.expect, output);
  }
}

std::filesystem::path kid_truth_library(const std::filesystem::path& dir, int step) {
  const std::filesystem::path kid = data_dir() / "kid/scanned";
  pipeline::LibraryManifest manifest;
  manifest.settings = "{}";
  for (int i = 0; i <= 60; i += step) {
    char stem[32];
    std::snprintf(stem, sizeof stem, "frame_%04d", i);
    const cv::Mat scan = read_image(kid / "frames" / (std::string(stem) + ".jpg"));
    const cv::Mat mask = read_image(kid / "truth" / (std::string(stem) + ".png")) > 127;
    cv::Mat cutout;
    cv::cvtColor(scan, cutout, cv::COLOR_RGB2RGBA);
    cv::insertChannel(mask, cutout, 3);
    cutout.setTo(cv::Scalar::all(0), mask == 0);
    pipeline::FrameRecord r;
    r.input = (kid / "frames" / (std::string(stem) + ".jpg")).string();
    r.mask = "masks/" + std::string(stem) + ".png";
    r.cutout = "cutouts/" + std::string(stem) + ".png";
    r.width = mask.cols, r.height = mask.rows;
    r.area = cv::countNonZero(mask);
    const cv::Rect box = cv::boundingRect(mask);
    r.bbox[0] = box.x, r.bbox[1] = box.y, r.bbox[2] = box.width, r.bbox[3] = box.height;
    r.method = "truth";
    write_image(dir / r.mask, mask);
    write_image(dir / r.cutout, cutout);
    manifest.frames.push_back(r);
  }
  pipeline::write_manifest(dir, manifest);
  return dir;
}

}  // namespace celkit::test
