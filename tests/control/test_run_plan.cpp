// planRun(): a path's trajectory as the machine takes it, planned without any machine.
#include "control/machine_controller.h"
#include "timed_path.h"

#include "drive/motor_settings.h"
#include "io/robot_file.h"
#include "motion/gcode.h"
#include "motion/timing.h"
#include "motion/trajectory.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace rrr::drive;
using namespace rrr::control;

namespace {

// Near the thesis home pose: four source lines, the pen down for lines 3 and 4.
const char* kPath = "G0 X0 Y1000 A150\nM3\nG1 X40 F6000\nG1 Y1040\nM5\n";

MotorSet planMotors() {
    MotorSet motors;
    for (auto& m : motors) {
        m.maxSpeed_deg_s = 60;
        m.accel_deg_s2 = 600;
    }
    return motors;
}

struct Planned : rrr::test::TimedPath {
    MotorSet motors = planMotors();
    Planned() : TimedPath(kPath, planMotors()) {}
    //! The first sample's cranks [°] turned by `turns` whole turns each.
    CrankDegrees startTurned(int turns) const {
        CrankDegrees d;
        for (int i = 0; i < 3; ++i) d[i] = samples.front().angles.crank[i] * 180.0 / M_PI + 360.0 * turns;
        return d;
    }
};

}  // namespace

TEST(PlanRun, StartsAtTheGivenCranksAndNamesEverySegmentsLine) {
    Planned p;
    ASSERT_TRUE(p.path);
    ASSERT_GE(p.samples.size(), 2u);
    const CrankDegrees start = p.startTurned(0);
    const RunPlanning planning = planRun(*p.path, p.samples, start, p.motors, kRunSegment_s);
    ASSERT_TRUE(planning.plan) << planning.refusal->text.toStdString();
    const PlannedRun& plan = *planning.plan;
    ASSERT_GE(plan.run.segments(), 1);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(plan.run.knots.front().deg[i], start[i], 1e-9);
    EXPECT_EQ(plan.run.knots.front().steps, stepsFor(p.motors, start));
    EXPECT_EQ(plan.sampleSegment.size(), p.samples.size());
    ASSERT_EQ(plan.segmentLine.size(), p.path->segments().size());
    for (std::size_t k = 0; k < plan.segmentLine.size(); ++k) EXPECT_EQ(plan.segmentLine[k], p.path->segments()[k].sourceLine);
    for (std::size_t k = 1; k < plan.run.knots.size(); ++k) EXPECT_GT(plan.run.knots[k].t_s, plan.run.knots[k - 1].t_s);
}

TEST(PlanRun, AStartOnAnotherTurnShiftsTheRunsEndsByThatTurn) {
    Planned p;
    ASSERT_TRUE(p.path);
    MotorSet wide = p.motors;
    for (auto& m : wide) m.softLimits = false;
    const RunPlanning here = planRun(*p.path, p.samples, p.startTurned(0), wide, kRunSegment_s);
    const RunPlanning turned = planRun(*p.path, p.samples, p.startTurned(1), wide, kRunSegment_s);
    ASSERT_TRUE(here.plan && turned.plan);
    // The knots fall on whole steps, so the resampling may pick other knot times in
    // between; the two ends are the same cranks a turn apart (within a step's rounding).
    for (int i = 0; i < 3; ++i) {
        const double step_deg = 1.0 / wide[i].stepsPerDegree();
        EXPECT_NEAR(turned.plan->run.knots.front().deg[i] - here.plan->run.knots.front().deg[i], 360.0, step_deg);
        EXPECT_NEAR(turned.plan->run.knots.back().deg[i] - here.plan->run.knots.back().deg[i], 360.0, step_deg);
    }
    EXPECT_DOUBLE_EQ(turned.plan->run.knots.back().t_s, here.plan->run.knots.back().t_s);
}

TEST(PlanRun, RefusesWhatCannotBeRunSayingWhy) {
    Planned p;
    ASSERT_TRUE(p.path);
    const CrankDegrees start = p.startTurned(0);
    const auto refusal = [&](const std::vector<rrr::TrajectorySample>& samples, const MotorSet& motors, double segment_s) {
        const RunPlanning r = planRun(*p.path, samples, start, motors, segment_s);
        EXPECT_FALSE(r.plan);
        return r.refusal.value_or(Refusal{Refusal::Reason::BadRequest, QString()});
    };
    const std::vector<rrr::TrajectorySample> one(p.samples.begin(), p.samples.begin() + 1);
    EXPECT_TRUE(refusal(one, p.motors, kRunSegment_s).text.contains("fewer than two samples"));
    EXPECT_TRUE(refusal(p.samples, p.motors, 0.0).text.contains("segment length"));
    EXPECT_TRUE(refusal(p.samples, p.motors, 10.5).text.contains("segment length"));
    std::vector<rrr::TrajectorySample> unsolved = p.samples;
    unsolved[unsolved.size() / 2].status = rrr::Status::Unreachable;
    const Refusal u = refusal(unsolved, p.motors, kRunSegment_s);
    EXPECT_EQ(u.reason, Refusal::Reason::PathRefused);
    EXPECT_TRUE(u.text.contains("not solved at")) << u.text.toStdString();
    std::vector<rrr::TrajectorySample> still(p.samples.size(), p.samples.front());
    for (std::size_t k = 0; k < still.size(); ++k) still[k].t = 0.01 * static_cast<double>(k);
    EXPECT_TRUE(refusal(still, p.motors, kRunSegment_s).text.contains("moves no motor by a step"));
    MotorSet tight = p.motors;
    tight[0].minDeg = start[0] - 0.5;
    tight[0].maxDeg = start[0] + 0.5;
    const Refusal s = refusal(p.samples, tight, kRunSegment_s);
    EXPECT_EQ(s.reason, Refusal::Reason::SoftLimit);
    EXPECT_TRUE(s.text.contains("of the path: M1")) << s.text.toStdString();
}
