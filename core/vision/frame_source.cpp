#include "frame_source.h"

#include "image_cv.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <system_error>

namespace rrr::vision {

namespace fs = std::filesystem;

namespace {

bool isImageFile(const fs::path& p) {
    std::string ext = p.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" || ext == ".tif" || ext == ".tiff";
}

bool allDigits(const std::string& s) {
    return !s.empty() && s.size() <= 4 && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

std::string sizeText(int w, int h) { return std::to_string(w) + "×" + std::to_string(h); }

// FFmpeg reads nearly every container; OpenCV's own reader the Motion JPEG AVI files it
// writes. Not CAP_ANY: it would also take a file name for an image sequence pattern.
bool openVideo(cv::VideoCapture& capture, const std::string& file) {
    for (const int api : {cv::CAP_FFMPEG, cv::CAP_OPENCV_MJPEG}) {
        if (capture.open(file, api)) return true;
    }
    return false;
}

Frame failed(std::string message) {
    Frame f;
    f.status = FrameStatus::Failed;
    f.message = std::move(message);
    return f;
}

}  // namespace

struct FrameSource::Capture {
    cv::VideoCapture video;
};

FrameSource::FrameSource() : m_capture(std::make_unique<Capture>()) {}
FrameSource::~FrameSource() = default;

std::string_view toString(SourceKind kind) {
    switch (kind) {
    case SourceKind::Camera: return "camera";
    case SourceKind::Video: return "video";
    case SourceKind::Folder: return "folder";
    }
    return "camera";
}

bool sameSource(const SourceSpec& a, const SourceSpec& b) {
    if (a.kind != b.kind) return false;
    const auto where = [](const SourceSpec& s) {
        const std::string location = s.kind == SourceKind::Camera ? FrameSource::cameraDevice(s.location) : s.location;
        std::error_code ec;
        const fs::path canonical = fs::weakly_canonical(location, ec);
        return ec ? fs::path(location).lexically_normal() : canonical;
    };
    return where(a) == where(b);
}

std::string FrameSource::cameraDevice(const std::string& location) {
    if (allDigits(location)) return "/dev/video" + std::to_string(std::stoi(location));
    if (!location.empty() && location.front() == '/') return location;
    return {};
}

std::vector<std::string> FrameSource::folderImages(const std::string& folder, std::string* error) {
    std::vector<std::string> files;
    std::error_code ec;
    const auto say = [&](const std::string& why) {
        if (error) *error = "folder " + folder + ": " + why;
        return std::vector<std::string>{};
    };
    if (folder.empty()) return say("no folder given");
    if (!fs::exists(folder, ec)) return say("no such folder");
    if (!fs::is_directory(folder, ec)) return say("not a folder");
    fs::directory_iterator it(folder, ec);
    if (ec) return say("cannot be listed (" + ec.message() + ")");
    for (const fs::directory_entry& e : it) {
        // A named pipe is read as a file: its reader waits for the picture written into it.
        if ((e.is_regular_file(ec) || e.is_fifo(ec)) && isImageFile(e.path())) files.push_back(e.path().string());
    }
    if (files.empty()) return say("no images in it (.png, .jpg, .jpeg, .bmp, .tif, .tiff)");
    std::sort(files.begin(), files.end());
    return files;
}

std::optional<std::string> FrameSource::open(const SourceSpec& spec) {
    close();
    m_spec = spec;
    std::error_code ec;
    switch (spec.kind) {
    case SourceKind::Camera: {
        const std::string device = cameraDevice(spec.location);
        if (device.empty()) {
            return "camera “" + spec.location + "”: expected an index (0, 1, …) or a device such as /dev/video0";
        }
        m_spec.location = device;
        if (!fs::exists(device, ec)) return "camera " + device + ": no such device (is the camera plugged in?)";
        if (!fs::is_character_file(device, ec)) return "camera " + device + ": not a video device";
        if (!m_capture->video.open(device, cv::CAP_V4L2)) {
            return "camera " + device + ": cannot be opened (in use by another program, or no permission?)";
        }
        if (m_width > 0 && m_height > 0) {
            // Ask for the calibrated size; whether the camera gave it is checked on each frame.
            m_capture->video.set(cv::CAP_PROP_FRAME_WIDTH, m_width);
            m_capture->video.set(cv::CAP_PROP_FRAME_HEIGHT, m_height);
        }
        break;
    }
    case SourceKind::Video: {
        const std::string& file = spec.location;
        if (file.empty()) return std::string("video: no file given");
        if (!fs::exists(file, ec)) return "video " + file + ": no such file";
        if (!fs::is_regular_file(file, ec)) return "video " + file + ": not a regular file";
        if (!openVideo(m_capture->video, file)) return "video " + file + ": cannot be decoded as a video";
        break;
    }
    case SourceKind::Folder: {
        std::string error;
        m_files = folderImages(spec.location, &error);
        if (m_files.empty()) return error;
        break;
    }
    }
    m_open = true;
    Frame first = grab();
    if (first.status == FrameStatus::End) {
        close();
        return description() + ": has no frames";
    }
    if (first.status == FrameStatus::Failed) {
        close();
        return first.message;
    }
    m_first = std::move(first);
    return std::nullopt;
}

void FrameSource::setExpectedSize(int width, int height) {
    m_width = std::max(0, width);
    m_height = std::max(0, height);
}

std::optional<std::string> FrameSource::checkSize(const Image& image, const std::string& what) const {
    if (m_width <= 0 || m_height <= 0 || (image.width() == m_width && image.height() == m_height)) return std::nullopt;
    return what + " is " + sizeText(image.width(), image.height()) + " pixels; the setup's camera is calibrated at " +
           sizeText(m_width, m_height);
}

Frame FrameSource::grab() {
    if (!m_open) return failed("no source is open");
    if (m_ended) return Frame{FrameStatus::End, {}, m_index, {}, {}};
    Frame f;
    f.index = m_index;
    const std::string what = "frame " + std::to_string(m_index + 1) + " of " + description();
    cv::Mat image;
    if (m_spec.kind == SourceKind::Folder) {
        if (m_next >= m_files.size()) {
            m_ended = true;
            return Frame{FrameStatus::End, {}, m_index, {}, {}};
        }
        f.name = m_files[m_next++];
        image = cv::imread(f.name, cv::IMREAD_COLOR);
        if (image.empty()) return failed("image " + f.name + " (" + what + "): cannot be read as an image");
    } else {
        if (!m_capture->video.read(image) || image.empty()) {
            if (live()) return failed(description() + " stopped delivering frames (unplugged?)");
            m_ended = true;
            return Frame{FrameStatus::End, {}, m_index, {}, {}};
        }
        // The capture may reuse its buffer: the frame is handed to another thread.
        image = image.clone();
    }
    if (image.dims != 2 || image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3)) {
        return failed(what + ": not an 8-bit grey or colour image");
    }
    f.image = imageOf(image);
    if (const auto wrong = checkSize(f.image, what)) return failed(*wrong);
    f.status = FrameStatus::Ok;
    ++m_index;
    return f;
}

Frame FrameSource::read() {
    if (m_first) {
        Frame f = std::move(*m_first);
        m_first.reset();
        return f;
    }
    return grab();
}

bool FrameSource::rewind() {
    if (!m_open || live()) return false;
    m_first.reset();
    m_ended = false;
    m_index = 0;
    if (m_spec.kind == SourceKind::Folder) {
        m_next = 0;
        return true;
    }
    // Seeking is not exact in every container: reopen, which is.
    m_capture->video.release();
    if (!openVideo(m_capture->video, m_spec.location)) {
        m_open = false;
        return false;
    }
    return true;
}

void FrameSource::close() {
    m_capture->video.release();
    m_files.clear();
    m_next = 0;
    m_index = 0;
    m_first.reset();
    m_ended = false;
    m_open = false;
}

int FrameSource::frameCount() const {
    if (!m_open) return -1;
    if (m_spec.kind == SourceKind::Folder) return static_cast<int>(m_files.size());
    if (live()) return -1;
    const double n = m_capture->video.get(cv::CAP_PROP_FRAME_COUNT);
    return n >= 1 && std::isfinite(n) ? static_cast<int>(std::lround(n)) : -1;
}

double FrameSource::nominalRate_hz() const {
    if (!m_open || m_spec.kind == SourceKind::Folder) return 0.0;
    const double fps = m_capture->video.get(cv::CAP_PROP_FPS);
    return fps > 0 && std::isfinite(fps) ? fps : 0.0;
}

std::string FrameSource::description() const {
    switch (m_spec.kind) {
    case SourceKind::Camera: return "camera " + m_spec.location;
    case SourceKind::Video: return "video " + fs::path(m_spec.location).filename().string();
    case SourceKind::Folder: {
        std::string d = "folder " + m_spec.location;
        if (!m_files.empty()) d += " (" + std::to_string(m_files.size()) + " images)";
        return d;
    }
    }
    return {};
}

}  // namespace rrr::vision
