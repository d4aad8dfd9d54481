#pragma once
// Putting a stroke on its ink: a thinning skeleton lies on pixel centres, so a line of even width
// (2 px, 4 px) gets a centreline half a pixel off to one side, and its thickness is an estimate.
// Here every vertex is moved along its normal to the middle of the ink's cross-section there,
// and takes the cross-section's length as its thickness: the stroke drawn again covers the ink
// it came from. Where the cross-section runs into other ink (a junction, a touching line) the
// vertex keeps its place and its measured width.
#include <vector>

#include <opencv2/core/mat.hpp>

#include <celkit/core/stroke_graph.h>

namespace celkit::vectorize {

struct CrossSectionOptions {
  double step_px = 0.125;        // sampling step along the normal
  double longest_over_width = 1.6;  // a cross-section longer than this times the vertex's
                                    // measured width runs into other ink: left as it is
};

// `ink` CV_8U, nonzero = ink, in the stroke's pixel coordinates (pixel centres at integers).
// The ends keep their positions (they sit on the graph's nodes) but take the measured width.
void centre_on_ink(std::vector<StrokeVertex>& vertices, const cv::Mat& ink, const CrossSectionOptions& options = {});

// Thinning stops about half a line width short of a line's free end. Each free end of `graph`
// (a node with one stroke) is carried on along the stroke's direction there, over the ink, to
// where the ink ends: the stroke gets a last vertex half a pixel inside the tip, a pixel wide,
// so it tapers to the tip as a drawn line does. The node moves with it.
void extend_free_ends(StrokeGraph& graph, const cv::Mat& ink, const CrossSectionOptions& options = {});

}  // namespace celkit::vectorize
