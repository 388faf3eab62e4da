// Frame sources on real files: a folder of PNGs, a video written by cv::VideoWriter, and the
// messages for sources that cannot be used.
#include "scene_video.h"

#include "vision/frame_source.h"
#include "vision/image_cv.h"
#include "vision/measure.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>

#include <unistd.h>

namespace fs = std::filesystem;
using namespace rrr::vision;

namespace {

fs::path freshDir(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("rrr_frame_source_" + std::to_string(::getpid())) / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

cv::Mat flat(int grey, int w = 64, int h = 48) { return cv::Mat(h, w, CV_8UC1, cv::Scalar(grey)); }

// A short video of flat frames whose grey level counts up by 40 from 20.
fs::path countingVideo(const fs::path& dir, int frames, double fps, cv::Size size = {64, 48}) {
    const fs::path file = dir / "count.avi";
    cv::VideoWriter w(file.string(), cv::CAP_OPENCV_MJPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, size, true);
    EXPECT_TRUE(w.isOpened());
    for (int i = 0; i < frames; ++i) w.write(cv::Mat(size, CV_8UC3, cv::Scalar::all(20 + 40 * i)));
    w.release();
    return file;
}

std::string openError(FrameSource& source, SourceKind kind, const std::string& location) {
    const std::optional<std::string> e = source.open({kind, location});
    EXPECT_TRUE(e.has_value()) << location;
    EXPECT_FALSE(source.isOpen());
    return e.value_or("");
}

}  // namespace

TEST(FrameSource, FolderIsReadInNameOrder) {
    const fs::path dir = freshDir("order");
    // Written out of order; "b" between "a" and "c"; a text file is no image.
    ASSERT_TRUE(cv::imwrite((dir / "c.png").string(), flat(200)));
    ASSERT_TRUE(cv::imwrite((dir / "a.png").string(), flat(10)));
    ASSERT_TRUE(cv::imwrite((dir / "b.PNG").string(), flat(100)));
    std::ofstream(dir / "notes.txt") << "not a frame";
    FrameSource source;
    ASSERT_EQ(source.open({SourceKind::Folder, dir.string()}), std::nullopt);
    EXPECT_EQ(source.frameCount(), 3);
    EXPECT_FALSE(source.live());
    EXPECT_EQ(source.nominalRate_hz(), 0.0);
    for (int round = 0; round < 2; ++round) {
        const int greys[] = {10, 100, 200};
        const char* names[] = {"a.png", "b.PNG", "c.png"};
        for (int i = 0; i < 3; ++i) {
            const Frame f = source.read();
            ASSERT_EQ(f.status, FrameStatus::Ok) << f.message;
            EXPECT_EQ(f.index, i);
            EXPECT_EQ(fs::path(f.name).filename().string(), names[i]);
            EXPECT_EQ(matOf(f.image).at<cv::Vec3b>(5, 5)[0], greys[i]);
        }
        EXPECT_EQ(source.read().status, FrameStatus::End);
        EXPECT_EQ(source.read().status, FrameStatus::End);
        ASSERT_TRUE(source.rewind());
    }
}

TEST(FrameSource, FolderProblemsAreNamed) {
    FrameSource source;
    const fs::path empty = freshDir("empty");
    std::ofstream(empty / "readme.txt") << "x";
    EXPECT_NE(openError(source, SourceKind::Folder, empty.string()).find("no images in it"), std::string::npos);
    EXPECT_NE(openError(source, SourceKind::Folder, (empty / "missing").string()).find("no such folder"), std::string::npos);
    EXPECT_NE(openError(source, SourceKind::Folder, (empty / "readme.txt").string()).find("not a folder"), std::string::npos);

    // The first image unreadable: refused at open, naming it.
    const fs::path bad = freshDir("bad_first");
    std::ofstream(bad / "a.png") << "this is no PNG";
    const std::string e = openError(source, SourceKind::Folder, bad.string());
    EXPECT_NE(e.find("a.png"), std::string::npos) << e;
    EXPECT_NE(e.find("cannot be read as an image"), std::string::npos) << e;

    // A later one unreadable: the frames before it, then the failure naming it and its place.
    const fs::path later = freshDir("bad_later");
    ASSERT_TRUE(cv::imwrite((later / "1.png").string(), flat(50)));
    std::ofstream(later / "2.png") << "broken";
    ASSERT_EQ(source.open({SourceKind::Folder, later.string()}), std::nullopt);
    EXPECT_EQ(source.read().status, FrameStatus::Ok);
    const Frame f = source.read();
    EXPECT_EQ(f.status, FrameStatus::Failed);
    EXPECT_NE(f.message.find("2.png"), std::string::npos) << f.message;
    EXPECT_NE(f.message.find("frame 2 of folder"), std::string::npos) << f.message;
}

TEST(FrameSource, VideoFramesInOrderThenEnd) {
    const fs::path dir = freshDir("video");
    const fs::path file = countingVideo(dir, 5, 12);
    FrameSource source;
    ASSERT_EQ(source.open({SourceKind::Video, file.string()}), std::nullopt);
    EXPECT_EQ(source.frameCount(), 5);
    EXPECT_NEAR(source.nominalRate_hz(), 12, 1e-6);
    EXPECT_EQ(source.description(), "video count.avi");
    for (int round = 0; round < 2; ++round) {
        for (int i = 0; i < 5; ++i) {
            const Frame f = source.read();
            ASSERT_EQ(f.status, FrameStatus::Ok) << f.message;
            EXPECT_EQ(f.index, i);
            EXPECT_EQ(matOf(f.image).size(), cv::Size(64, 48));
            EXPECT_NEAR(matOf(f.image).at<cv::Vec3b>(24, 32)[1], 20 + 40 * i, 4);  // Motion JPEG is lossy
        }
        EXPECT_EQ(source.read().status, FrameStatus::End);
        ASSERT_TRUE(source.rewind());
    }
}

TEST(FrameSource, VideoProblemsAreNamed) {
    const fs::path dir = freshDir("video_bad");
    FrameSource source;
    EXPECT_NE(openError(source, SourceKind::Video, (dir / "none.avi").string()).find("no such file"), std::string::npos);
    EXPECT_NE(openError(source, SourceKind::Video, dir.string()).find("not a regular file"), std::string::npos);
    std::ofstream(dir / "text.avi") << "no video in here";
    const std::string e = openError(source, SourceKind::Video, (dir / "text.avi").string());
    EXPECT_NE(e.find("text.avi"), std::string::npos) << e;
    EXPECT_TRUE(e.find("cannot be decoded") != std::string::npos || e.find("has no frames") != std::string::npos) << e;
    EXPECT_NE(openError(source, SourceKind::Video, "").find("no file given"), std::string::npos);
}

TEST(FrameSource, WrongFrameSizeIsRefused) {
    const fs::path dir = freshDir("size");
    const fs::path file = countingVideo(dir, 2, 10);
    FrameSource source;
    source.setExpectedSize(1280, 720);
    const std::string e = openError(source, SourceKind::Video, file.string());
    EXPECT_NE(e.find("frame 1 of video count.avi is 64×48 pixels"), std::string::npos) << e;
    EXPECT_NE(e.find("1280×720"), std::string::npos) << e;
    // The folder's second image of another size: refused when it comes.
    const fs::path folder = freshDir("size_folder");
    ASSERT_TRUE(cv::imwrite((folder / "1.png").string(), flat(50, 64, 48)));
    ASSERT_TRUE(cv::imwrite((folder / "2.png").string(), flat(50, 32, 48)));
    source.setExpectedSize(64, 48);
    ASSERT_EQ(source.open({SourceKind::Folder, folder.string()}), std::nullopt);
    EXPECT_EQ(source.read().status, FrameStatus::Ok);
    const Frame f = source.read();
    EXPECT_EQ(f.status, FrameStatus::Failed);
    EXPECT_NE(f.message.find("is 32×48 pixels; the setup's camera is calibrated at 64×48"), std::string::npos) << f.message;
}

TEST(FrameSource, CameraProblemsAreNamed) {
    FrameSource source;
    EXPECT_EQ(FrameSource::cameraDevice("2"), "/dev/video2");
    EXPECT_EQ(FrameSource::cameraDevice("/dev/video5"), "/dev/video5");
    EXPECT_EQ(FrameSource::cameraDevice("webcam"), "");
    EXPECT_NE(openError(source, SourceKind::Camera, "webcam").find("expected an index"), std::string::npos);
    EXPECT_NE(openError(source, SourceKind::Camera, "").find("expected an index"), std::string::npos);
    EXPECT_NE(openError(source, SourceKind::Camera, "97").find("camera /dev/video97: no such device"), std::string::npos);
    const fs::path dir = freshDir("camera");
    std::ofstream(dir / "video0") << "x";
    EXPECT_NE(openError(source, SourceKind::Camera, (dir / "video0").string()).find("not a video device"), std::string::npos);
    // A character device that is no camera.
    EXPECT_NE(openError(source, SourceKind::Camera, "/dev/null").find("cannot be opened"), std::string::npos);
}

TEST(FrameSource, SceneVideoMeasuresItsPoses) {
    const fs::path dir = freshDir("scene");
    const CameraSetup setup = rrr::vision::testing::sceneSetup();
    const std::vector<rrr::Pose> poses = {{12.5, 205, 0.3}, {-20, 180, -0.2}};
    const fs::path file = dir / "scene.avi";
    ASSERT_TRUE(rrr::vision::testing::writeSceneVideo(file.string(), setup, poses));
    FrameSource source;
    source.setExpectedSize(setup.camera.width, setup.camera.height);
    ASSERT_EQ(source.open({SourceKind::Video, file.string()}), std::nullopt);
    for (const rrr::Pose& pose : poses) {
        const Frame f = source.read();
        ASSERT_EQ(f.status, FrameStatus::Ok) << f.message;
        const Measurement m = measureImage(setup, f.image);
        ASSERT_EQ(m.status, MeasureStatus::Ok) << m.message;
        // Motion JPEG costs some accuracy against the lossless frames of test_measure.
        EXPECT_NEAR(m.platform.pose.x, pose.x, 0.3);
        EXPECT_NEAR(m.platform.pose.y, pose.y, 0.3);
        EXPECT_NEAR(m.platform.pose.phi, pose.phi, 0.003);
    }
    EXPECT_EQ(source.read().status, FrameStatus::End);
}
