#pragma once
//! A grid of square cells over a rectangle of the task plane.

#include "kinematics/types.h"

#include <optional>
#include <string>

namespace rrr::analysis {

//! Axis-aligned rectangle in robot units.
struct Bounds {
    double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
    double width() const { return x1 - x0; }
    double height() const { return y1 - y0; }
};

//! `cols` × `rows` square cells of side `cell`, cell (0, 0) at the corner (x0, y0); row r
//! runs along x at y0 + (r + ½)·cell (rows go up, as y does).
struct MapGrid {
    double x0 = 0.0, y0 = 0.0, cell = 1.0;
    int cols = 0, rows = 0;

    Vec2 centre(int col, int row) const { return {x0 + (col + 0.5) * cell, y0 + (row + 0.5) * cell}; }
    std::size_t size() const { return std::size_t(cols) * std::size_t(rows); }
    std::size_t index(int col, int row) const { return std::size_t(row) * std::size_t(cols) + std::size_t(col); }
    double cellArea() const { return cell * cell; }
};

//! Smallest and largest resolution (cells along the longer side).
constexpr int kMinResolution = 2;
constexpr int kMaxResolution = 4096;

//! The grid with `resolution` cells along the longer side of `bounds`, centred on them (the
//! shorter side rounded up to whole cells). nullopt when the bounds are empty or not finite
//! or the resolution is out of range; `why` says which.
std::optional<MapGrid> makeGrid(const Bounds& bounds, int resolution, std::string* why = nullptr);

}  // namespace rrr::analysis
