#include "contour.h"

#include <cmath>

namespace rrr::analysis {

std::vector<Segment> contourSegments(const MapGrid& g, const std::vector<double>& values, double level) {
    std::vector<Segment> out;
    if (values.size() != g.size()) return out;
    for (int r = 0; r + 1 < g.rows; ++r) {
        for (int c = 0; c + 1 < g.cols; ++c) {
            // Corners counter-clockwise from the lower left.
            const int cc[4] = {c, c + 1, c + 1, c}, rr[4] = {r, r, r + 1, r + 1};
            double v[4];
            bool defined = true;
            int mask = 0;
            for (int k = 0; k < 4; ++k) {
                v[k] = values[g.index(cc[k], rr[k])] - level;
                defined &= !std::isnan(v[k]);
                mask |= (v[k] > 0 ? 1 : 0) << k;
            }
            if (!defined || mask == 0 || mask == 15) continue;
            // The crossing on each side whose ends differ in sign.
            Vec2 cross[4];
            bool has[4] = {};
            for (int k = 0; k < 4; ++k) {
                const int n = (k + 1) % 4;
                if ((v[k] > 0) == (v[n] > 0)) continue;
                const double t = v[k] / (v[k] - v[n]);
                cross[k] = g.centre(cc[k], rr[k]) + t * (g.centre(cc[n], rr[n]) - g.centre(cc[k], rr[k]));
                has[k] = true;
            }
            if (mask == 5 || mask == 10) {
                // A saddle: the centre's value decides which corners the curves separate.
                const double centre = 0.25 * (v[0] + v[1] + v[2] + v[3]);
                const bool joinedFirst = (centre > 0) == (v[0] > 0);
                if (joinedFirst) {
                    out.push_back({cross[0], cross[1]});
                    out.push_back({cross[2], cross[3]});
                } else {
                    out.push_back({cross[3], cross[0]});
                    out.push_back({cross[1], cross[2]});
                }
                continue;
            }
            Vec2 ends[2];
            int n = 0;
            for (int k = 0; k < 4 && n < 2; ++k)
                if (has[k]) ends[n++] = cross[k];
            if (n == 2) out.push_back({ends[0], ends[1]});
        }
    }
    return out;
}

}  // namespace rrr::analysis
