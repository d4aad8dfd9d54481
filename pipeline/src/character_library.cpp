#include <celkit/pipeline/character_library.h>

#include <algorithm>
#include <map>

#include <opencv2/core.hpp>

#include <celkit/core/error.h>
#include <celkit/core/image_io.h>
#include <celkit/core/mask_metrics.h>

namespace celkit::pipeline {
namespace fs = std::filesystem;

CharacterLibrary::CharacterLibrary(const fs::path& folder) : folder_(folder) {
  std::optional<LibraryManifest> manifest = read_manifest(folder);
  if (!manifest) throw InputError(folder.string() + ": no manifest.json; not a celkit library (celkit library build)");
  manifest_ = std::move(*manifest);
  std::map<std::pair<int, int>, int> sizes;
  for (const FrameRecord& r : manifest_.frames) {
    stems_.push_back(fs::path(r.input).stem().string());
    if (!r.failed()) ++sizes[{r.width, r.height}];
  }
  if (!sizes.empty()) {
    const auto common = std::max_element(sizes.begin(), sizes.end(), [](auto& a, auto& b) { return a.second < b.second; });
    size_ = cv::Size(common->first.first, common->first.second);
  }
}

int CharacterLibrary::find(const std::string& stem) const {
  const auto it = std::find(stems_.begin(), stems_.end(), stem);
  return it == stems_.end() ? -1 : static_cast<int>(it - stems_.begin());
}

std::string CharacterLibrary::unusable(std::size_t i) const {
  const FrameRecord& r = manifest_.frames[i];
  if (r.failed()) return "failed (" + r.error + ")";
  if (r.area == 0) return "empty (no character found)";
  if (cv::Size(r.width, r.height) != size_) return "of another size than the library's";
  return "";
}

cv::Mat CharacterLibrary::mask(std::size_t i) const {
  const cv::Mat m = read_image(mask_path(i));
  if (m.size() != size_) throw InputError(mask_path(i).string() + ": not the library's frame size");
  return mask_from_image(m);
}

cv::Mat CharacterLibrary::cutout(std::size_t i) const {
  const fs::path path = folder_ / manifest_.frames[i].cutout;
  const cv::Mat c = read_image(path);
  if (c.size() != size_ || c.channels() != 4) throw InputError(path.string() + ": not an RGBA cutout of the library's frame size");
  return c;
}

std::pair<contour::LayerPartition, contour::LayerPartition> CharacterLibrary::layers(std::size_t a, std::size_t b) const {
  const fs::path la = folder_ / "layers" / (stems_[a] + ".png"), lb = folder_ / "layers" / (stems_[b] + ".png");
  if (fs::is_regular_file(la) && fs::is_regular_file(lb)) {
    const fs::path names = folder_ / "layers" / "layers.json";
    const fs::path n = fs::is_regular_file(names) ? names : fs::path();
    return {contour::read_layer_partition(la, n), contour::read_layer_partition(lb, n)};
  }
  const auto whole = [&](std::size_t i) {
    contour::LayerPartition p;
    mask(i).convertTo(p.labels, CV_16U, 1.0 / 255);
    p.depth = CV_8U;
    p.layers = {{1, "character"}};
    return p;
  };
  return {whole(a), whole(b)};
}

RasterInbetween library_inbetween(const CharacterLibrary& library, std::size_t a, std::size_t b,
                                  const RasterInbetweenOptions& options) {
  const auto [la, lb] = library.layers(a, b);
  return RasterInbetween(library.cutout(a), library.cutout(b), la, lb, options);
}

}  // namespace celkit::pipeline
