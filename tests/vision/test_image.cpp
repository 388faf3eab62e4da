// The frame type at core/vision's boundary: its layout checks, the views to and from cv::Mat
// (shared pixels, no copy), and image files written and read back.
#include "vision/image.h"
#include "vision/image_cv.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <unistd.h>

namespace fs = std::filesystem;
using namespace rrr::vision;

namespace {

fs::path freshDir(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("rrr_image_" + std::to_string(::getpid())) / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

// A BGR test card: every pixel different, so that a swapped axis or channel shows.
cv::Mat card(int w, int h) {
    cv::Mat m(h, w, CV_8UC3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) m.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>(x), static_cast<uchar>(y), static_cast<uchar>(x + 2 * y));
    return m;
}

}  // namespace

TEST(Image, AMatrixIsSharedBothWaysWithoutACopy) {
    const cv::Mat bgr = card(40, 30);
    const Image image = imageOf(bgr);
    EXPECT_EQ(image.width(), 40);
    EXPECT_EQ(image.height(), 30);
    EXPECT_EQ(image.format(), PixelFormat::Bgr8);
    EXPECT_EQ(image.stride(), bgr.step[0]);
    EXPECT_EQ(image.data(), bgr.data);
    EXPECT_EQ(image.row(7), bgr.ptr<std::uint8_t>(7));
    const cv::Mat back = matOf(image);
    EXPECT_EQ(back.type(), CV_8UC3);
    EXPECT_EQ(back.data, bgr.data);
    EXPECT_EQ(cv::norm(back, bgr, cv::NORM_INF), 0.0);
}

TEST(Image, ItKeepsThePixelsOfAMatrixThatIsGone) {
    Image image;
    {
        const cv::Mat grey(12, 20, CV_8UC1, cv::Scalar(77));
        image = imageOf(grey(cv::Rect(2, 3, 10, 5)));  // a view into a larger matrix: its stride kept
    }
    EXPECT_EQ(image.width(), 10);
    EXPECT_EQ(image.height(), 5);
    EXPECT_EQ(image.format(), PixelFormat::Grey8);
    EXPECT_EQ(image.stride(), 20u);
    EXPECT_EQ(image.row(4)[9], 77);
    const Image copy = image;  // shared, not copied
    EXPECT_EQ(copy.data(), image.data());
}

TEST(Image, ACopyOwnsItsRowsPacked) {
    const cv::Mat bgr = card(9, 4);
    const Image copy = Image::copyOf(bgr.cols, bgr.rows, PixelFormat::Bgr8, bgr.data, bgr.step[0]);
    EXPECT_NE(copy.data(), bgr.data);
    EXPECT_EQ(copy.stride(), 27u);
    EXPECT_EQ(cv::norm(matOf(copy), bgr, cv::NORM_INF), 0.0);
}

TEST(Image, BadLayoutsAreRefused) {
    EXPECT_THROW(imageOf(cv::Mat(4, 4, CV_16UC1)), std::invalid_argument);
    EXPECT_THROW(imageOf(cv::Mat(4, 4, CV_8UC4)), std::invalid_argument);
    EXPECT_TRUE(imageOf(cv::Mat()).empty());
    const auto pixels = std::make_shared<const std::uint8_t>(0);
    EXPECT_THROW(Image(-1, 4, PixelFormat::Grey8, 4, pixels), std::invalid_argument);
    EXPECT_THROW(Image(4, 4, PixelFormat::Bgr8, 11, pixels), std::invalid_argument);
    EXPECT_THROW(Image(4, 4, PixelFormat::Grey8, 4, nullptr), std::invalid_argument);
    EXPECT_TRUE(Image(0, 4, PixelFormat::Grey8, 0, nullptr).empty());
    const Image none;
    EXPECT_TRUE(matOf(none).empty());
}

TEST(Image, FilesAreWrittenAndReadBack) {
    const fs::path dir = freshDir("files");
    const Image bgr = imageOf(card(40, 30));
    const std::string png = (dir / "card.png").string();
    EXPECT_EQ(writeImage(bgr, png), std::nullopt);
    const Image colour = readImage(png, ReadAs::Colour);
    ASSERT_EQ(colour.format(), PixelFormat::Bgr8);
    EXPECT_EQ(cv::norm(matOf(colour), matOf(bgr), cv::NORM_INF), 0.0);  // PNG is lossless
    const Image grey = readImage(png, ReadAs::Grey);
    EXPECT_EQ(grey.format(), PixelFormat::Grey8);
    EXPECT_EQ(grey.width(), 40);
    EXPECT_EQ(grey.height(), 30);

    // What cannot be read is an empty image; what cannot be written, a reason naming the file.
    EXPECT_TRUE(readImage((dir / "none.png").string(), ReadAs::Grey).empty());
    std::ofstream((dir / "text.png").string()) << "not a picture";
    EXPECT_TRUE(readImage((dir / "text.png").string(), ReadAs::Colour).empty());
    const std::string nowhere = (dir / "no_such_folder" / "x.png").string();
    const std::optional<std::string> why = writeImage(bgr, nowhere);
    ASSERT_TRUE(why.has_value());
    EXPECT_NE(why->find(nowhere), std::string::npos) << *why;
    const std::optional<std::string> empty = writeImage(Image(), png);
    ASSERT_TRUE(empty.has_value());
    EXPECT_NE(empty->find("no image"), std::string::npos) << *empty;
}
