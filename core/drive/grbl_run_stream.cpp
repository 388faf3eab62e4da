// Moves, jogs and runs as G-code lines: the words, feeds and dwells, and a run streamed line by line and tracked knot by knot.
#include "drive/grbl_machine.h"
#include "drive/grbl_machine_detail.h"

#include <algorithm>
#include <cmath>

namespace rrr::drive {

using namespace grbl_detail;

QByteArray GrblMachine::axisWords(const std::array<double, 3>& deg) const {
    static const char names[3] = {'X', 'Y', 'Z'};
    QByteArray words;
    for (int i = 0; i < 3; ++i) words += ' ' + QByteArray(1, names[i]) + grbl::number(deg[i], 4);
    return words;
}

double GrblMachine::feedFor(const Steps& target, double speed_deg_s) const {
    // GRBL's F is the speed along the XYZ vector [deg/min]; the request is the lead motor's.
    double len2 = 0.0;
    double lead = 0.0;
    for (int i = 0; i < 3; ++i) {
        const double d = static_cast<double>(target[i] - position()[i]) / motors()[i].stepsPerDegree();
        len2 += d * d;
        lead = std::max(lead, std::abs(d));
    }
    if (lead <= 0.0) return speed_deg_s * 60.0;
    return speed_deg_s * 60.0 * std::sqrt(len2) / lead;
}

void GrblMachine::beginMotion(const Steps& target, double speed_deg_s) {
    m_motion = Motion::Sent;
    m_lastProgress.start();
    // A step takes 1/(steps/s) seconds at the lead speed; three of them, plus the ramp.
    double slowest_ms = 0.0;
    for (int i = 0; i < 3; ++i) {
        const double v = std::min(speed_deg_s, motors()[i].maxSpeed_deg_s);
        if (target[i] != position()[i])
            slowest_ms = std::max(slowest_ms, 3000.0 / (v * motors()[i].stepsPerDegree()) + 1000.0 * v / motors()[i].accel_deg_s2);
    }
    m_stallLimit_ms = static_cast<int>(std::min(600000.0, std::max<double>(m_options.stallTimeout_ms, slowest_ms)));
}

QByteArray GrblMachine::dwellLine(double seconds) { return "G4 P" + grbl::number(seconds, 3); }

QByteArray GrblMachine::settleLine() const {
    const double s = std::clamp(m_options.penSettle_s, 0.0, kMaxPenSettle_s);
    if (!(s > 0.0)) return {};
    return dwellLine(s);
}

Refused GrblMachine::startMove(const Steps& target, double speed_deg_s, PenTravel pen) {
    if (m_linkPhase != LinkPhase::Up) return Refusal{Refusal::Reason::NotConnected, tr("the controller is not ready")};
    if (auto why = queueMove(target, speed_deg_s, pen)) return Refusal{Refusal::Reason::Controller, *why};
    return std::nullopt;
}

Refused GrblMachine::startJog(const Steps& target, double speed_deg_s, bool continuous) {
    if (m_linkPhase != LinkPhase::Up) return Refusal{Refusal::Reason::NotConnected, tr("the controller is not ready")};
    if (auto why = queueJog(target, speed_deg_s, continuous)) return Refusal{Refusal::Reason::Controller, *why};
    return std::nullopt;
}

Refused GrblMachine::startRun(const CrankRun& run) {
    if (m_linkPhase != LinkPhase::Up) return Refusal{Refusal::Reason::NotConnected, tr("the controller is not ready")};
    if (auto why = queueRun(run)) return Refusal{Refusal::Reason::Controller, *why};
    return std::nullopt;
}

std::optional<QString> GrblMachine::queueMove(const Steps& target, double speed_deg_s, PenTravel pen) {
    std::array<double, 3> deg{};
    for (int i = 0; i < 3; ++i) deg[i] = motors()[i].grblUnitsOf(target[i]);
    const QByteArray line = "G90 G1" + axisWords(deg) + " F" + grbl::number(feedFor(target, speed_deg_s), 3);
    m_kind = Kind::Move;
    if (pen == PenTravel::Up) {
        // M5 waits for the planner like every spindle command; the move is held back until
        // GRBL has taken it (and the dwell), so a refused M5 moves nothing.
        if (auto why = queue("M5", Tag::PenUp)) return why;
        const QByteArray settle = settleLine();
        if (!settle.isEmpty()) {
            if (auto why = queue(settle, Tag::PenSettle)) {
                m_link.dropQueued([](const GrblLink::Line& l) { return l.tag == static_cast<int>(Tag::PenUp); });
                return why;
            }
        }
        beginMotion(target, speed_deg_s);
        m_motion = Motion::PenLift;
        m_heldMove = line;
        return std::nullopt;
    }
    beginMotion(target, speed_deg_s);
    return sendMove(line);
}

std::optional<QString> GrblMachine::sendMove(const QByteArray& line) {
    if (auto why = queue(line, Tag::Move)) {
        m_motion = Motion::None;
        return why;
    }
    if (auto why = queue("G4 P0", Tag::MoveSync)) {
        // Cannot happen for a five-character line on an open port; never leave G1 alone.
        m_link.dropQueued([](const GrblLink::Line& l) { return l.tag == static_cast<int>(Tag::Move); });
        writeRealtime(grbl::kFeedHold);
        m_motion = Motion::None;
        return why;
    }
    return std::nullopt;
}

std::optional<QString> GrblMachine::queueJog(const Steps& target, double speed_deg_s, bool continuous) {
    std::array<double, 3> deg{};
    QByteArray mode;
    if (continuous) {
        // A held key: relative jog as far as the limit; release sends the jog cancel.
        mode = "G91";
        for (int i = 0; i < 3; ++i) deg[i] = motors()[i].grblUnitsOf(target[i]) - motors()[i].grblUnitsOf(position()[i]);
    } else {
        // Step jogs name the absolute target, so that thousands of them cannot drift.
        mode = "G90";
        for (int i = 0; i < 3; ++i) deg[i] = motors()[i].grblUnitsOf(target[i]);
    }
    const QByteArray line = "$J=" + mode + axisWords(deg) + " F" + grbl::number(feedFor(target, speed_deg_s), 3);
    if (auto why = queue(line, Tag::Jog)) return why;
    m_kind = continuous ? Kind::HeldJog : Kind::StepJog;
    beginMotion(target, speed_deg_s);
    return std::nullopt;
}

std::optional<QString> GrblMachine::queueRun(const CrankRun& run) {
    // Every line is checked before any goes out: a run is sent whole or not at all.
    std::vector<std::pair<QByteArray, Tag>> lines;
    std::vector<std::pair<bool, int>> pens;
    lines.reserve(run.knots.size() + 1);
    lines.emplace_back("G90", Tag::RunLine);
    // The pen (the spindle enable) before each segment that needs it changed, and up at the
    // end; M3 and M5 wait for the planner to run empty, so the pen moves at rest, and the
    // dwell behind each holds the motion until it has settled.
    const QByteArray settle = settleLine();
    auto pen = [&](bool down, int knot) {
        lines.emplace_back(down ? "M3" : "M5", Tag::RunPen);
        pens.emplace_back(down, knot);
        if (!settle.isEmpty()) lines.emplace_back(settle, Tag::RunDwell);
    };
    double longest_s = 0.0;
    for (int k = 1; k <= run.segments(); ++k) {
        const RunKnot& a = run.knots[k - 1];
        const RunKnot& b = run.knots[k];
        if (run.pen && (k == 1 || b.penDown != a.penDown)) pen(b.penDown, k - 1);
        const double dt = b.t_s - a.t_s;
        longest_s = std::max(longest_s, dt);
        if (b.dwell) {
            // The path's dwell: GRBL's P is in seconds, and it waits for the planner to run
            // empty first (the motors are at rest there anyway). Answered once it is over.
            lines.emplace_back(dwellLine(dt), Tag::RunLine);
            continue;
        }
        double len2 = 0.0;
        QByteArray words = "G1";
        static const char names[3] = {'X', 'Y', 'Z'};
        for (int i = 0; i < 3; ++i) {
            const double u = motors()[i].grblUnitsOf(b.steps[i]);
            const double d = u - motors()[i].grblUnitsOf(a.steps[i]);
            len2 += d * d;
            words += names[i] + grbl::number(u, 4);
        }
        // GRBL times a block by its step-rounded length at F: the segment takes dt.
        const double feed = std::max(grbl::kMinFeed, std::sqrt(len2) / dt * 60.0);
        words += 'F' + grbl::number(feed, 3);
        if (words.size() + 1 > 80) return tr("run segment %1 does not fit a GRBL line: %2").arg(k).arg(QString::fromLatin1(words));
        lines.emplace_back(words, Tag::RunLine);
    }
    if (run.pen) pen(false, run.segments());
    for (const auto& [l, tag] : lines) {
        if (auto why = queue(l, tag)) {
            m_link.dropQueued([](const GrblLink::Line& q) { return isRunTag(q.tag); });
            return why;
        }
    }
    if (auto why = queue("G4 P0", Tag::MoveSync)) {
        m_link.dropQueued([](const GrblLink::Line& q) { return isRunTag(q.tag); });
        writeRealtime(grbl::kFeedHold);
        return why;
    }
    m_kind = Kind::Run;
    m_runAcked = 0;
    m_penLines = std::move(pens);
    m_penAcked = 0;
    m_runEnd.reset();
    m_motion = Motion::Sent;
    m_lastProgress.start();
    // A segment moves at least one step: no progress for three segment times is a stall.
    m_stallLimit_ms = static_cast<int>(std::min(600000.0, std::max<double>(m_options.stallTimeout_ms, 3000.0 * longest_s)));
    return std::nullopt;
}

QString GrblMachine::runLineText(int knot) const {
    if (knot <= 0 || knot > run().segments()) return QStringLiteral("G90");
    if (run().knots[knot].dwell) return QString::fromLatin1(dwellLine(run().knots[knot].t_s - run().knots[knot - 1].t_s));
    QString t;
    for (int i = 0; i < 3; ++i)
        t += QStringLiteral("%1%2").arg(QChar("XYZ"[i])).arg(motors()[i].grblUnitsOf(run().knots[knot].steps[i]), 0, 'f', 4);
    return QStringLiteral("G1") + t;
}

void GrblMachine::trackRun(const Steps& steps) {
    // The knot nearest the reported position among those GRBL has taken and not yet
    // passed by our count: progress between reports is not known more finely.
    const auto& knots = run().knots;
    const int last = std::min<int>(m_runAcked, run().segments());
    int best = runReached();
    std::int64_t bestDist = -1;
    for (int k = runReached(); k <= last; ++k) {
        std::int64_t d = 0;
        for (int i = 0; i < 3; ++i) d += std::llabs(knots[k].steps[i] - steps[i]);
        if (bestDist < 0 || d < bestDist) bestDist = d, best = k;
    }
    reachKnot(best);
}

}  // namespace rrr::drive
