// rrr calibrate collect: calibration samples taken automatically on a machine: designed poses
// visited with checked moves, each measured in a frame of the camera source once the machine
// stands at its target (core/kinematics/calibration_design, core/control/calibration_collector).
#include "calibrate_samples.h"
#include "machine_link.h"

#include "control/calibration_collector.h"
#include "control/calibration_plan.h"
#include "drive/path_limits.h"
#include "io/robot_file.h"
#include "vision/camera_setup.h"
#include "vision/frame_source.h"
#include "vision/image_cv.h"
#include "vision/measure.h"
#include "vision/view_check.h"

#include "kinematics/inverse.h"
#include "motion/crank_move.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <iostream>
#include <thread>

namespace rrr::cli {

namespace {

// Frames from a folder of pictures (one per pose, in name order), a video file (one frame per
// pose) or a camera (index or /dev/videoN: a fresh frame per pose).
class FrameCamera : public control::PoseCamera {
public:
    FrameCamera(const vision::CameraSetup& setup, const std::string& source) : m_setup(setup) {
        namespace fs = std::filesystem;
        std::error_code ec;
        if (fs::is_directory(source, ec)) {
            std::string why;
            m_files = vision::FrameSource::folderImages(source, &why);
            if (m_files.empty()) throw UsageError("--camera: " + why);
            return;
        }
        const bool index = !source.empty() && std::all_of(source.begin(), source.end(), [](char c) { return c >= '0' && c <= '9'; });
        m_live = index || source.rfind("/dev/video", 0) == 0;
        if (index) m_capture.open(std::stoi(source.substr(0, 6)));
        else m_capture.open(source);
        if (!m_capture.isOpened()) throw UsageError("--camera: cannot open " + quoted(source));
    }
    //! The camera's pose over the base plane, from the first frame (which is kept for the first
    //! measurement); nullopt, with why, when the base markers do not give it. `platform` gets
    //! the platform's pose in that frame when its markers are seen, with why not otherwise.
    std::optional<vision::CameraPose> cameraPose(std::string& why, std::optional<Pose>& platform, std::string& whyNoPlatform) {
        cv::Mat frame;
        if (!m_files.empty()) frame = cv::imread(m_files.front(), cv::IMREAD_GRAYSCALE);
        else if (m_capture.read(frame) && !frame.empty()) m_pending = frame.clone();
        if (frame.empty()) {
            why = "the camera source gave no frame";
            return std::nullopt;
        }
        if (frame.channels() == 3) cv::cvtColor(frame, frame, cv::COLOR_BGR2GRAY);
        const vision::Measurement m = vision::measureImage(m_setup, vision::imageOf(frame));
        // Only a missing platform leaves the camera's pose usable (a blurred or dark frame does not).
        if (m.status != vision::MeasureStatus::Ok && m.status != vision::MeasureStatus::NoPlatform) {
            why = m.message;
            return std::nullopt;
        }
        if (m.status == vision::MeasureStatus::Ok) platform = m.platform.pose;
        else whyNoPlatform = m.message;
        return m.base.pose;
    }
    //! A camera (index or /dev/videoN), whose first frame shows the platform where it stands.
    bool live() const { return m_live; }
    void measure(std::function<void(const control::PoseReading&)> done) override {
        control::PoseReading r;
        cv::Mat frame;
        const int n = m_frames++;
        if (!m_pending.empty() && n == 0 && !m_live) {
            frame = m_pending;
        } else if (!m_files.empty()) {
            if (n >= static_cast<int>(m_files.size())) r.message = "no picture left in the folder for this pose";
            else if ((frame = cv::imread(m_files[static_cast<std::size_t>(n)], cv::IMREAD_GRAYSCALE)).empty())
                r.message = "cannot read " + m_files[static_cast<std::size_t>(n)];
        } else {
            // A live camera buffers a few frames: drop those taken while the machine moved.
            for (int k = 0; m_live && k < 5; ++k) m_capture.grab();
            if (!m_capture.read(frame) || frame.empty()) r.message = "the camera source gave no frame";
        }
        if (!frame.empty()) {
            if (frame.channels() == 3) cv::cvtColor(frame, frame, cv::COLOR_BGR2GRAY);
            const vision::Measurement m = vision::measureImage(m_setup, vision::imageOf(frame));
            r.ok = m.status == vision::MeasureStatus::Ok;
            r.message = m.message;
            if (r.ok) {
                r.pose = m.platform.pose;
                r.covariance = m.platform.error.covariance;
            }
        }
        done(r);
    }

private:
    vision::CameraSetup m_setup;
    std::vector<std::string> m_files;
    cv::VideoCapture m_capture;
    bool m_live = false;
    int m_frames = 0;
    cv::Mat m_pending;  //!< a video's first frame, read for the camera pose
};

// The planned poses: pose,x,y,phi,t1,t3,t5 [robot units, degrees], read back.
void writePlan(const std::string& path, const CalibrationDesign& design) {
    std::string text = "pose,x,y,phi,t1,t3,t5\n";
    char line[256];
    for (std::size_t k = 0; k < design.poses.size(); ++k) {
        const CalibrationPose& p = design.poses[k];
        std::snprintf(line, sizeof line, "%zu,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n", k + 1, p.pose.x, p.pose.y, radToDeg(p.pose.phi),
                      radToDeg(p.cranks.theta[0]), radToDeg(p.cranks.theta[1]), radToDeg(p.cranks.theta[2]));
        text += line;
    }
    {
        std::ofstream f(path, std::ios::binary | std::ios::trunc);
        f << text;
        f.close();
        if (!f) throw UsageError("--plan: cannot write " + quoted(path));
    }
    std::ifstream back(path, std::ios::binary);
    const std::string read((std::istreambuf_iterator<char>(back)), std::istreambuf_iterator<char>());
    if (read != text) throw std::runtime_error("the written plan does not read back");
}

}  // namespace

int runCalibrateCollect(const std::vector<std::string>& args) {
    g_prefix = "rrr calibrate collect";
    const Args a(args, {"robot", "port", "baud", "parport", "setup", "camera", "grid", "out", "mode", "speed", "set-zero", "plan", "start-pose"},
                 {"simulated", "keep-dtr", "json", "plan-only"});
    if (a.has("plan-only") && !a.has("plan")) throw UsageError("--plan-only needs --plan FILE");
    const Robot robot = resolveRobot(a.optional("robot").value_or("thesis"));
    const WorkingMode mode = parseMode(a.optional("mode").value_or("+++"));
    const long count = a.integer("grid");
    if (count < kMinCalibrationSamples || count > 1000) throw UsageError("--grid: expected 7..1000 poses, got " + quoted(a.required("grid")));
    const std::string out = a.has("plan-only") ? std::string() : a.required("out");
    vision::CameraSetup setup;
    try {
        setup = vision::loadSetupFile(a.required("setup"));
    } catch (const vision::SetupError& e) {
        throw UsageError(std::string("--setup: ") + e.what());
    }
    const std::optional<Pose> startPose = a.has("start-pose") ? std::optional<Pose>(a.pose("start-pose")) : std::nullopt;
    FrameCamera camera(setup, a.required("camera"));
    std::optional<drive::CrankDegrees> zero;
    if (a.has("set-zero")) {
        if (a.required("set-zero") == "home") zero = control::MachineController::homeCranks();
        else {
            const auto v = a.bounded("set-zero", 3, kMaxAngleDeg, "1e6 degrees");
            zero = drive::CrankDegrees{v[0], v[1], v[2]};
        }
    }

    ensureApplication();
    Link link;
    chooseBackend(a, link);
    if (!connectMachine(link)) return refuse(a.has("json"), "machine not available", kMachineLost);
    drive::Machine* m = link.session.machine();
    control::MachineController& c = link.controller;
    auto stop = [&](const std::string& why, int code) {
        settle();
        m->disconnectMachine();
        return refuse(a.has("json"), why, code);
    };
    if (zero) {
        bool finished = false, ok = false;
        QObject::connect(&c, &control::MachineController::zeroFinished, [&](const drive::RequestOutcome& o) { finished = true, ok = o.confirmed(); });
        if (const auto r = c.setZero(*zero)) return stop("set zero refused: " + r->text.toStdString(), kNoSolution);
        if (!runUntil([&] { return finished; }, 5000) || !ok) return stop("set zero failed", kMachineLost);
    }
    const drive::MotorSet& motors = link.session.motors();
    double speed = motors[0].maxSpeed_deg_s;
    for (const auto& mo : motors) speed = std::min(speed, mo.maxSpeed_deg_s);
    if (a.has("speed")) {
        speed = a.number("speed");
        if (!(speed >= 0.1 && speed <= 10000)) throw UsageError("--speed: expected a crank speed from 0.1 to 10000 deg/s");
    }

    // Only poses where the camera sees every platform marker, with room for the real robot's
    // error, and that a checked move reaches from where the machine stands.
    std::string why, whyNoPlatform;
    std::optional<Pose> seen;
    const auto cameraPose = camera.cameraPose(why, seen, whyNoPlatform);
    if (!cameraPose) return stop("the first frame gives no camera pose: " + why, kNoSolution);
    // The machine's cranks may assemble the robot twice in one mode: the plan and the moves start
    // from the one the platform stands in. A live camera's first frame shows it; the pictures
    // of a folder or video are those of the poses, so there --start-pose says it.
    Pose from;
    const std::vector<Configuration> assemblies = c.presentConfigurations(robot, mode);
    if (startPose) from = *startPose;
    else if (camera.live() && seen) from = *seen;
    else if (assemblies.size() > 1)
        return stop("the machine's cranks assemble the robot in " + std::to_string(assemblies.size()) + " ways in working mode " +
                        mode.toString() + ": give --start-pose X,Y,PHI, where the platform stands (" +
                        (camera.live() ? "the first frame does not show it: " + whyNoPlatform : std::string("the pictures are those of the poses")) + ")",
                    kNoSolution);
    else if (!assemblies.empty()) from = assemblies.front().pose;
    const std::optional<CalibrationDesignOptions> o = control::machineDesignOptions(
        c, robot, from, mode, static_cast<int>(count),
        [&setup, cam = *cameraPose](const Pose& p) { return vision::platformInView(setup, cam, p, 40); }, &why);
    if (!o) return stop(why, kNoSolution);
    // The planning may take a while: on its own thread, so that the machine's link (status
    // polls, answer deadlines) keeps running meanwhile. The admissibility test holds copies.
    CalibrationDesign design;
    std::atomic<bool> planned{false};
    std::thread planner([&] {
        design = designCalibrationPoses(robot, mode, *o);
        planned = true;
    });
    runUntil([&] { return planned.load(); }, 24 * 3600 * 1000);
    planner.join();
    if (!design.ok) return stop("no poses to visit: " + design.message, kNoSolution);
    if (a.has("plan")) writePlan(a.required("plan"), design);
    if (a.has("plan-only")) {
        settle();
        m->disconnectMachine();
        std::cout << design.poses.size() << " poses planned in " << printable(a.required("plan")) << "\n";
        return kOk;
    }

    control::CalibrationCollector collector(&c, &camera);
    std::optional<control::CollectOutcome> outcome;
    QObject::connect(&collector, &control::CalibrationCollector::finished, [&](const control::CollectOutcome& o2) { outcome = o2; });
    QObject::connect(&collector, &control::CalibrationCollector::progress, [](int pose, int poses) {
        std::cerr << g_prefix << ": pose " << pose + 1 << " of " << poses << " measured\n";
    });
    if (const auto r = collector.start(robot, mode, design.poses, speed, from)) return stop("refused: " + r->text.toStdString(), kNoSolution);
    // Each move has the machine's own deadline; this bound only keeps the command from waiting for ever.
    if (!runUntil([&] { return outcome.has_value(); }, 600000)) {
        c.emergencyStop();
        return stop("the collection did not finish within 600 s", kMachineLost);
    }
    std::vector<CalibrationSample> samples;
    for (const auto& s : collector.samples()) samples.push_back(s.sample());
    if (outcome->end != control::CollectEnd::Done) {
        const int code = outcome->end == control::CollectEnd::MachineLost ? kMachineLost : kNoSolution;
        return stop("stopped at pose " + std::to_string(outcome->pose + 1) + " of " + std::to_string(design.poses.size()) + ": " +
                        outcome->detail + " (" + std::to_string(samples.size()) + " samples taken, nothing written)",
                    code);
    }
    writeSamples(out, samples, std::to_string(samples.size()) + " samples of " + robot.name() + " in working mode " + mode.toString());
    if (a.has("json"))
        std::cout << nlohmann::json{{"status", "ok"}, {"samples", samples.size()}, {"file", out}}.dump(2) << "\n";
    else
        std::cout << samples.size() << " samples written to " << printable(out) << "\n";
    settle();
    m->disconnectMachine();
    return kOk;
}

}  // namespace rrr::cli
