#pragma once
//! Where camera frames come from: a V4L2 camera (index or /dev/videoN), a video file, or a
//! folder of images taken in the order of their names. Opened through cv::VideoCapture (the
//! folder through cv::imread); every failure is a message that names the source.
//!
//! A camera delivers at its own rate (read() waits for the next frame); a file or a folder
//! as fast as it is read. When an expected size is set, a frame of another size ends the
//! source with a message (the setup's camera matrix holds for one size only).

#include "image.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rrr::vision {

enum class SourceKind {
    Camera,  //!< `location` is an index ("0") or a device ("/dev/video0")
    Video,   //!< `location` is a video file
    Folder,  //!< `location` is a folder of .png, .jpg, .jpeg, .bmp, .tif, .tiff images
             //!< (files, or named pipes that another program writes pictures into)
};

struct SourceSpec {
    SourceKind kind = SourceKind::Camera;
    std::string location;
};

enum class FrameStatus {
    Ok,      //!< `image` holds the next frame
    End,     //!< a file or folder has no more frames
    Failed,  //!< the source cannot go on; `message` says why
};

struct Frame {
    FrameStatus status = FrameStatus::Failed;
    Image image;          //!< 8-bit BGR or grey; the source keeps no reference to it
    int index = -1;       //!< 0 for the first frame since opening (or the last rewind)
    std::string name;     //!< the image file of a folder's frame; empty otherwise
    std::string message;  //!< why, when Failed
};

class FrameSource {
public:
    FrameSource();
    ~FrameSource();
    FrameSource(const FrameSource&) = delete;
    FrameSource& operator=(const FrameSource&) = delete;

    //! Opens a source and reads its first frame (so that an undecodable file is refused here);
    //! the reason when it cannot. A camera is asked for the expected size, if one is set.
    [[nodiscard]] std::optional<std::string> open(const SourceSpec& spec);
    //! Frames of another size than this are refused (0, 0: any size).
    void setExpectedSize(int width, int height);
    //! The next frame (the first one after open()).
    Frame read();
    //! Starts a file or folder again from its first frame; false for a camera or when the
    //! file cannot be rewound.
    bool rewind();
    void close();

    bool isOpen() const { return m_open; }
    //! A camera: frames come at its rate and cannot be rewound.
    bool live() const { return m_spec.kind == SourceKind::Camera; }
    //! Frames in a file or folder; -1 when unknown (a camera, some video containers).
    int frameCount() const;
    //! The frame rate the source declares [Hz]; 0 when it has none (a folder).
    double nominalRate_hz() const;
    //! "camera /dev/video0", "video clip.mp4", "folder shots/ (12 images)".
    std::string description() const;

    //! The image files of a folder in the order read, or the reason there are none.
    static std::vector<std::string> folderImages(const std::string& folder, std::string* error);
    //! A camera location as a device path: "2" → "/dev/video2"; empty when it is neither an
    //! index nor a path.
    static std::string cameraDevice(const std::string& location);

private:
    struct Capture;  // OpenCV's reader of cameras and videos

    Frame grab();
    std::optional<std::string> checkSize(const Image& image, const std::string& what) const;

    SourceSpec m_spec;
    bool m_open = false;
    std::unique_ptr<Capture> m_capture;
    std::vector<std::string> m_files;
    std::size_t m_next = 0;  // the next folder image
    int m_index = 0;         // the next frame's index
    std::optional<Frame> m_first;  // read by open(), handed out by the first read()
    int m_width = 0, m_height = 0;
    bool m_ended = false;
};

std::string_view toString(SourceKind kind);

//! Both name the same source: the same kind and the same device, file or folder (through
//! links, and a camera's index as its device), so that one reader may keep the other out.
bool sameSource(const SourceSpec& a, const SourceSpec& b);

}  // namespace rrr::vision
