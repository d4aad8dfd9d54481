// The residual motion that sets Kort's unit of translation: what the drawings' frames explain
// is not counted, what they cannot is.
#include <gtest/gtest.h>

#include <celkit/kort/shot_motion.h>
#include <celkit/kort/stroke_chains.h>

#include "kort/drawings.h"

namespace celkit::kort {
namespace {

using namespace drawings;

TEST(ShotMotion, ADrawingThatShiftsAndStretchesHasNoResidual) {
  const std::vector<Polyline> lines{circle({200, 200}, 60), line({120, 320}, {300, 320}), line({150, 100}, {150, 160})};
  const ChainGraph a = chain_graph(graph_of(lines));
  // Scaled by 1.2 about (200, 200) and shifted by (15, -8): the frames carry every point of A
  // onto B, so what is left is rasterising to whole pixels.
  const ChainGraph b = chain_graph(graph_of(lines, [](cv::Point2d p) { return cv::Point2d(200, 200) + 1.2 * (p - cv::Point2d(200, 200)) + cv::Point2d(15, -8); }));
  EXPECT_LT(residual_motion(a, b, 1.0), 1.5);
  EXPECT_LT(residual_motion(a, a, 1.0), 1e-6);
}

TEST(ShotMotion, AMarkThatMovesAloneIsTheResidual) {
  // A square outline that stays, and a 6 px mark inside it that moves 100 px to the right. The
  // mark is too little ink to move the frames by more than about a pixel, so its ink is left
  // about 100 px from its new place (the square is further), and the square's next to nothing.
  const Polyline square{{50, 50}, {450, 50}, {450, 450}, {50, 450}, {50, 50}};
  const ChainGraph a = chain_graph(graph_of({square, line({200, 247}, {200, 253})}, {}, 500));
  const ChainGraph b = chain_graph(graph_of({square, line({300, 247}, {300, 253})}, {}, 500));
  EXPECT_NEAR(residual_motion(a, b, 1.0), 100, 3);
  EXPECT_LT(residual_motion(a, b, 0.5), 1.5);
}

TEST(ShotMotion, AKeyWithoutInkHasNone) {
  const ChainGraph a = chain_graph(graph_of({line({10, 10}, {90, 90})}));
  const ChainGraph empty(std::vector<Chain>{}, {100, 100});
  EXPECT_EQ(residual_motion(a, empty, 0.95), 0);
}

}  // namespace
}  // namespace celkit::kort
