#pragma once
//! The camera setup file: camera intrinsics, the marker dictionary, and where the base and
//! platform markers are. JSON, documented in README.md ("Camera setup files").

#include <Eigen/Core>

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace rrr::vision {

//! Thrown for an invalid setup file; `field()` names the offending field ("camera.matrix[0][2]").
class SetupError : public std::invalid_argument {
public:
    SetupError(std::string field, const std::string& problem, const std::string& file = {})
        : std::invalid_argument(field + ": " + problem + (file.empty() ? "" : " (in " + file + ")")),
          m_field(std::move(field)), m_problem(problem) {}
    const std::string& field() const { return m_field; }
    const std::string& problem() const { return m_problem; }

private:
    std::string m_field;
    std::string m_problem;
};

//! Pinhole camera with OpenCV's five-coefficient distortion model, at one image size.
struct CameraModel {
    Eigen::Matrix3d matrix = Eigen::Matrix3d::Identity();  //!< [[fx, 0, cx], [0, fy, cy], [0, 0, 1]] [px]
    std::array<double, 5> distortion{};                    //!< k1, k2, p1, p2, k3
    int width = 0, height = 0;                             //!< [px]
};

//! A marker on the base plane; its x axis runs along the base +x axis.
struct BaseMarker {
    int id = 0;
    Eigen::Vector2d center = Eigen::Vector2d::Zero();  //!< base frame [robot units]
    double size = 0.0;                                 //!< side of the black square [robot units]
};

//! A marker on the platform, parallel to the base plane.
struct PlatformMarker {
    int id = 0;
    Eigen::Vector2d center = Eigen::Vector2d::Zero();  //!< platform frame, relative to P at φ = 0
    double angle = 0.0;                                //!< its x axis in the platform frame [rad]
    double size = 0.0;                                 //!< [robot units]
    double height = 0.0;                               //!< above the base plane, towards the camera
};

struct CameraSetup {
    CameraModel camera;
    std::string dictionary = "4X4_50";
    std::vector<BaseMarker> baseMarkers;
    std::vector<PlatformMarker> platformMarkers;
};

//! The only dictionary supported: ids 0..49 of ArUco's 4×4 dictionary.
constexpr int kDictionaryMarkers = 50;

//! Parses a setup file's text; throws SetupError naming the field. Requires a camera, at
//! least three base markers, at least one platform marker, distinct ids.
CameraSetup parseSetup(const std::string& jsonText);
//! Parses only a {"camera": {...}} document (what `rrr camera calibrate` writes, or a setup).
CameraModel parseCameraSection(const std::string& jsonText);
//! JSON of a setup (what parseSetup reads; angles in degrees).
std::string setupToJson(const CameraSetup& setup);
//! JSON of {"camera": {...}}, plus `extra` members (an object) when given.
std::string cameraToJson(const CameraModel& camera, const std::string& extraJsonObject = {});

//! A setup (or camera) file's text with its "camera" section set to `camera` and every other
//! member kept as it was, in its place; {"camera": ...} alone when `existingJsonText` is
//! blank. Throws SetupError when the text is not a JSON object or gives a key twice.
std::string withCameraSection(const std::string& existingJsonText, const CameraModel& camera);

//! Reads a file (at most 1 MiB, regular file) and parses it; errors name "file" or the field,
//! with the path appended.
CameraSetup loadSetupFile(const std::string& path);
CameraModel loadCameraFile(const std::string& path);

//! A text file's contents for the loaders above; throws SetupError("file", ...).
std::string readSmallFile(const std::string& path);

}  // namespace rrr::vision
