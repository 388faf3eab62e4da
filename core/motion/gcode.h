#pragma once
//! The G-code subset of a pen plotter, read into a Path.
//!
//! Words: G0 (rapid line), G1 (line), G2 / G3 (clockwise / counter-clockwise arc), G17 (the xy
//! plane, the only one), G90 / G91 (absolute / incremental X Y A), X Y (P's position, robot
//! units), A (φ, degrees), I J (arc centre relative to the arc's start, always incremental)
//! or R (radius; > 0 the arc of at most 180°, < 0 the larger one), F (feed, units/min, modal,
//! for G1–G3), M2 / M30 (program end), N (line number, first on its line). Comments: `( … )`
//! within a line and `;` to the end of the line. Letters in either case.
//!
//! The first move (G0 or G1 with absolute X and Y) sets the path's start; φ there is A or
//! `startPhi`. Every later move is a segment with its source line and its feed (+inf for G0
//! or before any F). A move to where P already is adds nothing. An arc's end must lie on its
//! circle within 0.1 % of the radius (+1e-6 of the length scale); the arc ends on the circle.
//!
//! The pen: M3 puts it down and M5 lifts it (an S word with M3 is accepted and ignored); with
//! `penFromZ`, a Z word does instead (Z ≤ 0 down, Z > 0 up; a line with only Z moves no axis),
//! otherwise Z is an error. A pen command on a line with a move applies before the move.
//! G0 always travels with the pen up. A file without pen commands draws every G1–G3; one with
//! them starts with the pen up.
//! Anything else — another word, a number where none belongs, a second X on a line, two
//! motion commands on a line, text after M2 — is an error naming the line and column.

#include "path_result.h"

#include <string_view>

namespace rrr {

struct GcodeOptions {
    double startPhi = 0.0;               //!< φ of the first move when it has no A [rad]
    std::size_t maxSegments = 1000000;   //!< more is an error (a runaway file)
    bool penFromZ = false;               //!< Z words move the pen (Z ≤ 0 down), not M3/M5 only
};

//! Parses G-code text into a path in working mode `mode` with length scale `lengthScale`.
PathResult parseGcode(std::string_view text, const WorkingMode& mode, double lengthScale,
                       const GcodeOptions& options = {});

}  // namespace rrr
