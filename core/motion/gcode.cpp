#include "gcode.h"

#include "decimal.h"

#include <array>
#include <cctype>
#include <cmath>
#include <limits>
#include <vector>

namespace rrr {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Axis and offset values beyond this are typing errors (and would overflow the geometry).
constexpr double kMaxValue = 1e12;

struct Word {
    char letter = 0;
    double value = 0.0;
    int column = 0;
};

// The words of one line, at most one per letter except G.
struct Block {
    std::array<std::optional<Word>, 26> words{};
    std::optional<Word> motion, distance, plane, mcode;
    std::optional<Word> pen;  //!< M3 (down) or M5 (up), also from Z in the Z pen mode
    int firstColumn = 0;
    bool empty = true;
    const std::optional<Word>& operator[](char c) const { return words[c - 'A']; }
};

struct Failure {
    int column;
    std::string message;
};

std::string show(double v) {
    std::string s = std::to_string(v);
    while (s.size() > 1 && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
}

bool isInteger(double v) { return v == std::floor(v) && std::abs(v) < 1e9; }

// Splits a line into words; a failure names the column.
std::optional<Failure> tokenize(std::string_view line, Block& block, bool penFromZ) {
    std::size_t i = 0;
    bool first = true;
    while (i < line.size()) {
        const char c = line[i];
        if (c == ' ' || c == '\t' || c == '\r') {
            ++i;
            continue;
        }
        if (c == ';') break;
        if (c == '(') {
            const std::size_t close = line.find(')', i);
            if (close == std::string_view::npos) return Failure{int(i) + 1, "comment '(' is not closed on this line"};
            i = close + 1;
            continue;
        }
        if (c == ')') return Failure{int(i) + 1, "')' without an opening '('"};
        const int column = int(i) + 1;
        if (!std::isalpha(static_cast<unsigned char>(c)))
            return Failure{column, text::cat({"unexpected character '", std::string_view(&c, 1), "' (a word is a letter and a number)"})};
        const char letter = char(std::toupper(static_cast<unsigned char>(c)));
        const std::string_view rest = line.substr(i + 1);
        const std::size_t n = text::decimalPrefix(rest, false);
        if (n == 0) return Failure{column, text::cat({"'", std::string_view(&letter, 1), "' needs a number right after it"})};
        const std::optional<double> value = text::parseDecimal(rest.substr(0, n), false);
        if (!value) return Failure{column + 1, text::cat({"'", std::string_view(&letter, 1), "': not a finite number"})};
        i += 1 + n;
        const Word w{letter, *value, column};
        if (block.empty) block.firstColumn = column;
        block.empty = false;
        switch (letter) {
        case 'N':
            if (!first) return Failure{column, "a line number N must be the first word of its line"};
            if (!isInteger(w.value) || w.value < 0) return Failure{column, "a line number N must be a whole number"};
            break;
        case 'G': {
            if (!isInteger(w.value))
                return Failure{column, text::cat({"unsupported G code G", show(w.value), " (supported: G0 G1 G2 G3 G17 G90 G91)"})};
            const int g = int(w.value);
            std::optional<Word>* slot = nullptr;
            const char* group = "";
            if (g >= 0 && g <= 3) slot = &block.motion, group = "motion commands";
            else if (g == 90 || g == 91) slot = &block.distance, group = "distance modes";
            else if (g == 17) slot = &block.plane, group = "plane selections";
            else return Failure{column, text::cat({"unsupported G code G", show(w.value), " (supported: G0 G1 G2 G3 G17 G90 G91)"})};
            if (*slot)
                return Failure{column, text::cat({"two ", group, " on one line (G", show((*slot)->value), " and G", std::to_string(g), ")"})};
            *slot = w;
            break;
        }
        case 'M':
            if (isInteger(w.value) && (w.value == 3 || w.value == 5)) {
                if (block.pen) return Failure{column, "two pen commands on one line"};
                block.pen = w;
                break;
            }
            if (!isInteger(w.value) || (w.value != 2 && w.value != 30))
                return Failure{column, text::cat({"unsupported M code M", show(w.value), " (supported: M2 M3 M5 M30)"})};
            if (block.mcode) return Failure{column, "two M codes on one line"};
            block.mcode = w;
            break;
        case 'Z':
            if (!penFromZ)
                return Failure{column, "Z is not an axis of this robot (for Z as the pen, Z <= 0 down, choose the Z pen mode)"};
            if (block.pen) return Failure{column, "two pen commands on one line"};
            block.pen = Word{'M', w.value <= 0.0 ? 3.0 : 5.0, column};
            break;
        case 'S':
            if (block.words['S' - 'A']) return Failure{column, "S given twice on this line"};
            block.words['S' - 'A'] = w;
            break;
        case 'X': case 'Y': case 'A': case 'I': case 'J': case 'R': case 'F':
            if (block.words[letter - 'A']) return Failure{column, text::cat({std::string_view(&letter, 1), " given twice on this line"})};
            if (std::abs(w.value) > kMaxValue) return Failure{column, text::cat({std::string_view(&letter, 1), ": out of range (|value| ≤ 1e12)"})};
            block.words[letter - 'A'] = w;
            break;
        default:
            return Failure{column, text::cat({"unsupported word '", std::string_view(&letter, 1), show(w.value),
                                    "' (supported: G0-G3 G17 G90 G91 X Y A I J R F M2 M3 M5 M30 N S, Z as the pen)"})};
        }
        first = false;
    }
    return std::nullopt;
}

// Angle of v in (−π, π].
double angleOf(const Vec2& v) { return std::atan2(v.y(), v.x()); }

class Reader {
public:
    Reader(const WorkingMode& mode, double scale, const GcodeOptions& options)
        : m_path(mode, scale), m_scale(scale), m_options(options) {}

    std::optional<Failure> apply(const Block& b, int lineNo) {
        if (b.distance) m_incremental = b.distance->value == 91;
        if (const auto& f = b['F']) {
            if (!(f->value > 0.0)) return Failure{f->column, "F (feed) must be positive"};
            m_feed = f->value / 60.0;  // units/min → units/s
        }
        if (b.motion) m_motion = int(b.motion->value);
        if (b['S'] && !(b.pen && b.pen->value == 3.0)) return Failure{b['S']->column, "S belongs to M3 (pen down) on this robot"};
        if (b.pen) {
            m_pen = b.pen->value == 3.0 ? Pen::Down : Pen::Up;
            m_penCommands = true;
            m_penLine = lineNo;
        }
        const bool axes = b['X'] || b['Y'] || b['A'];
        const bool arcWords = b['I'] || b['J'] || b['R'];
        if (!axes && !arcWords) return std::nullopt;
        const Word& at = b.motion ? *b.motion : *(b['X'] ? b['X'] : b['Y'] ? b['Y'] : b['A'] ? b['A'] : b['I'] ? b['I'] : b['J'] ? b['J'] : b['R']);
        if (m_motion < 0) return Failure{at.column, "X/Y/A/I/J/R without a motion command (G0, G1, G2 or G3) in effect"};
        if (m_motion <= 1 && arcWords) {
            const Word& w = *(b['I'] ? b['I'] : b['J'] ? b['J'] : b['R']);
            return Failure{w.column, text::cat({std::string_view(&w.letter, 1), " belongs to arcs (G2, G3), not G", std::to_string(m_motion)})};
        }
        if (!m_started) {
            if (m_motion >= 2) return Failure{at.column, "an arc cannot be the first move: start with G0 or G1 to X Y"};
            if (m_incremental) return Failure{at.column, "an incremental (G91) first move: the position before it is unknown"};
            if (!b['X'] || !b['Y']) return Failure{at.column, "the first move must give both X and Y (the path's start)"};
            m_at = {b['X']->value, b['Y']->value, b['A'] ? degToRad(b['A']->value) : m_options.startPhi};
            m_started = true;
            return std::nullopt;
        }
        Pose target = m_at;
        auto axis = [&](char c, double& v, bool degrees) {
            if (const auto& w = b[c]) {
                const double value = degrees ? degToRad(w->value) : w->value;
                v = m_incremental ? v + value : value;
            }
        };
        axis('X', target.x, false);
        axis('Y', target.y, false);
        axis('A', target.phi, true);
        if (std::abs(target.x) > kMaxValue || std::abs(target.y) > kMaxValue || std::abs(target.phi) > degToRad(1e6))
            return Failure{at.column, "the move goes out of range (positions ≤ 1e12, A ≤ 1e6°)"};
        Segment seg;
        if (m_motion <= 1) {
            seg = lineSegment(m_at, target, m_scale);
            if (!(seg.length > 0.0)) return std::nullopt;  // already there
        } else {
            const std::optional<Failure> f = arc(b, at, target, seg);
            if (f) return f;
        }
        seg.feed = m_motion == 0 ? kInf : m_feed;
        seg.sourceLine = lineNo;
        seg.penLine = m_motion == 0 ? lineNo : m_penLine;
        m_pens.push_back(m_motion == 0 ? Pen::Up : m_pen);
        if (m_path.segments().size() >= m_options.maxSegments)
            return Failure{at.column, text::cat({"more than ", std::to_string(m_options.maxSegments), " segments"})};
        m_path.append(seg);
        m_at = seg.end;
        return std::nullopt;
    }

    //! The path with each segment's pen state: a file without pen commands draws all but
    //! its G0 travels; in one with them the pen is up until the first M3.
    Path path() const {
        Path out(m_path.mode(), m_scale);
        for (std::size_t k = 0; k < m_path.segments().size(); ++k) {
            Segment seg = m_path.segments()[k];
            seg.penDown = m_pens[k] == Pen::Down || (m_pens[k] == Pen::Unset && !m_penCommands);
            out.append(seg);
        }
        return out;
    }
    bool empty() const { return m_path.empty(); }
    bool started() const { return m_started; }

private:
    std::optional<Failure> arc(const Block& b, const Word& at, const Pose& target, Segment& seg) {
        if (!b['R'] && !b['I'] && !b['J'])
            return Failure{at.column, text::cat({"G", std::to_string(m_motion), " needs I J (centre offset) or R (radius)"})};
        const bool ccw = m_motion == 3;
        const Vec2 p0(m_at.x, m_at.y), p1(target.x, target.y);
        Vec2 centre;
        bool full = false;
        if (b['R']) {
            if (b['I'] || b['J']) return Failure{b['R']->column, "give I J or R for an arc, not both"};
            const double r = b['R']->value;
            const double d = (p1 - p0).norm();
            if (d <= 1e-12 * m_scale) return Failure{b['R']->column, "an R arc cannot be a full circle (use I J)"};
            if (!(std::abs(r) > 0.0)) return Failure{b['R']->column, "R must not be 0"};
            const double half = d / 2;
            if (std::abs(r) < half * (1.0 - 1e-9))
                return Failure{b['R']->column, text::cat({"R ", show(r), " is too small for the distance to the end (at least ", show(half), ")"})};
            const double h = std::sqrt(std::max(0.0, r * r - half * half));
            const Vec2 dir = (p1 - p0) / d, left(-dir.y(), dir.x());
            // The smaller arc (R > 0) has its centre on the side the arc turns to.
            const double side = (ccw ? 1.0 : -1.0) * (r > 0 ? 1.0 : -1.0);
            centre = (p0 + p1) / 2 + side * h * left;
        } else {
            centre = p0 + Vec2(b['I'] ? b['I']->value : 0.0, b['J'] ? b['J']->value : 0.0);
            full = (p1 - p0).norm() <= 1e-12 * m_scale;
        }
        const double r0 = (p0 - centre).norm(), r1 = (p1 - centre).norm();
        if (!(r0 > 1e-12 * m_scale)) return Failure{at.column, "the arc's centre is its start point (radius 0)"};
        if (std::abs(r1 - r0) > 1e-3 * r0 + 1e-6 * m_scale)
            return Failure{at.column, text::cat({"the end point is not on the arc: radius ", show(r0), " at the start, ", show(r1), " at the end"})};
        const double a0 = angleOf(p0 - centre), a1 = angleOf(p1 - centre);
        double sweep;
        if (full) {
            sweep = ccw ? 2 * kPi : -2 * kPi;
        } else {
            // Counter-clockwise: from a0 forward to a1, in (0, 2π); clockwise: backwards.
            double d = ccw ? a1 - a0 : a0 - a1;
            d = std::fmod(d, 2 * kPi);
            if (d <= 0) d += 2 * kPi;
            sweep = ccw ? d : -d;
        }
        seg = arcSegment(centre, r0, a0, sweep, m_at.phi, target.phi, m_scale);
        // The arc starts exactly where the path is (atan2/cos round-trips are off by ulps).
        seg.start = m_at;
        return std::nullopt;
    }

    enum class Pen { Unset, Up, Down };
    Path m_path;
    std::vector<Pen> m_pens;
    Pen m_pen = Pen::Unset;
    bool m_penCommands = false;
    int m_penLine = 0;  // the line of the pen command in effect
    double m_scale;
    GcodeOptions m_options;
    Pose m_at;
    bool m_started = false;
    bool m_incremental = false;
    int m_motion = -1;
    double m_feed = kInf;
};

}  // namespace

PathResult parseGcode(std::string_view text, const WorkingMode& mode, double lengthScale, const GcodeOptions& options) {
    PathResult result;
    int endLine = 0;
    Reader reader(mode, lengthScale, options);
    int lineNo = 0;
    std::size_t pos = 0;
    while (pos <= text.size()) {
        std::size_t nl = text.find('\n', pos);
        if (nl == std::string_view::npos) nl = text.size();
        const std::string_view line = text.substr(pos, nl - pos);
        ++lineNo;
        pos = nl + 1;
        Block block;
        if (const auto f = tokenize(line, block, options.penFromZ)) {
            result.error = {lineNo, f->column, f->message};
            return result;
        }
        if (block.empty) continue;
        if (endLine > 0) {
            result.error = {lineNo, block.firstColumn,
                            text::cat({"text after the program end (M2/M30 on line ", std::to_string(endLine), ")"})};
            return result;
        }
        if (const auto f = reader.apply(block, lineNo)) {
            result.error = {lineNo, f->column, f->message};
            return result;
        }
        if (block.mcode) endLine = lineNo;
    }
    if (reader.empty()) {
        result.error = {0, 0, reader.started() ? "the program has only one position: a path needs a move"
                                               : "the program has no moves"};
        return result;
    }
    result.path = reader.path();
    return result;
}

}  // namespace rrr
