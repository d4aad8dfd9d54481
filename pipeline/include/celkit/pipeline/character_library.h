#pragma once
// A character library as its consumers read it (re-sequencing, repair): the manifest of
// `celkit library build` (library_manifest.h), its frames by stem in sequence order, and each
// frame's mask, cutout and layer partition.
//
// Layers are optional. When LIB/layers/<stem>.png exists for a frame (a layer partition,
// README "File formats", with LIB/layers/layers.json for names and paint order), an inbetween
// whose two keys both have one uses them; otherwise the whole silhouette is one layer.
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include <celkit/contour/layer_partition.h>
#include <celkit/pipeline/library_manifest.h>
#include <celkit/pipeline/raster_inbetween.h>

namespace celkit::pipeline {

class CharacterLibrary {
 public:
  // Throws InputError naming the file: no manifest, not a library, another manifest version.
  explicit CharacterLibrary(const std::filesystem::path& folder);

  const std::filesystem::path& folder() const { return folder_; }
  const std::vector<FrameRecord>& frames() const { return manifest_.frames; }
  const std::string& settings() const { return manifest_.settings; }  // the build's, as JSON text
  const std::string& stem(std::size_t i) const { return stems_[i]; }
  std::size_t size() const { return stems_.size(); }

  // The frame's index, or -1.
  int find(const std::string& stem) const;
  // Why the frame cannot be used as a key (failed, empty, another size than the library's),
  // or "" if it can.
  std::string unusable(std::size_t i) const;
  // The frame size most frames have.
  cv::Size frame_size() const { return size_; }

  cv::Mat mask(std::size_t i) const;    // CV_8U 0/255; InputError naming the file if unreadable
  cv::Mat cutout(std::size_t i) const;  // straight RGBA as stored
  std::filesystem::path mask_path(std::size_t i) const { return folder_ / manifest_.frames[i].mask; }

  // The two keys' layer partitions for an inbetween between frames a and b: the library's when
  // both have one, else each whole silhouette as layer 1.
  std::pair<contour::LayerPartition, contour::LayerPartition> layers(std::size_t a, std::size_t b) const;

 private:
  std::filesystem::path folder_;
  LibraryManifest manifest_;
  std::vector<std::string> stems_;
  cv::Size size_;
};

// The raster inbetween between library frames a and b: their cutouts and layers (above).
// Throws as RasterInbetween does.
RasterInbetween library_inbetween(const CharacterLibrary& library, std::size_t a, std::size_t b,
                                  const RasterInbetweenOptions& options = {});

}  // namespace celkit::pipeline
