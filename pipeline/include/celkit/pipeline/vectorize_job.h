#pragma once
// `celkit vectorize`: scanned line art to stroke graphs. For each scan: the stroke-graph JSON,
// its SVG (variable width as filled outlines) and an overlay of the strokes and salient points
// on the scan.
#include <filesystem>
#include <vector>

#include <celkit/core/progress.h>
#include <celkit/core/stroke_graph.h>
#include <celkit/vectorize/vectorizer.h>

namespace celkit::pipeline {

// Scans larger than this many pixels are refused (the graph of a 100-megapixel page is rarely
// what anyone wants, and thinning it takes gigabytes).
inline constexpr double kMaxVectorizePixels = 100e6;

struct VectorizeJobOptions {
  std::vector<std::filesystem::path> scans;
  // A .json file (one scan only): the graph there, its SVG and overlay beside it. Otherwise a
  // folder: <stem>.json, <stem>.svg and <stem>_overlay.png per scan, and manifest.json.
  std::filesystem::path output;
  vectorize::VectorizeOptions vectorize;
  Progress progress;
};

struct VectorizedScan {
  std::filesystem::path scan, graph, svg, overlay;
  std::size_t strokes = 0, lines = 0, junctions = 0, ends = 0, corners = 0;
  vectorize::VectorizeReport report;  // the line width, and whether the key was consolidated
  double seconds = 0;
};

// Throws InputError for a scan that cannot be read or is not line art (naming it), or for a
// .json output with several scans.
std::vector<VectorizedScan> run_vectorize_job(const VectorizeJobOptions& options);

// The overlay: the scan faded, each stroke's centreline in colour, junctions red, ends blue,
// corner points green.
cv::Mat stroke_overlay(const cv::Mat& scan, const StrokeGraph& graph);

}  // namespace celkit::pipeline
