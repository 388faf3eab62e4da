#pragma once
//! Level curves of a map (marching squares over the cell centres).

#include "map_grid.h"

#include <utility>
#include <vector>

namespace rrr::analysis {

using Segment = std::pair<Vec2, Vec2>;

//! Segments of the curve value = level through the cell centres of `grid`, the crossing on
//! each side of a square placed by linear interpolation; squares with a NaN corner are left
//! out (the curve stops at the edge of the defined region).
std::vector<Segment> contourSegments(const MapGrid& grid, const std::vector<double>& values, double level);

}  // namespace rrr::analysis
