#pragma once
//! Maps (core/analysis) as CSV: one row per cell, its centre and its value.

#include "analysis/maps.h"

#include <optional>
#include <string>

namespace rrr {

//! The header line of a kind's CSV: `x,y,type1,type2` (singularity), `x,y,dexterity`,
//! `x,y,phi_deg` (orientation: reachable φ in degrees), `x,y,count,modes` (modes: how many
//! and which working modes, space separated).
std::string mapCsvHeader(analysis::MapKind kind);

//! Writes the map, rows of the grid from the lowest y, each from the lowest x; a value that
//! is not defined (an unreachable cell) is an empty field. Then reads the file back and
//! checks its header and row count. The error, or nullopt when written and checked.
std::optional<std::string> writeMapCsv(const std::string& path, const analysis::MapResult& map);

}  // namespace rrr
