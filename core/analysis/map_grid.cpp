#include "map_grid.h"

#include <cmath>

namespace rrr::analysis {

std::optional<MapGrid> makeGrid(const Bounds& b, int resolution, std::string* why) {
    const auto fail = [why](const char* text) {
        if (why) *why = text;
        return std::nullopt;
    };
    if (!(std::isfinite(b.x0) && std::isfinite(b.y0) && std::isfinite(b.x1) && std::isfinite(b.y1)))
        return fail("bounds must be finite numbers");
    if (!(b.x1 > b.x0) || !(b.y1 > b.y0)) return fail("bounds must have x1 > x0 and y1 > y0");
    if (resolution < kMinResolution || resolution > kMaxResolution) return fail("resolution must be 2..4096");
    MapGrid g;
    const double longer = std::max(b.width(), b.height());
    g.cell = longer / resolution;
    g.cols = std::max(1, int(std::ceil(b.width() / g.cell - 1e-9)));
    g.rows = std::max(1, int(std::ceil(b.height() / g.cell - 1e-9)));
    g.x0 = 0.5 * (b.x0 + b.x1) - 0.5 * g.cols * g.cell;
    g.y0 = 0.5 * (b.y0 + b.y1) - 0.5 * g.rows * g.cell;
    return g;
}

}  // namespace rrr::analysis
