#pragma once
// Scoring a line-art inbetween against the drawing held out between the keys, as AnimeInbet
// does (its utils/chamfer_distance.py): ink is grey below 0.99 of white; the mean over all
// pixels of true ink times the distance to the nearest predicted ink, and of predicted ink times
// the distance to the nearest true ink, each divided by the image diagonal, the two averaged and
// reported times 1e5.
#include <opencv2/core/mat.hpp>

namespace celkit::pipeline {

// Both images line art of one size (any celkit image; grey is the mean of the colour channels).
// An empty prediction or truth scores as if every pixel were a diagonal away. Throws InputError
// if the sizes differ.
double animeinbet_chamfer(const cv::Mat& predicted, const cv::Mat& truth);

// The grey (0 = black, 1 = white) of any celkit line-art image, alpha composited over white.
cv::Mat line_art_grey(const cv::Mat& image);

}  // namespace celkit::pipeline
