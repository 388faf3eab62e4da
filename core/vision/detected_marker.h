#pragma once
//! A marker as the detector found it in a frame (markers.h finds them): its id, its corners
//! and how well each corner is placed.

#include <Eigen/Core>

#include <array>

namespace rrr::vision {

//! σ of a corner whose edges could not be fitted (OpenCV's estimate alone) [px].
constexpr double kUnrefinedCornerPx = 0.5;
//! The least σ a corner is given [px]: how well the edge model matches a real edge.
constexpr double kCornerFloorPx = 0.02;

//! One detected marker: its id and corners in image pixels, distorted (as seen), OpenCV's order.
struct DetectedMarker {
    int id = 0;
    std::array<Eigen::Vector2d, 4> corners;
    //! How well each corner is placed [px, per axis]: from the spread of the edge points its
    //! two sides were fitted through.
    std::array<double, 4> sigmaPx{kUnrefinedCornerPx, kUnrefinedCornerPx, kUnrefinedCornerPx, kUnrefinedCornerPx};
};

}  // namespace rrr::vision
