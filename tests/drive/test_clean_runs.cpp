// Runs that draw cleanly: the G1 lines a path run streams to GRBL step each motor back only
// where its crank turns back, and their feeds follow the cranks' speed instead of jumping
// with the rounding of one-step lines. Measured on the emulator, on a start from rest and on
// a circle, at the prototype's limits (30 °/s, 90 °/s², 2.42 steps/°).
#include "controller_bench.h"

#include "drive/path_limits.h"

#include "io/robot_file.h"
#include "motion/gcode.h"
#include "motion/step_knots.h"
#include "motion/timing.h"
#include "motion/trajectory.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <cmath>
#include <iostream>
#include <string>

using namespace rrr::drive;
using namespace rrr::control;
using rrr::test::GrblEmulator;

namespace {

// A line from rest near the thesis home pose along which crank 3 barely turns (it starts
// next to a rounding boundary: plain rounding stepped it forward, back and forward again), and
// a circle of radius 150 through the same point.
const char* kSlowStart = "G0 X0 Y1000 A150\nG1 X10.47 Y700.183 F6000\n";
const char* kCircle = "G0 X0 Y1000 A150\nG2 X0 Y1000 I0 J150 F6000\n";

//! What the run streamed: each run line's motor steps and feed [°/min].
struct Stream {
    std::vector<Steps> steps;
    std::vector<double> feeds;
    std::vector<std::string> lines;
};

double word(const std::string& line, char letter) {
    const auto at = line.find(letter);
    if (at == std::string::npos) return NAN;
    double v = NAN;
    const char* begin = line.data() + at + 1;
    std::from_chars(begin, line.data() + line.size(), v);
    return v;
}

//! The run's own lines ("G1X…Y…Z…F…", no spaces; the approach writes "G90 G1 X…"), in order.
Stream streamed(const std::vector<std::string>& lines, const MotorSet& motors) {
    Stream s;
    for (const std::string& l : lines) {
        if (l.rfind("G1X", 0) != 0) continue;
        Steps st{};
        for (int i = 0; i < 3; ++i) st[i] = motors[i].stepsForGrblUnits(word(l, "XYZ"[i]));
        s.steps.push_back(st);
        s.feeds.push_back(word(l, 'F'));
        s.lines.push_back(l);
    }
    return s;
}

//! Direction changes of motor i along the stream (no-move lines skipped), from `from` on.
int streamReversals(const Steps& from, const Stream& s, int i) {
    int changes = 0, dir = 0;
    std::int64_t at = from[i];
    for (const Steps& st : s.steps) {
        const std::int64_t d = st[i] - at;
        at = st[i];
        if (d == 0) continue;
        const int now = d > 0 ? 1 : -1;
        if (dir != 0 && now != dir) ++changes;
        dir = now;
    }
    return changes;
}

//! Where crank i turns back by more than half a step against its last extreme, along the
//! samples: the reversals a clean run may make.
int crankTurns(const std::vector<rrr::TrajectorySample>& samples, const MotorSettings& m, int i) {
    int turns = 0, dir = 0;
    double hi = NAN, lo = NAN;
    for (const rrr::TrajectorySample& smp : samples) {
        const double v = rrr::radToDeg(smp.angles.crank[i]) * m.stepsPerDegree();
        if (std::isnan(hi)) hi = lo = v;
        hi = std::max(hi, v);
        lo = std::min(lo, v);
        if (dir >= 0 && hi - v > rrr::kReversal_steps) {
            turns += dir > 0;
            dir = -1;
            hi = lo = v;
        } else if (dir <= 0 && v - lo > rrr::kReversal_steps) {
            turns += dir < 0;
            dir = 1;
            hi = lo = v;
        }
    }
    return turns;
}

//! The largest ratio of the feeds of neighbouring lines.
double worstFeedRatio(const Stream& s) {
    double worst = 1.0;
    for (std::size_t k = 1; k < s.feeds.size(); ++k)
        worst = std::max(worst, std::max(s.feeds[k] / s.feeds[k - 1], s.feeds[k - 1] / s.feeds[k]));
    return worst;
}

//! A path on the thesis robot timed within the prototype's limits, run on the emulator from
//! its first cranks (zeroed there: no move to the start).
struct EmulatorFirst {
    GrblEmulator emu{rrr::test::bootedGrbl()};  // outlives the machine that talks to it
};
struct CleanBench : EmulatorFirst, rrr::test::ControllerBench {
    rrr::Robot robot = rrr::presetRobot("thesis");
    std::optional<rrr::Path> path;
    std::vector<rrr::TrajectorySample> samples;
    std::vector<MotionOutcome> ends;
    explicit CleanBench(const char* gcode) : ControllerBench(30, 90) {
        QObject::connect(&controller, &MachineController::runFinished, [this](const MotionOutcome& o, const RunProgress&) { ends.push_back(o); });
        const rrr::PathResult parsed = rrr::parseGcode(gcode, rrr::WorkingMode{}, robot.size());
        EXPECT_TRUE(parsed.path) << parsed.error.text();
        if (!parsed.path) return;
        path = *parsed.path;
        const rrr::CrankRateLimits limits = rateLimitsOf(session.motors());
        rrr::Timing timing = rrr::timeOptimal(robot, *path, limits);
        EXPECT_EQ(timing.status, rrr::TimingStatus::Ok);
        samples = rrr::sampleWithinLimits(robot, *path, timing, limits).samples;
    }
    CrankDegrees firstCranks() const {
        CrankDegrees d{};
        for (int i = 0; i < 3; ++i) d[i] = rrr::radToDeg(samples.front().angles.crank[i]);
        return d;
    }
    //! Streams the run; the lines it sent, once it ended well, reported under `name`.
    std::optional<Stream> run(const char* name) {
        if (samples.size() < 100 || !connectGrbl(emu) || !zero(firstCranks())) return std::nullopt;
        start = machine()->position();
        if (auto why = controller.runPath(robot, *path, samples)) {
            ADD_FAILURE() << why->text.toStdString();
            return std::nullopt;
        }
        if (!QTest::qWaitFor([&] { return !ends.empty(); }, 30000) || !ends[0].done()) {
            ADD_FAILURE() << (ends.empty() ? std::string("the run did not end") : ends[0].detail.toStdString());
            return std::nullopt;
        }
        Stream s = streamed(emu.lines(), session.motors());
        report(name, s);
        return s;
    }
    Steps start{};
    static void report(const char* name, const Stream& s);
};

// A start from rest doubles its speed between equal step counts (√2 + 1 under constant
// acceleration): neighbouring feeds further apart than that were the rounding's.
constexpr double kNeighbourFeeds = 2.5;

void CleanBench::report(const char* name, const Stream& s) {
    std::cout << "  " << name << ": " << s.lines.size() << " lines, largest neighbour feed ratio " << worstFeedRatio(s) << "\n";
    if (std::getenv("RRR_PRINT_LINES"))
        for (const std::string& l : s.lines) std::cout << "    " << l << "\n";
    ::testing::Test::RecordProperty(std::string(name) + "_lines", static_cast<int>(s.lines.size()));
    ::testing::Test::RecordProperty(std::string(name) + "_feed_ratio", std::to_string(worstFeedRatio(s)));
}

}  // namespace

TEST(GrblRun, AStartFromRestStreamsNoReversalTheCranksDoNotMake) {
    CleanBench b(kSlowStart);
    const auto s = b.run("slow_start");
    ASSERT_TRUE(s);
    for (int i = 0; i < 3; ++i) {
        const int turns = crankTurns(b.samples, b.session.motors()[i], i);
        EXPECT_LE(streamReversals(b.start, *s, i), turns) << "M" << i + 1 << " turns back " << turns << " times";
    }
    // The run ends on the path's last steps; every line moves.
    EXPECT_EQ(s->steps.back(), b.machine()->position());
    for (std::size_t k = 1; k < s->steps.size(); ++k) EXPECT_NE(s->steps[k], s->steps[k - 1]) << s->lines[k];
    // One-step lines with several times the feed of their neighbours were the defect.
    EXPECT_LT(worstFeedRatio(*s), kNeighbourFeeds);
    EXPECT_EQ(b.emu.plannerStarvations(), 0);
}

TEST(GrblRun, ACircleStreamsEachCrankReversalOnceAndNoOther) {
    CleanBench b(kCircle);
    const auto s = b.run("circle");
    ASSERT_TRUE(s);
    int total = 0;
    for (int i = 0; i < 3; ++i) {
        const int turns = crankTurns(b.samples, b.session.motors()[i], i);
        const int back = streamReversals(b.start, *s, i);
        total += turns;
        // Each real turn is in the stream, and nothing else.
        EXPECT_EQ(back, turns) << "M" << i + 1;
    }
    EXPECT_GE(total, 2) << "a circle turns its cranks back";
    EXPECT_EQ(s->steps.back(), b.machine()->position());
    EXPECT_LT(worstFeedRatio(*s), kNeighbourFeeds);
}

TEST(GrblRun, APathDwellIsSentAsG4InSecondsWhereThePathWaits) {
    // Drawing, a 0.4 s dwell at the corner (S: seconds), drawing on.
    CleanBench b("G0 X0 Y1000 A150\nM3\nG1 X150 F6000\nG4 S0.4\nG1 Y1150\nM5\n");
    const auto s = b.run("dwell");
    ASSERT_TRUE(s);
    const std::vector<std::string> lines = b.emu.lines();
    // GRBL reads P in seconds: one G4 of the path's 0.4 s (within a sample), besides the pen's
    // 0.15 s settle dwells after M3 and M5.
    std::vector<std::size_t> at;
    for (std::size_t k = 0; k < lines.size(); ++k)
        if (lines[k].rfind("G4 P", 0) == 0 && std::abs(word(lines[k], 'P') - 0.4) <= 0.0011) at.push_back(k);
    ASSERT_EQ(at.size(), 1u);
    const auto dwells = b.emu.dwells();
    EXPECT_EQ(std::count_if(dwells.begin(), dwells.end(), [](double d) { return std::abs(d - 0.4) <= 0.0011; }), 1);
    EXPECT_EQ(std::count(dwells.begin(), dwells.end(), 0.15), 2);
    // It comes after the run's lines up to the corner and before those after it: the G1
    // before it ends on the corner's steps, where the path waits.
    const auto corner = std::find_if(b.samples.begin(), b.samples.end(), [](const rrr::TrajectorySample& smp) { return smp.dwell; });
    ASSERT_NE(corner, b.samples.end());
    Steps cornerSteps{};
    for (int i = 0; i < 3; ++i) cornerSteps[i] = b.session.motors()[i].stepsForDegrees(rrr::radToDeg(corner->angles.crank[i]));
    ASSERT_GT(at[0], 0u);
    ASSERT_EQ(lines[at[0] - 1].rfind("G1X", 0), 0u) << lines[at[0] - 1];
    const Stream before = streamed({lines[at[0] - 1]}, b.session.motors());
    EXPECT_EQ(before.steps[0], cornerSteps);
    ASSERT_LT(at[0] + 1, lines.size());
    EXPECT_EQ(lines[at[0] + 1].rfind("G1X", 0), 0u) << lines[at[0] + 1];
    EXPECT_EQ(s->steps.back(), b.machine()->position());
}
