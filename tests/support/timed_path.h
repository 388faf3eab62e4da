#pragma once
//! A path from G-code as a run takes it: parsed for the thesis robot, timed optimally within
//! the motors' limits (drive::rateLimitsOf, as the studio and `rrr run` time it) and sampled.
//! Header only, for the drive and control tests.

#include "drive/motor_settings.h"
#include "drive/path_limits.h"
#include "io/robot_file.h"
#include "motion/gcode.h"
#include "motion/timing.h"
#include "motion/trajectory.h"

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

namespace rrr::test {

struct TimedPath {
    Robot robot = presetRobot("thesis");
    std::optional<Path> path;
    std::vector<TrajectorySample> samples;
    TimedPath(const std::string& gcode, const drive::MotorSet& motors) {
        const PathResult parsed = parseGcode(gcode, WorkingMode{}, robot.size());
        EXPECT_TRUE(parsed.path) << parsed.error.text();
        if (!parsed.path) return;
        path = *parsed.path;
        const CrankRateLimits limits = drive::rateLimitsOf(motors);
        Timing timing = timeOptimal(robot, *path, limits);
        EXPECT_EQ(timing.status, TimingStatus::Ok);
        samples = sampleWithinLimits(robot, *path, timing, limits).samples;
    }
};

}  // namespace rrr::test
