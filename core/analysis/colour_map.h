#pragma once
//! Colours of map values, shared by the PNG export of the command line and the view layers.

#include "maps.h"

#include <array>
#include <cstdint>
#include <vector>

namespace rrr::analysis {

//! 0xAARRGGBB.
using Rgba = std::uint32_t;

//! A perceptually ordered scale from dark blue (0) through green to yellow (1), readable by
//! colour-blind viewers (the viridis stops); values outside [0, 1] are clamped.
Rgba scaleColour(double t);

//! One colour per cell, image rows top (largest y) first, as an image stores them; cells
//! without a value are transparent.
std::vector<Rgba> mapImage(const MapResult& map);

//! The colour bar's range and title of a map kind: what 0 and 1 of the scale stand for.
struct ScaleLegend {
    double low = 0.0, high = 1.0;
    const char* title = "";  //!< English; the GUI translates it (context "rrr::analysis")
};
ScaleLegend scaleLegend(MapKind kind);

}  // namespace rrr::analysis
