#pragma once
//! Image and cv::Mat, both ways, without copying pixels: for core/vision's sources and the
//! tests and benchmarks that make frames with OpenCV. Nothing else includes this.

#include "image.h"

#include <opencv2/core.hpp>

namespace rrr::vision {

//! A matrix over the image's pixels (CV_8UC1 or CV_8UC3; empty for an empty image): a view,
//! valid while `image` (or a copy of it) lives, which must not be written through: clone()
//! it to draw. Not of a temporary image, whose pixels may go with it.
cv::Mat matOf(const Image& image);
cv::Mat matOf(const Image&& image) = delete;

//! An image sharing the matrix's pixels, which must not be written afterwards (clone() first
//! when they will be). Throws std::invalid_argument unless `mat` is empty, CV_8UC1 or CV_8UC3.
Image imageOf(const cv::Mat& mat);

}  // namespace rrr::vision
