// The camera written into setup files and camera files, read back; other sections kept.
#include "scene.h"

#include "vision/camera_file.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>

namespace rrr::vision {
namespace {

namespace fs = std::filesystem;

std::string readAll(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

void writeAll(const fs::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
}

CameraModel otherCamera() {
    CameraModel c;
    c.width = 1920;
    c.height = 1080;
    c.matrix << 1400.25, 0, 961.5, 0, 1399.75, 540.125, 0, 0, 1;
    c.distortion = {-0.2, 0.11, 0.0003, -0.0002, -0.03};
    return c;
}

class CameraFileTest : public ::testing::Test {
protected:
    void SetUp() override {
        m_dir = fs::temp_directory_path() / ("rrr_camera_file_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(m_dir);
        fs::create_directories(m_dir);
    }
    void TearDown() override { fs::remove_all(m_dir); }
    fs::path m_dir;
};

TEST_F(CameraFileTest, SetupKeepsItsMarkersAndOrder) {
    const fs::path path = m_dir / "setup.json";
    // Markers first, camera last, a dictionary: all kept where they were.
    const std::string text = R"({"base_markers": [{"id": 0, "center": [-250, -40], "size": 40},
 {"id": 1, "center": [250, -40], "size": 40}, {"id": 2, "center": [250, 400], "size": 40.5}],
 "platform_markers": [{"id": 10, "center": [-55, 0.1], "angle": 0, "size": 30, "height": 15}],
 "dictionary": "4X4_50",
 "camera": {"matrix": [[800, 0, 640], [0, 800, 360], [0, 0, 1]], "distortion": [0, 0, 0, 0, 0], "size": [1280, 720]}})";
    writeAll(path, text);
    const CameraSetup before = loadSetupFile(path.string());
    const CameraWrite w = writeCameraSection(path.string(), otherCamera());
    ASSERT_EQ(w.status, CameraWriteStatus::Written) << w.message;
    EXPECT_TRUE(w.isSetup);
    EXPECT_FALSE(w.created);
    const CameraSetup after = loadSetupFile(path.string());
    EXPECT_TRUE(sameCamera(after.camera, otherCamera()));
    ASSERT_EQ(after.baseMarkers.size(), 3u);
    EXPECT_EQ(after.baseMarkers[2].size, 40.5);
    EXPECT_EQ(after.platformMarkers[0].center.y(), before.platformMarkers[0].center.y());
    const auto doc = nlohmann::ordered_json::parse(readAll(path));
    std::vector<std::string> keys;
    for (auto it = doc.begin(); it != doc.end(); ++it) keys.push_back(it.key());
    EXPECT_EQ(keys, (std::vector<std::string>{"base_markers", "platform_markers", "dictionary", "camera"}));
    // No temporary file is left beside it.
    EXPECT_EQ(std::distance(fs::directory_iterator(m_dir), fs::directory_iterator()), 1);
}

TEST_F(CameraFileTest, NewFileIsACameraFile) {
    const fs::path path = m_dir / "new.json";
    const CameraWrite w = writeCameraSection(path.string(), otherCamera());
    ASSERT_EQ(w.status, CameraWriteStatus::Written) << w.message;
    EXPECT_TRUE(w.created);
    EXPECT_FALSE(w.isSetup);
    EXPECT_TRUE(sameCamera(loadCameraFile(path.string()), otherCamera()));
    // A camera file of the command line keeps its calibration report when updated.
    ASSERT_EQ(writeCameraFile(path.string(), testing::sceneCamera(), R"({"calibration": {"rms_px": 0.1}})").status,
              CameraWriteStatus::Written);
    ASSERT_EQ(writeCameraSection(path.string(), otherCamera()).status, CameraWriteStatus::Written);
    const auto doc = nlohmann::json::parse(readAll(path));
    EXPECT_EQ(doc.at("calibration").at("rms_px"), 0.1);
    EXPECT_TRUE(sameCamera(loadCameraFile(path.string()), otherCamera()));
}

TEST_F(CameraFileTest, BadFilesAreLeftAlone) {
    const fs::path path = m_dir / "bad.json";
    for (const std::string& bad : {std::string("{\"camera\": "), std::string("[1, 2]"), std::string(R"({"a": 1, "a": 2})")}) {
        writeAll(path, bad);
        const CameraWrite w = writeCameraSection(path.string(), otherCamera());
        EXPECT_EQ(w.status, CameraWriteStatus::CannotRead) << bad;
        EXPECT_NE(w.message.find("bad.json"), std::string::npos) << w.message;
        EXPECT_EQ(readAll(path), bad);
    }
    const CameraWrite dir = writeCameraSection(m_dir.string(), otherCamera());
    EXPECT_EQ(dir.status, CameraWriteStatus::CannotRead);
    EXPECT_NE(dir.message.find("is a directory"), std::string::npos) << dir.message;
    const CameraWrite nowhere = writeCameraSection((m_dir / "no" / "such.json").string(), otherCamera());
    EXPECT_EQ(nowhere.status, CameraWriteStatus::CannotWrite);
    EXPECT_NE(nowhere.message.find("cannot write"), std::string::npos) << nowhere.message;
}

TEST(CameraSection, TextKeepsOtherMembers) {
    const std::string out = withCameraSection(R"({"x": {"b": 2, "a": 1}, "camera": {"old": true}})", testing::sceneCamera());
    EXPECT_LT(out.find("\"x\""), out.find("\"camera\""));
    EXPECT_LT(out.find("\"b\""), out.find("\"a\""));
    EXPECT_TRUE(sameCamera(parseCameraSection(out), testing::sceneCamera()));
    EXPECT_EQ(out.find("old"), std::string::npos);
    EXPECT_TRUE(sameCamera(parseCameraSection(withCameraSection("  \n", testing::sceneCamera())), testing::sceneCamera()));
    CameraModel moved = testing::sceneCamera();
    moved.matrix(0, 2) += 1e-3;
    EXPECT_FALSE(sameCamera(moved, testing::sceneCamera()));
    moved = testing::sceneCamera();
    moved.distortion[4] += 1e-6;
    EXPECT_FALSE(sameCamera(moved, testing::sceneCamera()));
}

}  // namespace
}  // namespace rrr::vision
