// Camera setup files: round trip, and bad files rejected naming the field.
#include "scene.h"

#include "vision/camera_setup.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace rrr::vision {
namespace {

const char* kGood = R"({"camera": {"matrix": [[900, 0, 640], [0, 900, 360], [0, 0, 1]],
                                   "distortion": [-0.1, 0.02, 0, 0, 0], "size": [1280, 720]},
  "dictionary": "4X4_50",
  "base_markers": [{"id": 0, "center": [-250, -40], "size": 40}, {"id": 1, "center": [250, -40], "size": 40},
                   {"id": 2, "center": [250, 400], "size": 40}],
  "platform_markers": [{"id": 10, "center": [-55, 0], "angle": 90, "size": 30, "height": 15}]})";

std::string fieldOf(const std::string& text) {
    try {
        parseSetup(text);
    } catch (const SetupError& e) {
        return e.field();
    }
    return "(accepted)";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

TEST(SetupFile, ParsesAllFields) {
    const CameraSetup s = parseSetup(kGood);
    EXPECT_EQ(s.camera.width, 1280);
    EXPECT_EQ(s.camera.height, 720);
    EXPECT_DOUBLE_EQ(s.camera.matrix(0, 2), 640);
    EXPECT_DOUBLE_EQ(s.camera.distortion[0], -0.1);
    ASSERT_EQ(s.baseMarkers.size(), 3u);
    EXPECT_EQ(s.baseMarkers[2].id, 2);
    EXPECT_DOUBLE_EQ(s.baseMarkers[1].center.x(), 250);
    ASSERT_EQ(s.platformMarkers.size(), 1u);
    EXPECT_NEAR(s.platformMarkers[0].angle, kPi / 2, 1e-15);
    EXPECT_DOUBLE_EQ(s.platformMarkers[0].height, 15);
}

TEST(SetupFile, RoundTrip) {
    const CameraSetup a = testing::sceneSetup();
    const CameraSetup b = parseSetup(setupToJson(a));
    EXPECT_EQ(b.camera.matrix, a.camera.matrix);
    EXPECT_EQ(b.camera.distortion, a.camera.distortion);
    ASSERT_EQ(b.platformMarkers.size(), a.platformMarkers.size());
    for (std::size_t i = 0; i < a.platformMarkers.size(); ++i) {
        EXPECT_EQ(b.platformMarkers[i].id, a.platformMarkers[i].id);
        EXPECT_NEAR(b.platformMarkers[i].angle, a.platformMarkers[i].angle, 1e-15);
        EXPECT_EQ(b.platformMarkers[i].center, a.platformMarkers[i].center);
    }
    const CameraModel cam = parseCameraSection(cameraToJson(a.camera, R"({"rms_px": 0.2})"));
    EXPECT_EQ(cam.matrix, a.camera.matrix);
}

TEST(SetupFile, OptionalFieldsDefault) {
    const std::string text = replaced(replaced(kGood, R"("angle": 90, )", ""), R"(, "height": 15)", "");
    const CameraSetup s = parseSetup(replaced(text, R"("dictionary": "4X4_50",)", ""));
    EXPECT_EQ(s.platformMarkers[0].angle, 0.0);
    EXPECT_EQ(s.platformMarkers[0].height, 0.0);
}

TEST(SetupFile, BadFilesNameTheField) {
    EXPECT_EQ(fieldOf("{"), "file");
    EXPECT_EQ(fieldOf("[1, 2]"), "file");
    EXPECT_EQ(fieldOf(replaced(kGood, R"("camera": {"matrix")", R"("camera": {"matrx")")), "camera.matrx");
    EXPECT_EQ(fieldOf(replaced(kGood, "[[900, 0, 640]", "[[900, 0]")), "camera.matrix[0]");
    EXPECT_EQ(fieldOf(replaced(kGood, "[[900, 0, 640]", "[[-900, 0, 640]")), "camera.matrix[0][0]");
    EXPECT_EQ(fieldOf(replaced(kGood, "[0, 0, 1]]", "[0, 0, 2]]")), "camera.matrix[2][2]");
    EXPECT_EQ(fieldOf(replaced(kGood, "[-0.1, 0.02, 0, 0, 0]", "[-0.1, 0.02, 0, 0]")), "camera.distortion");
    EXPECT_EQ(fieldOf(replaced(kGood, "[-0.1, 0.02,", "[\"a\", 0.02,")), "camera.distortion[0]");
    EXPECT_EQ(fieldOf(replaced(kGood, "[1280, 720]", "[1280.5, 720]")), "camera.size[0]");
    EXPECT_EQ(fieldOf(replaced(kGood, "[1280, 720]", "[1280, 0]")), "camera.size[1]");
    EXPECT_EQ(fieldOf(replaced(kGood, "\"4X4_50\"", "\"5X5_100\"")), "dictionary");
    EXPECT_EQ(fieldOf(replaced(kGood, R"({"id": 2, "center": [250, 400], "size": 40})", R"({"id": 2, "center": [250, 400], "size": 0})")),
              "base_markers[2].size");
    EXPECT_EQ(fieldOf(replaced(kGood, R"({"id": 1, "center": [250, -40], "size": 40},)", "")), "base_markers");
    EXPECT_EQ(fieldOf(replaced(kGood, R"("id": 1,)", R"("id": 0,)")), "base_markers[1].id");
    EXPECT_EQ(fieldOf(replaced(kGood, R"("id": 10,)", R"("id": 50,)")), "platform_markers[0].id");
    EXPECT_EQ(fieldOf(replaced(kGood, R"("id": 10,)", R"("id": 2,)")), "platform_markers[0].id");
    EXPECT_EQ(fieldOf(replaced(kGood, R"("center": [-55, 0])", R"("center": [-55])")), "platform_markers[0].center");
    EXPECT_EQ(fieldOf(replaced(kGood, R"("height": 15)", R"("height": 15, "tilt": 3)")), "platform_markers[0].tilt");
    EXPECT_EQ(fieldOf(replaced(kGood, R"("height": 15)", R"("height": 1e300)")), "platform_markers[0].height");
    EXPECT_EQ(fieldOf(replaced(kGood, R"("size": [1280, 720]})", R"("size": [1280, 720], "size": [1, 1]})")), "size");
    EXPECT_EQ(fieldOf(replaced(kGood, R"({"id": 10, "center": [-55, 0], "angle": 90, "size": 30, "height": 15})", "")), "platform_markers");
    EXPECT_EQ(fieldOf(replaced(kGood, R"("dictionary")", R"("extra": 1, "dictionary")")), "extra");
    try {
        parseSetup(replaced(kGood, R"("id": 1,)", R"("id": 0,)"));
        FAIL() << "accepted";
    } catch (const SetupError& e) {
        EXPECT_STREQ(e.what(), "base_markers[1].id: marker 0 is used twice");
    }
}

TEST(SetupFile, FilesNotReadable) {
    const auto dir = std::filesystem::temp_directory_path() / "rrr_setup_test";
    std::filesystem::create_directories(dir);
    EXPECT_THROW(loadSetupFile(dir.string()), SetupError);
    EXPECT_THROW(loadSetupFile((dir / "absent.json").string()), SetupError);
    const auto bad = dir / "bad.json";
    std::ofstream(bad) << replaced(kGood, "[1280, 720]", "[1280]");
    try {
        loadSetupFile(bad.string());
        FAIL() << "accepted";
    } catch (const SetupError& e) {
        EXPECT_EQ(e.field(), "camera.size");
        EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
    }
    const auto good = dir / "good.json";
    std::ofstream(good) << kGood;
    EXPECT_EQ(loadSetupFile(good.string()).baseMarkers.size(), 3u);
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rrr::vision
