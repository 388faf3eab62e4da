#include "camera_file.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

namespace rrr::vision {

namespace {

namespace fs = std::filesystem;
using ordered = nlohmann::ordered_json;

CameraWrite fail(CameraWriteStatus status, std::string message) {
    CameraWrite w;
    w.status = status;
    w.message = std::move(message);
    return w;
}

// Writes beside the file and renames over it: a reader never sees half a file, and a failed
// write leaves the old one.
bool replaceFile(const std::string& path, const std::string& text) {
    std::random_device seed;
    const fs::path target(path);
    // (Appended piece by piece: GCC 12 warns falsely about "." + string + … here.)
    std::string name(".");
    name.append(target.filename().string()).append(".tmp").append(std::to_string(seed() % 1000000));
    const fs::path temp = target.parent_path() / name;
    {
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        if (!out) return false;
        out << text;
        out.close();
        if (!out) {
            std::error_code ec;
            fs::remove(temp, ec);
            return false;
        }
    }
    std::error_code ec;
    fs::rename(temp, target, ec);
    if (ec) fs::remove(temp, ec);
    return !ec;
}

bool fileExists(const std::string& path) {
    std::error_code ec;
    return fs::exists(fs::symlink_status(path, ec));
}

}  // namespace

bool sameCamera(const CameraModel& a, const CameraModel& b) {
    if (a.width != b.width || a.height != b.height) return false;
    if (!(a.matrix - b.matrix).isZero(1e-9 * a.matrix.norm())) return false;
    for (std::size_t i = 0; i < a.distortion.size(); ++i)
        if (!(std::abs(a.distortion[i] - b.distortion[i]) <= 1e-12 * (1 + std::abs(a.distortion[i])))) return false;
    return true;
}

CameraWrite writeCameraFile(const std::string& path, const CameraModel& camera, const std::string& extraJsonObject) {
    const bool existed = fileExists(path);
    if (!replaceFile(path, cameraToJson(camera, extraJsonObject)))
        return fail(CameraWriteStatus::CannotWrite, "cannot write '" + path + "'");
    // Read back: the camera section must parse and hold what was computed.
    CameraModel back;
    try {
        back = loadCameraFile(path);
    } catch (const SetupError& e) {
        return fail(CameraWriteStatus::ReadBackFailed, std::string("the written camera file does not read back: ") + e.what());
    }
    if (!sameCamera(camera, back)) return fail(CameraWriteStatus::ReadBackFailed, "the written camera file does not read back as computed");
    CameraWrite w;
    w.status = CameraWriteStatus::Written;
    w.created = !existed;
    return w;
}

CameraWrite writeCameraSection(const std::string& path, const CameraModel& camera) {
    const bool existed = fileExists(path);
    std::string before;
    bool wasSetup = false;
    if (existed) {
        try {
            before = readSmallFile(path);
        } catch (const SetupError& e) {
            return fail(CameraWriteStatus::CannotRead, e.what());
        }
        try {
            static_cast<void>(parseSetup(before));
            wasSetup = true;
        } catch (const SetupError&) {
            // A camera file, or a setup still without its markers: updated all the same.
        }
    }
    std::string text;
    try {
        text = withCameraSection(before, camera);
    } catch (const SetupError& e) {
        return fail(CameraWriteStatus::CannotRead, "'" + path + "' cannot be updated: " + e.what());
    }
    if (!replaceFile(path, text)) return fail(CameraWriteStatus::CannotWrite, "cannot write '" + path + "'");

    // Read back: the camera as computed, the other members as they were.
    std::string after;
    CameraModel back;
    try {
        after = readSmallFile(path);
        back = parseCameraSection(after);
    } catch (const SetupError& e) {
        return fail(CameraWriteStatus::ReadBackFailed, "'" + path + "' does not read back: " + e.what());
    }
    if (!sameCamera(camera, back))
        return fail(CameraWriteStatus::ReadBackFailed, "'" + path + "' does not read back with the camera written");
    const ordered old = before.find_first_not_of(" \t\r\n") == std::string::npos ? ordered::object() : ordered::parse(before);
    const ordered now = ordered::parse(after);
    for (auto it = now.begin(); it != now.end(); ++it) {
        if (it.key() == "camera") continue;
        if (!old.contains(it.key()) || old.at(it.key()) != it.value())
            return fail(CameraWriteStatus::ReadBackFailed, "'" + path + "' does not read back with its \"" + it.key() + "\" as it was");
    }
    for (auto it = old.begin(); it != old.end(); ++it)
        if (!now.contains(it.key()))
            return fail(CameraWriteStatus::ReadBackFailed, "'" + path + "' lost its \"" + it.key() + "\" in the writing");
    CameraWrite w;
    w.created = !existed;
    try {
        static_cast<void>(parseSetup(after));
        w.isSetup = true;
    } catch (const SetupError& e) {
        if (wasSetup) return fail(CameraWriteStatus::ReadBackFailed, "'" + path + "' no longer loads as a setup: " + e.what());
    }
    w.status = CameraWriteStatus::Written;
    return w;
}

}  // namespace rrr::vision
