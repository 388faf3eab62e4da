// Path JSON read from text: good files and the messages for bad ones.

#include "io/path_file.h"

#include <gtest/gtest.h>

namespace rrr {
namespace {

PathFileOptions options() {
    PathFileOptions o;
    o.lengthScale = 1000.0;
    return o;
}

TEST(PathJson, ALineAndAnArcJoin) {
    const PathResult r = parsePathJson(R"({"mode": "+-+", "segments": [
        {"line": {"from": [0, 500, 0], "to": [100, 500, 10]}},
        {"arc": {"center": [100, 600], "radius": 100, "start": -90, "sweep": 90, "phi": [10, 20]}}]})",
                                       options());
    ASSERT_TRUE(r.path) << r.error.text();
    ASSERT_EQ(r.path->segments().size(), 2u);
    EXPECT_EQ(r.path->mode().toString(), "+-+");
    EXPECT_NEAR(r.path->endPose().x, 200.0, 1e-9);
    EXPECT_NEAR(r.path->endPose().y, 600.0, 1e-9);
}

TEST(PathJson, TextThatIsNotJsonNamesItsLineAndColumn) {
    const PathResult r = parsePathJson("{\"segments\": [\n  {\"line\": }]}", options());
    ASSERT_FALSE(r.path);
    EXPECT_EQ(r.error.line, 2);
    EXPECT_GT(r.error.column, 1);
    EXPECT_EQ(r.error.message, "not valid JSON");
}

// Found by fuzz_paths: a number beyond a double made the JSON parser throw out_of_range, which
// escaped the reader (only parse errors were caught) and ended the program.
TEST(PathJson, ANumberBeyondADoubleIsAnErrorNotACrash) {
    const PathResult r = parsePathJson(R"({"segments": [{"line": {"to": [4E400000, 0, 0]}}]})", options());
    ASSERT_FALSE(r.path);
    EXPECT_NE(r.error.message.find("not valid JSON (number overflow"), std::string::npos) << r.error.message;
}

}  // namespace
}  // namespace rrr
