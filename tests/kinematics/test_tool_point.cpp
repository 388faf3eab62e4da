// Tool points: the pose transform, robots moved to a tool, round trips through the solvers
// and tool points in robot files.
#include "kinematics/forward.h"
#include "kinematics/inverse.h"
#include "kinematics/tool_point.h"

#include "io/robot_file.h"

#include "random_robots.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace rrr;

TEST(ToolPoint, PoseTransformRoundTrips) {
    const Vec2 t(30.0, -12.5);
    const Pose p{10.0, 20.0, degToRad(90.0)};
    const Pose tool = toolPose(p, t);
    // At 90° the platform's x axis points along world +y.
    EXPECT_NEAR(tool.x, 10.0 + 12.5, 1e-12);
    EXPECT_NEAR(tool.y, 20.0 + 30.0, 1e-12);
    EXPECT_DOUBLE_EQ(tool.phi, p.phi);
    const Pose back = platformPose(tool, t);
    EXPECT_NEAR(back.x, p.x, 1e-12);
    EXPECT_NEAR(back.y, p.y, 1e-12);
}

TEST(ToolPoint, RobotAtToolSolvesTheSameCranksAsItsTool) {
    // Seeded random robots and tools: IK of the robot moved to the tool at the tool's pose
    // gives the original robot's cranks at P's pose (in every working mode), and FK of those
    // cranks on the moved robot has an assembly mode at the tool's pose.
    rrr::test::RandomRobots random(13);
    int solved = 0;
    for (int k = 0; k < 100; ++k) {
        auto [robot, p] = k % 4 == 0 ? std::pair<Robot, Pose>{Robot::thesis(), Pose{0.0, 1000.0, degToRad(150.0)}}
                                     : random.robotAndPose();
        const Vec2 t(random.uniform(-0.3, 0.3) * robot.size(), random.uniform(-0.3, 0.3) * robot.size());
        robot.setTools({{"pen", t}});
        const Robot atPen = robotAtTool(robot, "pen");
        ASSERT_EQ(atPen.tools().size(), 1u);
        EXPECT_LT(atPen.tool("pen")->offset.norm(), 1e-9 * robot.size());
        const Pose pen = toolPose(p, t);
        const IkResult a = solveInverse(robot, p);
        const IkResult b = solveInverse(atPen, pen);
        ASSERT_EQ(a.solutions.size(), b.solutions.size()) << k;
        for (int m = 0; m < static_cast<int>(a.solutions.size()); ++m) {
            EXPECT_EQ(a.solutions[m].mode, b.solutions[m].mode);
            for (int i = 0; i < 3; ++i)
                EXPECT_NEAR(wrapPi(a.solutions[m].angles.crank[i] - b.solutions[m].angles.crank[i]), 0.0, 1e-9) << k;
            if (a.solutions[m].measure.typeII < 0.05) continue;
            const FkResult fk = solveForward(atPen, Cranks{b.solutions[m].angles.crank});
            double best = 1e300;
            for (const FkSolution& s : fk.solutions)
                best = std::min(best, std::hypot(s.pose.x - pen.x, s.pose.y - pen.y) / robot.size() +
                                          std::abs(wrapPi(s.pose.phi - pen.phi)));
            EXPECT_LT(best, 1e-7) << k;
            ++solved;
        }
    }
    EXPECT_GT(solved, 50);
}

TEST(ToolPoint, UnknownToolsAndBadNamesAreRefused) {
    Robot r = Robot::thesis();
    EXPECT_DOUBLE_EQ(robotAtTool(r, "P").platform(0).x(), r.platform(0).x());  // P is always there
    try {
        (void)robotAtTool(r, "pen");
        ADD_FAILURE() << "accepted an unknown tool";
    } catch (const RobotError& e) {
        EXPECT_EQ(e.field(), "tool");
        EXPECT_NE(std::string(e.what()).find("'pen'"), std::string::npos) << e.what();
    }
    EXPECT_THROW(r.setTools({{"", Vec2(0, 0)}}), RobotError);
    EXPECT_THROW(r.setTools({{"P", Vec2(0, 0)}}), RobotError);
    EXPECT_THROW(r.setTools({{"a", Vec2(0, 0)}, {"a", Vec2(1, 0)}}), RobotError);
    EXPECT_THROW(r.setTools({{"a", Vec2(std::nan(""), 0)}}), RobotError);
}

TEST(ToolPoint, RobotFilesCarryTools) {
    const std::string text = R"({"base": [[0, 0], [800, 1385.6406460551018], [-800, 1385.6406460551018]],
      "crank": [800, 800, 800], "link": [800, 800, 800],
      "platform": [[-400, 0], [292.82032302755092, -400], [292.82032302755092, 400]],
      "tools": {"pen": [61.880215351700606, 0], "knife": [0, 10]}})";
    const Robot r = parseRobot(text);
    ASSERT_EQ(r.tools().size(), 2u);
    ASSERT_TRUE(r.tool("pen"));
    EXPECT_DOUBLE_EQ(r.tool("pen")->offset.x(), 61.880215351700606);
    EXPECT_DOUBLE_EQ(r.tool("knife")->offset.y(), 10.0);
    const Robot back = parseRobot(robotToJson(r));
    ASSERT_EQ(back.tools().size(), 2u);
    EXPECT_DOUBLE_EQ(back.tool("pen")->offset.x(), 61.880215351700606);
    auto field = [&](const std::string& tools) {
        std::string t = text;
        t.replace(t.find(R"({"pen")"), std::string(R"({"pen": [61.880215351700606, 0], "knife": [0, 10]})").size(), tools);
        try {
            parseRobot(t);
        } catch (const RobotError& e) {
            return e.field();
        }
        return std::string("accepted");
    };
    EXPECT_EQ(field(R"({"pen": [1]})"), "tools.pen");
    EXPECT_EQ(field(R"({"pen": [1, "x"]})"), "tools.pen[1]");
    EXPECT_EQ(field(R"([1, 2])"), "tools");
    EXPECT_EQ(field(R"({"P": [1, 2]})"), "tools.P");
    EXPECT_EQ(field(R"({"pen": [1, 2], "pen": [3, 4]})"), "pen");
}
