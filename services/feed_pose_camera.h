#pragma once
//! The studio's camera as the calibration collector measures with (control::PoseCamera over
//! CameraFeed, QtCore only): measure() starts the feed's average afresh and answers with the
//! average of the feed's averageFrames() frames grabbed after the call, never with a frame
//! already shown, which may be from before the machine stopped. A live camera's driver may
//! hand out a frame it buffered earlier, so there the first frame after the call is left out.
//! It fails, saying why, when the feed is not running, when the first frame does not give the
//! platform's pose (which markers were not found), when the average's σ is above
//! vision::checkAverage's limits, when the source fails or stops meanwhile, or when the
//! frames do not come within the timeout.

#include "control/calibration_collector.h"
#include "vision/measure.h"
#include "vision/pose_average.h"

#include <QObject>
#include <QString>
#include <QTimer>

#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace rrr {

class CameraFeed;

class FeedPoseCamera : public QObject, public control::PoseCamera {
    Q_OBJECT
public:
    //! How long measure() waits for a frame by default.
    static constexpr std::chrono::milliseconds kTimeout{5000};

    explicit FeedPoseCamera(CameraFeed* feed, QObject* parent = nullptr);
    //! Answers what is still waiting (as failed: the camera is going away).
    ~FeedPoseCamera() override;

    void setTimeout(std::chrono::milliseconds timeout) { m_timeout = timeout; }
    //! The robot the σ limits are relative to; 0 (the default) checks the frame count only.
    void setRobotSize(double size, std::string units) {
        m_robotSize = size;
        m_units = std::move(units);
    }
    std::chrono::milliseconds timeout() const { return m_timeout; }
    //! Calls `done` once, on this object's thread: at once when the feed is not running,
    //! else when a frame grabbed after this call arrives, the source ends, or time runs out.
    void measure(std::function<void(const control::PoseReading&)> done) override;
    //! Measurements waiting for their frame.
    int pending() const { return static_cast<int>(m_pending.size()); }
    //! Why a measurement cannot be started now (the feed is idle, stopped, ended or failed),
    //! or nothing.
    [[nodiscard]] std::optional<QString> unavailable() const;

private:
    struct Request {
        std::function<void(const control::PoseReading&)> done;
        std::chrono::steady_clock::time_point since;
        std::chrono::steady_clock::time_point deadline;
        int skip = 0;          //!< frames grabbed after `since` still to leave out
        bool counted = false;  //!< a measured frame of its own is in the average
    };
    void onFrame();
    void onPhase();
    void onTimer();
    void failAll(const QString& why);
    void armTimer();

    CameraFeed* m_feed;
    std::chrono::milliseconds m_timeout = kTimeout;
    double m_robotSize = 0.0;
    std::string m_units;
    std::vector<Request> m_pending;
    QTimer m_timer;
};

//! The reading of one measured frame: the platform's pose and covariance (when its variances
//! are positive), or why there is none.
control::PoseReading poseReadingOf(const vision::Measurement& measurement);
//! The reading of an average: its pose and the covariance of its mean.
control::PoseReading poseReadingOf(const vision::AveragedPose& average);

}  // namespace rrr
