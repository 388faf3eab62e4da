// Marker sheets and ChArUco boards: what is printed is what the detector finds, at scale.
#include "scene.h"

#include "vision/image_cv.h"
#include "vision/markers.h"
#include "vision/sheet.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>

namespace rrr::vision {
namespace {

std::string readAll(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

TEST(Sheet, MarkerSheetPngDetectsEveryMarkerAtScale) {
    const CameraSetup setup = testing::sceneSetup();
    const Sheet sheet = markerSheet(setup, 1.0);
    ASSERT_EQ(sheet.pages.size(), 1u);
    const auto dir = std::filesystem::temp_directory_path() / "rrr_sheet_test";
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "markers.png").string();
    const double dpi = 150;
    ASSERT_EQ(writeSheet(sheet, path, dpi), std::vector<std::string>{path});
    const std::string bytes = readAll(path);
    EXPECT_NE(bytes.find("pHYs"), std::string::npos);
    const cv::Mat img = cv::imread(path, cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(img.empty());
    EXPECT_NEAR(img.cols, 210 / 25.4 * dpi, 1);
    const auto found = detectMarkers(img);
    ASSERT_EQ(found.size(), 7u);
    for (const auto& d : found) {
        double want = 0;
        for (const auto& m : setup.baseMarkers) if (m.id == d.id) want = m.size;
        for (const auto& m : setup.platformMarkers) if (m.id == d.id) want = m.size;
        ASSERT_GT(want, 0) << "marker " << d.id << " is not in the setup";
        EXPECT_NEAR((d.corners[1] - d.corners[0]).norm(), want / 25.4 * dpi, 1.0) << "marker " << d.id;
        // Printed upright: corner 0 → 1 runs along +x of the page.
        EXPECT_GT(d.corners[1].x() - d.corners[0].x(), 0.99 * (d.corners[1] - d.corners[0]).norm());
    }
    std::filesystem::remove_all(dir);
}

TEST(Sheet, PdfIsWellFormed) {
    CameraSetup setup = testing::sceneSetup();
    for (int i = 0; i < 12; ++i) setup.platformMarkers.push_back({20 + i, {0, 0}, 0.0, 60, 0});  // two pages
    const Sheet sheet = markerSheet(setup, 1.0);
    ASSERT_GE(sheet.pages.size(), 2u);
    const auto dir = std::filesystem::temp_directory_path() / "rrr_sheet_pdf";
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "m.pdf").string();
    writeSheet(sheet, path);
    const std::string pdf = readAll(path);
    EXPECT_EQ(pdf.rfind("%PDF-1.4", 0), 0u);
    EXPECT_NE(pdf.find("/Count " + std::to_string(sheet.pages.size())), std::string::npos);
    EXPECT_NE(pdf.find("595.2756 841.8898"), std::string::npos);  // A4 in points
    // The cross-reference table points at its objects.
    const auto start = pdf.rfind("startxref\n");
    ASSERT_NE(start, std::string::npos);
    const std::size_t xref = std::stoul(pdf.substr(start + 10));
    EXPECT_EQ(pdf.compare(xref, 4, "xref"), 0);
    const std::size_t first = std::stoul(pdf.substr(xref + pdf.substr(xref).find("65535 f \n") + 9, 10));
    EXPECT_EQ(pdf.compare(first, 7, "1 0 obj"), 0);
    std::filesystem::remove_all(dir);
}

TEST(Sheet, CharucoBoardRasterMatchesOpenCvBoard) {
    const Sheet sheet = charucoSheet(7, 5, 30, 22);
    const Image page = rasterise(sheet, 0, 100);
    const cv::Mat img = matOf(page);
    const auto found = detectMarkers(img);
    EXPECT_EQ(found.size(), 17u);  // 7 × 5 squares, half of them white with a marker
    for (const auto& d : found) EXPECT_LT(d.id, 17);
    EXPECT_THROW(charucoSheet(2, 5, 30, 22), std::invalid_argument);
    EXPECT_THROW(charucoSheet(7, 5, 30, 29), std::invalid_argument);
    EXPECT_THROW(charucoSheet(11, 11, 30, 20), std::invalid_argument);  // 60 markers
}

TEST(Sheet, OversizedMarkerIsRefused) {
    CameraSetup setup = testing::sceneSetup();
    setup.baseMarkers[0].size = 400;
    try {
        markerSheet(setup, 1.0);
        FAIL() << "accepted";
    } catch (const SetupError& e) {
        EXPECT_NE(std::string(e.what()).find("marker 0 (400.0 mm) does not fit"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace rrr::vision
