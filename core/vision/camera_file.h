#pragma once
//! Writing a camera calibration to disk, read back before it counts: a camera file of its
//! own (what `rrr camera calibrate --out` writes) or the `camera` section of a setup file,
//! whose other sections are kept. A file is replaced whole (written beside it, then renamed),
//! so a failed write leaves what was there.

#include "camera_setup.h"

#include <string>

namespace rrr::vision {

enum class CameraWriteStatus {
    Written,         //!< and read back: it holds the camera (and kept the other sections)
    CannotRead,      //!< the existing file is not one to update (not JSON, not an object, …)
    CannotWrite,     //!< the file (or its folder) cannot be written
    ReadBackFailed,  //!< written, but what reads back is not what was meant
};

struct CameraWrite {
    CameraWriteStatus status = CameraWriteStatus::CannotWrite;
    std::string message;    //!< why, unless Written
    bool created = false;   //!< there was no file before
    bool isSetup = false;   //!< the file written is a whole setup file (markers too)
};

//! The same camera, to rounding (the matrix relatively 1e-9, the distortion 1e-12, the size exactly).
bool sameCamera(const CameraModel& a, const CameraModel& b);

//! Writes {"camera": ..., extra members} to `path` (replacing it) and reads it back.
[[nodiscard]] CameraWrite writeCameraFile(const std::string& path, const CameraModel& camera, const std::string& extraJsonObject = {});

//! Sets the `camera` section of the setup (or camera) file at `path`, keeping every other
//! member as it was; creates {"camera": ...} when there is no file. Read back: the camera as
//! given, every other member unchanged, and a setup file that loaded before loads after.
[[nodiscard]] CameraWrite writeCameraSection(const std::string& path, const CameraModel& camera);

}  // namespace rrr::vision
