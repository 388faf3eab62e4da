#include "robot.h"

#include "geometry.h"

#include <algorithm>

namespace rrr {

namespace {

// Checked before any norm is taken: with every coordinate within 1e100 none can overflow.
void requireFinite(const Vec2& v, const std::string& field) {
    if (!std::isfinite(v.x()) || !std::isfinite(v.y()))
        throw RobotError(field, RRR_TRANSLATE_NOOP("rrr::RobotError", "must be finite numbers"));
    if (std::abs(v.x()) > Robot::kMaxLength || std::abs(v.y()) > Robot::kMaxLength)
        throw RobotError(field, RRR_TRANSLATE_NOOP("rrr::RobotError",
                                                   "coordinates must be at most 1e100 in magnitude (rescale the units)"));
}

void requireLength(double v, const std::string& field) {
    if (!std::isfinite(v)) throw RobotError(field, RRR_TRANSLATE_NOOP("rrr::RobotError", "must be a finite number"));
    if (!(v > 0.0)) throw RobotError(field, RRR_TRANSLATE_NOOP("rrr::RobotError", "must be positive"));
    if (v < Robot::kMinLength || v > Robot::kMaxLength)
        throw RobotError(field, RRR_TRANSLATE_NOOP("rrr::RobotError",
                                                   "must be between 1e-100 and 1e100 (rescale the units)"));
}

// "name[i]"; built by appending (GCC 12 warns falsely on operator+ chains at -O3).
std::string indexed(const char* name, int i) {
    std::string s(name);
    s.append(1, '[').append(std::to_string(i)).append(1, ']');
    return s;
}

}  // namespace

std::string RobotError::fill(const char* problem, const std::vector<std::string>& args) {
    std::string out;
    for (const char* c = problem; *c; ++c) {
        if (c[0] == '%' && c[1] >= '1' && c[1] <= '9' && std::size_t(c[1] - '1') < args.size()) {
            out += args[std::size_t(c[1] - '1')];
            ++c;
        } else {
            out += *c;
        }
    }
    return out;
}

std::string RobotError::compose(const std::string& field, const char* problem, const std::vector<std::string>& args,
                                const std::string& file) {
    std::string out = field;
    out.append(": ").append(fill(problem, args));
    if (!file.empty()) out.append(" (in ").append(file).append(")");
    return out;
}

Robot::Robot(std::string name, std::string units, std::array<Vec2, 3> base,
             std::array<double, 3> crank, std::array<double, 3> link,
             std::array<Vec2, 3> platform)
    : m_name(std::move(name)), m_units(std::move(units)), m_base(base), m_crank(crank),
      m_link(link), m_platform(platform) {
    for (int i = 0; i < 3; ++i) {
        requireFinite(m_base[i], indexed("base", i));
        requireLength(m_crank[i], indexed("crank", i));
        requireLength(m_link[i], indexed("link", i));
        requireFinite(m_platform[i], indexed("platform", i));
    }
    double reach = 0.0, baseRadius = 0.0, platformRadius = 0.0;
    const Vec2 baseCentre = (m_base[0] + m_base[1] + m_base[2]) / 3.0;
    const Vec2 platCentre = (m_platform[0] + m_platform[1] + m_platform[2]) / 3.0;
    for (int i = 0; i < 3; ++i) {
        reach = std::max(reach, m_crank[i] + m_link[i]);
        baseRadius = std::max(baseRadius, (m_base[i] - baseCentre).norm());
        platformRadius = std::max(platformRadius, (m_platform[i] - platCentre).norm());
    }
    m_size = std::max({reach, baseRadius, platformRadius});

    // Lengths far below the robot's size are typing errors (1e-300 for 300), and two chains
    // on one ground joint is not a robot this model describes.
    const double tiny = 1e-9 * m_size;
    for (int i = 0; i < 3; ++i) {
        const char* tooSmall = RRR_TRANSLATE_NOOP("rrr::RobotError", "too small for a robot of this size");
        if (m_crank[i] < tiny) throw RobotError(indexed("crank", i), tooSmall);
        if (m_link[i] < tiny) throw RobotError(indexed("link", i), tooSmall);
        for (int k = 0; k < i; ++k)
            if ((m_base[i] - m_base[k]).norm() <= tiny)
                throw RobotError(indexed("base", i), RRR_TRANSLATE_NOOP("rrr::RobotError", "coincides with %1"),
                                 {indexed("base", k)});
    }

    // A platform whose joints are collinear (or coincide) has no orientation stiffness: the
    // model and every solver assume a true triangle.
    const double area2 = cross(m_platform[1] - m_platform[0], m_platform[2] - m_platform[0]);
    if (!(std::abs(area2) > 1e-9 * platformRadius * platformRadius) || platformRadius == 0.0)
        throw RobotError("platform", RRR_TRANSLATE_NOOP("rrr::RobotError",
                                                        "joints are collinear or coincide (degenerate platform)"));

    m_invSize = 1.0 / m_size;
    const double u = m_invSize;  // the table is in units of the size
    for (int k = 0; k < 4; ++k) {
        const int i = k % 3;
        const double crankU = m_crank[i] * u, linkU = m_link[i] * u;
        m_table.baseX[k] = m_base[i].x() * u;
        m_table.baseY[k] = m_base[i].y() * u;
        m_table.platformX[k] = m_platform[i].x() * u;
        m_table.platformY[k] = m_platform[i].y() * u;
        m_table.crank[k] = crankU;
        m_table.link[k] = linkU;
        m_table.crankSqMinusLinkSq[k] = (crankU - linkU) * (crankU + linkU);
        m_table.halfInvLink[k] = 0.5 / linkU;
        m_table.invCrankLink[k] = 1.0 / (crankU * linkU);
    }
}

Robot Robot::thesis() {
    // The VB6 program: ground joints at (0,0) and 1600·(±cos 60°, sin 60°); platform point 3
    // at 400 behind P, edges of 800 at ±30° (so P is not the centroid); all links 800.
    const double s3 = std::sqrt(3.0);
    return Robot("thesis", "program units",
                 {Vec2(0, 0), Vec2(800, 800 * s3), Vec2(-800, 800 * s3)}, {800, 800, 800},
                 {800, 800, 800},
                 {Vec2(-400, 0), Vec2(400 * s3 - 400, -400), Vec2(400 * s3 - 400, 400)});
}

Vec2 Robot::platformJoint(const Pose& pose, int i) const {
    double s, c;
    fastSinCos(pose.phi, s, c);
    return Vec2(pose.x, pose.y) + rotate(m_platform[i], c, s);
}

Vec2 Robot::crankTip(int i, double theta) const { return m_base[i] + m_crank[i] * unit(theta); }

const ToolPoint* Robot::tool(const std::string& name) const {
    for (const ToolPoint& t : m_tools)
        if (t.name == name) return &t;
    return nullptr;
}

void Robot::setTools(std::vector<ToolPoint> tools) {
    for (std::size_t k = 0; k < tools.size(); ++k) {
        const std::string field = std::string("tools.").append(tools[k].name.empty() ? "\"\"" : tools[k].name);
        if (tools[k].name.empty()) throw RobotError(field, RRR_TRANSLATE_NOOP("rrr::RobotError", "a tool point needs a name"));
        if (tools[k].name == "P")
            throw RobotError(field, RRR_TRANSLATE_NOOP("rrr::RobotError", "\"P\" is the platform's own point, not a tool name"));
        for (std::size_t j = 0; j < k; ++j)
            if (tools[j].name == tools[k].name) throw RobotError(field, RRR_TRANSLATE_NOOP("rrr::RobotError", "given twice"));
        requireFinite(tools[k].offset, field);
    }
    m_tools = std::move(tools);
}

}  // namespace rrr
