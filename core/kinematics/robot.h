#pragma once
//! Constant description of a planar 3-RRR robot (geometry only, no state).

#include "types.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace rrr {

//! Marks a message template for the GUI's translation catalogue (lupdate reads it as
//! QT_TRANSLATE_NOOP); the core itself uses the English text as it is.
#define RRR_TRANSLATE_NOOP(context, text) text

//! Thrown when a robot description is invalid; `field()` names the offending field.
//!
//! The problem is an English template with %1, %2… filled from `args()`, so that a GUI can
//! show it in its own language (context "rrr::RobotError"); what() is the filled-in English
//! "field: problem", followed by " (in FILE)" when `file()` is set. `problem` must be a string
//! literal (it is kept as a pointer).
class RobotError : public std::invalid_argument {
public:
    RobotError(std::string field, const char* problem, std::vector<std::string> args = {}, std::string file = {})
        : std::invalid_argument(compose(field, problem, args, file)), m_field(std::move(field)),
          m_problem(problem), m_args(std::move(args)), m_file(std::move(file)) {}
    const std::string& field() const { return m_field; }
    //! The template, e.g. "must have %1 entries, has %2".
    const char* problem() const { return m_problem; }
    const std::vector<std::string>& args() const { return m_args; }
    //! The robot file the problem is in, or empty.
    const std::string& file() const { return m_file; }

    //! The template with %1… replaced by args[0]….
    static std::string fill(const char* problem, const std::vector<std::string>& args);

private:
    static std::string compose(const std::string& field, const char* problem, const std::vector<std::string>& args,
                               const std::string& file);
    std::string m_field;
    const char* m_problem;
    std::vector<std::string> m_args;
    std::string m_file;
};

//! A named point of the platform (a pen, a tool), in the platform frame relative to P:
//! at pose (x, y, φ) it is at P + R(φ)·offset (kinematics/tool_point.h).
struct ToolPoint {
    std::string name;
    Vec2 offset{0.0, 0.0};
};

//! Geometry of a 3-RRR robot.
//!
//! Chain i: ground joint A_i (`base[i]`, world frame) with a crank of length `crank[i]`,
//! a passive link of length `link[i]`, ending at platform joint B_i. `platform[i]` is b_i,
//! the position of B_i in the platform frame relative to P at φ = 0, so that
//! B_i = P + R(φ)·b_i.
class Robot {
public:
    //! Validates and builds a robot; throws RobotError naming the field that is wrong
    //! (including lengths or coordinates outside kMinLength…kMaxLength).
    Robot(std::string name, std::string units, std::array<Vec2, 3> base,
          std::array<double, 3> crank, std::array<double, 3> link,
          std::array<Vec2, 3> platform);

    //! The thesis's VB6 geometry (program units), the `thesis` preset.
    static Robot thesis();

    const std::string& name() const { return m_name; }
    const std::string& units() const { return m_units; }
    const Vec2& base(int i) const { return m_base[i]; }
    double crank(int i) const { return m_crank[i]; }
    double link(int i) const { return m_link[i]; }
    const Vec2& platform(int i) const { return m_platform[i]; }

    //! Characteristic length: the largest of base radius, platform radius and chain reach.
    //! Used to make tolerances and singularity measures unit-free.
    double size() const { return m_size; }

    //! World position of platform joint B_i for a pose.
    Vec2 platformJoint(const Pose& pose, int i) const;
    //! How far a world point is from the annulus chain i can reach: 0 when reachable
    //! (limits included, with a rounding slack of 1e-12·size), > 0 beyond crank + link,
    //! < 0 inside |crank − link|. In robot units.
    double reachExcess(int i, const Vec2& joint) const { return reachExcess(i, (joint - m_base[i]).norm()); }
    //! The same for a distance |B_i − A_i|.
    double reachExcess(int i, double distance) const {
        const double outer = m_crank[i] + m_link[i], inner = std::abs(m_crank[i] - m_link[i]);
        // Rounding can put a point that is exactly on a limit a few ulps outside it; such
        // points count as on the limit (a stretched or folded chain), nothing further does.
        const double slack = 1e-12 * m_size;
        if (distance > outer + slack) return distance - outer;
        if (distance < inner - slack) return distance - inner;
        return 0.0;
    }
    //! World position of the crank tip (elbow) of chain i for a crank angle [rad].
    Vec2 crankTip(int i, double theta) const;

    //! The per-chain numbers the solvers use, laid out for their vector code: entry i is
    //! chain i, entry 3 repeats chain 0 (a padding lane that is computed and ignored).
    //! Lengths are in units of size(), so that squares and products of them neither underflow
    //! nor overflow whatever the robot's units: the solvers that use the table work in those
    //! units and their angles do not depend on the scale.
    struct ChainTable {
        double baseX[4], baseY[4], platformX[4], platformY[4];
        double crank[4], link[4];
        double crankSqMinusLinkSq[4];  //!< crank² − link²
        double halfInvLink[4];         //!< 1 / (2·link)
        double invCrankLink[4];        //!< 1 / (crank·link)
    };
    //! Largest length or coordinate magnitude a robot may have, and the smallest crank or link
    //! length, in its own units: within these the solvers' squares and products of lengths
    //! stay normal doubles. Beyond, the robot is refused (rescale its units).
    static constexpr double kMaxLength = 1e100;
    static constexpr double kMinLength = 1e-100;
    const ChainTable& table() const { return m_table; }
    //! Extra named points of the platform (robot files' "tools"); P itself is not one.
    const std::vector<ToolPoint>& tools() const { return m_tools; }
    //! The tool point called `name`, or null.
    const ToolPoint* tool(const std::string& name) const;
    //! Replaces the tool points; throws RobotError naming "tools.NAME" for an empty,
    //! repeated or reserved ("P") name or a coordinate that is not finite or beyond 1e100.
    void setTools(std::vector<ToolPoint> tools);
    //! 1 / size().
    double invSize() const { return m_invSize; }

private:
    std::string m_name;
    std::string m_units;
    std::array<Vec2, 3> m_base;
    std::array<double, 3> m_crank;
    std::array<double, 3> m_link;
    std::array<Vec2, 3> m_platform;
    double m_size = 1.0;
    double m_invSize = 1.0;
    ChainTable m_table{};
    std::vector<ToolPoint> m_tools;
};

}  // namespace rrr
