#pragma once
//! The ink: what the pen draws, the pen-down stretches of the point a path or run moves
//! (P, or the tool point the robot is seen from), as polylines in robot units; and the
//! drawing as SVG text at true scale. No Qt, no I/O.

#include "trajectory.h"

#include <string>
#include <vector>

namespace rrr {

//! One pen-down stretch.
struct InkStroke {
    std::vector<Vec2> points;
};

//! Collects strokes from positions in time order (samples of a path, or the poses a machine
//! reports during a run): a point with the pen up ends the stroke.
class InkRecorder {
public:
    //! Adds where the pen is; `minStep` skips points closer than that to the last one.
    void add(const Vec2& at, bool penDown, double minStep = 0.0);
    void clear() { m_strokes.clear(), m_open = false; }
    const std::vector<InkStroke>& strokes() const { return m_strokes; }
    bool empty() const { return m_strokes.empty(); }

private:
    std::vector<InkStroke> m_strokes;
    bool m_open = false;
};

//! The ink of a sampled path up to time `t` (all of it by default).
std::vector<InkStroke> inkOf(const std::vector<TrajectorySample>& samples, double upTo_s = 1e300);

//! The drawing as an SVG document at true scale: `units` "mm" (or "cm", "in") sets the page
//! size in those units, one robot unit per unit; other units are drawn 1:1 as user units.
//! World +y is up (the SVG's y axis points down). `strokeWidth` in robot units.
std::string inkSvg(const std::vector<InkStroke>& strokes, const std::string& units, double strokeWidth = 0.5);

}  // namespace rrr
