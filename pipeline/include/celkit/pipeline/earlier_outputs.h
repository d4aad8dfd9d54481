#pragma once
// What an earlier run left in an output folder that this run does not write again. Every job's
// manifest lists its outputs ("outputs": [{"path": relative to the folder, ...}]). A rerun that
// writes fewer (fewer inbetweens, frames or reductions) removes the files only the earlier
// manifest lists, and the folders that leaves empty, so that the folder is what its new manifest
// says. Files no manifest listed (the user's own) are left alone, and so is every path that
// would leave the folder.
#include <filesystem>
#include <set>

#include <nlohmann/json_fwd.hpp>

namespace celkit::pipeline {

class EarlierOutputs {
 public:
  // Reads `dir`/manifest.json if there is one; an unreadable one lists nothing.
  explicit EarlierOutputs(const std::filesystem::path& dir);
  // After this run's manifest is written: removes what the earlier one listed and `outputs`
  // (this run's "outputs" array) does not. Throws InputError naming a file that cannot be removed.
  void remove_unlisted(const nlohmann::json& outputs) const;

 private:
  std::filesystem::path dir_;
  std::set<std::filesystem::path> listed_;
};

}  // namespace celkit::pipeline
