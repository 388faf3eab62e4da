// The ink: pen-down stretches of a sampled path or of reported positions, and its SVG.
#include "motion/gcode.h"
#include "motion/ink.h"

#include <gtest/gtest.h>

#include <regex>

using namespace rrr;

TEST(Ink, OnlyPenDownStretchesAreInk) {
    InkRecorder ink;
    ink.add({0, 0}, false);
    ink.add({1, 0}, true);
    ink.add({2, 0}, true);
    ink.add({2.05, 0}, true, 0.1);  // closer than minStep: skipped
    ink.add({3, 0}, false);
    ink.add({4, 0}, true);
    ASSERT_EQ(ink.strokes().size(), 2u);
    EXPECT_EQ(ink.strokes()[0].points.size(), 2u);
    EXPECT_DOUBLE_EQ(ink.strokes()[0].points[1].x(), 2.0);
    EXPECT_EQ(ink.strokes()[1].points.size(), 1u);

    std::vector<TrajectorySample> samples(6);
    for (int k = 0; k < 6; ++k) {
        samples[k].t = k * 0.1;
        samples[k].pose = Pose{double(k), 0.0, 0.0};
        samples[k].penDown = k >= 2 && k != 4;
    }
    const auto strokes = inkOf(samples);
    ASSERT_EQ(strokes.size(), 2u);
    EXPECT_EQ(strokes[0].points.size(), 2u);  // samples 2, 3
    EXPECT_EQ(inkOf(samples, 0.25).size(), 1u);
    EXPECT_EQ(inkOf(samples, 0.25)[0].points.size(), 1u);
}

TEST(Ink, SvgIsAtTrueScale) {
    InkRecorder ink;
    ink.add({10, 20}, true);
    ink.add({110, 20}, true);
    ink.add({110, 70}, true);
    const std::string svg = inkSvg(ink.strokes(), "mm", 0.5);
    // 100 × 50 mm of drawing plus a margin of two stroke widths on each side.
    EXPECT_NE(svg.find("width=\"102mm\""), std::string::npos) << svg;
    EXPECT_NE(svg.find("height=\"52mm\""), std::string::npos) << svg;
    EXPECT_NE(svg.find("viewBox=\"0 0 102 52\""), std::string::npos) << svg;
    // World y up: the first point (lowest) is at the bottom of the page.
    EXPECT_NE(svg.find("points=\"1,51 101,51 101,1\""), std::string::npos) << svg;
    EXPECT_EQ(inkSvg(ink.strokes(), "program units").find("mm"), std::string::npos);
}
