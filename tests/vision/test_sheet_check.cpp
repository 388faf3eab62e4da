// Written sheets read back: a sheet that is right passes, one that is not is named.
#include "scene.h"

#include "vision/sheet.h"
#include "vision/sheet_check.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

namespace rrr::vision {
namespace {

namespace fs = std::filesystem;

class SheetCheckTest : public ::testing::Test {
protected:
    void SetUp() override {
        m_dir = fs::temp_directory_path() / ("rrr_sheet_check_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                             ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(m_dir);
    }
    void TearDown() override { fs::remove_all(m_dir); }
    std::string file(const std::string& name) const { return (m_dir / name).string(); }
    fs::path m_dir;
};

std::string readAll(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

void writeAll(const std::string& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << bytes;
}

std::string failure(const std::vector<std::string>& files, const Sheet& sheet, double dpi = 300) {
    try {
        verifySheet(files, sheet, dpi);
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return {};
}

TEST_F(SheetCheckTest, PdfReadsBackAsTheSheet) {
    CameraSetup setup = testing::sceneSetup();
    for (int i = 0; i < 12; ++i) setup.platformMarkers.push_back({20 + i, {0, 0}, 0.0, 60, 0});  // several pages
    const Sheet sheet = markerSheet(setup, 1.0);
    ASSERT_GE(sheet.pages.size(), 2u);
    const std::string path = file("m.pdf");
    const auto files = writeSheet(sheet, path);
    const SheetCheck check = verifySheet(files, sheet);
    EXPECT_EQ(check.pages, static_cast<int>(sheet.pages.size()));
    EXPECT_EQ(check.markers, 19);
    const Sheet back = readSheetPdf(path);
    ASSERT_EQ(back.pages.size(), sheet.pages.size());
    EXPECT_NEAR(back.widthMm, 210, 1e-3);
    EXPECT_NEAR(back.heightMm, 297, 1e-3);
    EXPECT_EQ(back.pages[1].rects.size(), sheet.pages[1].rects.size());
}

TEST_F(SheetCheckTest, CharucoPdfAndPngPass) {
    const Sheet sheet = charucoSheet(7, 5, 30, 22);
    const SheetCheck pdf = verifySheet(writeSheet(sheet, file("b.pdf")), sheet);
    EXPECT_EQ(pdf.pages, 1);
    EXPECT_EQ(pdf.markers, 17);
    const SheetCheck png = verifySheet(writeSheet(sheet, file("b.png"), 150), sheet, 150);
    EXPECT_EQ(png.pages, 1);
    EXPECT_EQ(png.markers, 17);
}

TEST_F(SheetCheckTest, DamagedPdfIsNamed) {
    const Sheet sheet = markerSheet(testing::sceneSetup(), 1.0);
    const std::string path = file("m.pdf");
    writeSheet(sheet, path);
    const std::string good = readAll(path);

    writeAll(path, "not a pdf at all");
    EXPECT_NE(failure({path}, sheet).find("does not read back as a PDF"), std::string::npos);

    // One black cell fewer: the stream no longer holds the sheet (same length, so the file stays well-formed).
    std::string bytes = good;
    const auto re = bytes.find(" re\n", bytes.find("stream\n"));
    ASSERT_NE(re, std::string::npos);
    bytes.replace(re, 3, " xx");
    writeAll(path, bytes);
    EXPECT_NE(failure({path}, sheet).find("page 1 holds"), std::string::npos) << failure({path}, sheet);

    // A page of another size.
    bytes = good;
    const auto box = bytes.find("841.8898");
    ASSERT_NE(box, std::string::npos);
    bytes.replace(box, 8, "841.0000");
    writeAll(path, bytes);
    EXPECT_NE(failure({path}, sheet).find("pages of"), std::string::npos) << failure({path}, sheet);

    // Cut short.
    writeAll(path, good.substr(0, good.size() / 2));
    EXPECT_NE(failure({path}, sheet).find("was written but"), std::string::npos) << failure({path}, sheet);

    // Another sheet's file: the markers are not there.
    CameraSetup other = testing::sceneSetup();
    other.platformMarkers[0].id = 30;
    writeSheet(markerSheet(other, 1.0), path);
    EXPECT_NE(failure({path}, sheet).find("page 1"), std::string::npos) << failure({path}, sheet);
}

TEST_F(SheetCheckTest, PngOfAnotherResolutionOrSheetIsNamed) {
    const Sheet sheet = markerSheet(testing::sceneSetup(), 1.0);
    const std::string path = file("m.png");
    const auto files = writeSheet(sheet, path, 150);
    EXPECT_EQ(verifySheet(files, sheet, 150).markers, 7);
    EXPECT_NE(failure(files, sheet, 200).find("expected at 200 dpi"), std::string::npos) << failure(files, sheet, 200);
    CameraSetup other = testing::sceneSetup();
    other.baseMarkers[2].id = 40;
    writeSheet(markerSheet(other, 1.0), path, 150);
    EXPECT_NE(failure(files, sheet, 150).find("marker 2 is not found in"), std::string::npos) << failure(files, sheet, 150);
    writeAll(path, "garbage");
    EXPECT_NE(failure(files, sheet, 150).find("cannot be read back"), std::string::npos);
    EXPECT_NE(failure({}, sheet).find("no file"), std::string::npos);
}

}  // namespace
}  // namespace rrr::vision
