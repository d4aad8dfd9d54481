#pragma once
// Putting a stroke on its ink: a thinning skeleton lies on pixel centres, so a line of even width
// (2 px, 4 px) gets a centreline half a pixel off to one side, and its thickness is an estimate.
// Here every vertex is moved along its normal to the middle of the ink's cross-section there,
// and takes the cross-section's length as its thickness: the stroke drawn again covers the ink
// it came from. Where the cross-section runs into other ink (a junction, a touching line) the
// vertex keeps its place and its measured width. The cross-section ends at the ink's boundary
// drawn smooth, the half-level contour of the mask interpolated bilinearly between pixel
// centres: along the axes that is the pixels' own edge, but across a diagonal line it runs
// through the staircase's steps where the nearest pixel's test follows its corners, which
// measured diagonal lines up to a pixel too wide (redraw ink IoU, kid frame 0: 0.849 -> 0.876).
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

// Where strokes meet, the ink of every branch merges: within half a line width of the junction
// the stroke lies inside the other branches' ink, no cross-section measures it, and its width
// there is the merged blob's. Each stroke's vertices nearer a junction (a node of three strokes
// or more) than half its median width take the width of its first vertex beyond, where that is
// narrower: drawn again, the strokes meet without a blob (issue 13). The redraw's ink IoU: kid
// frame 0 0.872 -> 0.876; jostc clean 2-0, 5-0, 7-0 0.915 -> 0.926, 0.938 -> 0.944, 0.934 ->
// 0.941 (0-0 0.933 -> 0.930). Where the strokes run is not touched.
void narrow_junction_ends(StrokeGraph& graph);

}  // namespace celkit::vectorize
