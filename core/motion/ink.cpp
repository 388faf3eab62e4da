#include "ink.h"

#include <algorithm>
#include <cstdio>
#include <limits>

namespace rrr {

void InkRecorder::add(const Vec2& at, bool penDown, double minStep) {
    if (!penDown || !std::isfinite(at.x()) || !std::isfinite(at.y())) {
        m_open = false;
        return;
    }
    if (!m_open) {
        m_strokes.push_back({});
        m_open = true;
    }
    auto& pts = m_strokes.back().points;
    if (!pts.empty() && (at - pts.back()).norm() <= minStep) return;
    pts.push_back(at);
}

std::vector<InkStroke> inkOf(const std::vector<TrajectorySample>& samples, double upTo_s) {
    InkRecorder ink;
    for (const TrajectorySample& s : samples) {
        if (s.t > upTo_s) break;
        ink.add(Vec2(s.pose.x, s.pose.y), s.penDown);
    }
    return ink.strokes();
}

namespace {

std::string num(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

}  // namespace

std::string inkSvg(const std::vector<InkStroke>& strokes, const std::string& units, double strokeWidth) {
    double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
    for (const InkStroke& s : strokes)
        for (const Vec2& p : s.points) {
            x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x());
            y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
        }
    if (!(x1 >= x0)) x0 = y0 = 0.0, x1 = y1 = 1.0;
    const double margin = 2.0 * strokeWidth;
    x0 -= margin, y0 -= margin, x1 += margin, y1 += margin;
    const double w = x1 - x0, h = y1 - y0;
    const bool physical = units == "mm" || units == "cm" || units == "in";
    const std::string unit = physical ? units : "";
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on chains of operator+.
    std::string out("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    out.append("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"").append(num(w)).append(unit);
    out.append("\" height=\"").append(num(h)).append(unit);
    out.append("\" viewBox=\"0 0 ").append(num(w)).append(" ").append(num(h)).append("\">\n");
    out.append("<g fill=\"none\" stroke=\"#1a237e\" stroke-width=\"").append(num(strokeWidth));
    out.append("\" stroke-linecap=\"round\" stroke-linejoin=\"round\">\n");
    auto point = [&](const Vec2& p) {
        // World y up, SVG y down.
        out.append(num(p.x() - x0)).append(",").append(num(y1 - p.y()));
    };
    for (const InkStroke& s : strokes) {
        if (s.points.empty()) continue;
        out.append("<polyline points=\"");
        for (std::size_t k = 0; k < s.points.size(); ++k) {
            if (k) out.append(" ");
            point(s.points[k]);
        }
        // A single point still shows as a dot.
        if (s.points.size() == 1) out.append(" "), point(s.points[0]);
        out.append("\"/>\n");
    }
    out.append("</g>\n</svg>\n");
    return out;
}

}  // namespace rrr
