#pragma once
// Guo-Hall thinning ("Parallel thinning with two-subiteration algorithms", Comm. ACM 32(3),
// 1989), the skeleton the vectorizer traces. The result is pixel for pixel that of OpenCV's
// cv::ximgproc::thinning(THINNING_GUOHALL): the same two sub-iterations, each deciding every
// pixel on the image as it was before the sub-iteration, until a pass deletes nothing; pixels on
// the image's border are never deleted.
//
// OpenCV (4.6, Debian 12) evaluates every pixel of the image in every sub-iteration. Only ink
// can be deleted, so this evaluates the ink alone, by a table over the 256 neighbourhoods, and a
// key, a tenth ink or less, thins 30-57x faster (bench_vectorize prints the ratio).
#include <opencv2/core/mat.hpp>

namespace celkit::vectorize {

// The ink (CV_8U, nonzero = ink) thinned to a one-pixel-wide skeleton, 0/255.
cv::Mat thin_ink(const cv::Mat& ink);

}  // namespace celkit::vectorize
