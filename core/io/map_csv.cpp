#include "map_csv.h"

#include <cmath>
#include <cstdio>
#include <fstream>

namespace rrr {

namespace {

std::string number(double v) {
    if (std::isnan(v)) return {};
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}

}  // namespace

std::string mapCsvHeader(analysis::MapKind kind) {
    switch (kind) {
    case analysis::MapKind::Singularity: return "x,y,type1,type2";
    case analysis::MapKind::Dexterity: return "x,y,dexterity";
    case analysis::MapKind::Orientation: return "x,y,phi_deg";
    case analysis::MapKind::Modes: return "x,y,count,modes";
    }
    return "x,y,value";
}

std::optional<std::string> writeMapCsv(const std::string& path, const analysis::MapResult& map) {
    const analysis::MapGrid& g = map.grid;
    const std::string header = mapCsvHeader(map.request.kind);
    {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        if (!out) return "cannot open " + path + " for writing";
        out << header << "\n";
        for (int r = 0; r < g.rows; ++r) {
            for (int c = 0; c < g.cols; ++c) {
                const std::size_t i = g.index(c, r);
                const Vec2 p = g.centre(c, r);
                out << number(p.x()) << ',' << number(p.y()) << ',';
                switch (map.request.kind) {
                case analysis::MapKind::Singularity:
                    out << number(map.values[i]) << ',' << number(std::abs(map.typeIISigned[i]));
                    break;
                case analysis::MapKind::Modes: {
                    out << number(map.values[i]) << ',';
                    bool first = true;
                    for (int m = 0; m < 8; ++m) {
                        if (!(map.modes[i] & (1u << m))) continue;
                        out << (first ? "" : " ") << WorkingMode::fromIndex(m).toString();
                        first = false;
                    }
                    break;
                }
                default: out << number(map.values[i]); break;
                }
                out << '\n';
            }
        }
        out.flush();
        if (!out) return "could not write " + path;
    }
    std::ifstream in(path, std::ios::binary);
    std::string line;
    if (!in || !std::getline(in, line) || line != header) return "reading " + path + " back: the header is not there";
    std::size_t rows = 0;
    while (std::getline(in, line)) rows += !line.empty();
    if (rows != g.size())
        return "reading " + path + " back: " + std::to_string(rows) + " rows instead of " + std::to_string(g.size());
    return std::nullopt;
}

}  // namespace rrr
