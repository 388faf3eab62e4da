#pragma once
//! The camera as the studio sees it (QtCore only): the setup file, the worker thread that
//! grabs and measures frames (CameraWorker), the latest frame and its measurement, and
//! whether that measurement is fresh enough to act on. The Camera dock, the camera layer of
//! the robot view, the status bar's offsets and Set zero from camera all observe it.

#include "camera_worker.h"

#include "kinematics/types.h"
#include "vision/pose_average.h"

#include <QObject>
#include <QPointer>
#include <QString>
#include <QTimer>

#include <optional>
#include <vector>

namespace rrr {

class CameraRun;

//! A pose minus a measured one: Δx, Δy [robot units], Δφ [rad] in (−π, π].
struct PoseOffset {
    double dx = 0.0, dy = 0.0, dphi = 0.0;
};
PoseOffset poseOffset(const Pose& pose, const Pose& measured);

class CameraFeed : public QObject {
    Q_OBJECT
public:
    enum class Phase {
        Idle,      //!< never started
        Starting,  //!< the worker is opening the source
        Running,
        Paused,
        Stopped,   //!< by the user
        Ended,     //!< a file or folder ran out of frames
        Failed,    //!< message() says why
    };

    //! A measurement older than this is not acted on (Set zero from camera).
    static constexpr std::chrono::milliseconds kFreshFor{2000};
    //! How long a start waits for a stopped worker to let go of the same source (OpenCV's
    //! V4L2 reader waits for a silent camera 10 s by default).
    static constexpr std::chrono::milliseconds kReleaseWait{12000};
    //! How long the destructor waits for the workers to end.
    static constexpr std::chrono::milliseconds kExitWait{1000};

    explicit CameraFeed(QObject* parent = nullptr);
    //! Stops the worker and waits for it, and for the workers stopped before, at most
    //! kExitWait: a read that still blocks then (a hung device or pipe) is left to end with
    //! the program, its worker never touching this feed again.
    ~CameraFeed() override;

    //! Reads a setup file (JSON, see the README); the reason, naming the field, when it is
    //! refused, in which case the setup stays as it was. Refused while running.
    [[nodiscard]] std::optional<QString> loadSetup(const QString& path);
    bool hasSetup() const { return m_setup.has_value(); }
    const std::optional<vision::CameraSetup>& setup() const { return m_setup; }
    const QString& setupPath() const { return m_setupPath; }

    //! Starts grabbing from `spec`; refused (with the reason) without a setup or while running.
    //! Opening happens on the worker thread: a source that cannot be opened ends in Failed.
    //! While a stopped worker still reads the same source (a camera cannot be opened twice)
    //! the feed stays Starting until it lets go, and fails after releaseWait().
    [[nodiscard]] std::optional<QString> start(const vision::SourceSpec& spec, bool loop = false);
    //! Stops at once, never waiting on a read: the worker is asked to stop, nothing it still
    //! sends reaches the feed, and it is deleted with its thread when its read returns. The
    //! latest frame stays.
    void stop();
    void setPaused(bool paused);

    Phase phase() const { return m_phase; }
    bool active() const { return m_phase == Phase::Starting || m_phase == Phase::Running || m_phase == Phase::Paused; }
    //! Why it failed or ended; empty otherwise.
    const QString& message() const { return m_message; }
    //! The open source ("video clip.avi"), its frames (-1 unknown) and declared rate.
    const QString& sourceDescription() const { return m_description; }
    int sourceFrames() const { return m_sourceFrames; }
    //! The source started last is a camera (frames at its own rate, possibly buffered).
    bool live() const { return m_live; }

    //! The latest frame taken from the worker, if any.
    const std::optional<CameraFrame>& latest() const { return m_latest; }
    //! The latest frame's platform pose when it was measured (status Ok).
    std::optional<Pose> measuredPose() const;
    //! measuredPose() when it is also younger than kFreshFor.
    std::optional<Pose> freshPose() const;
    //! Frames taken from the worker since start().
    int framesTaken() const { return m_taken; }

    //! The average of the last averageFrames() measured frames grabbed since the platform
    //! last moved (restartAverage(), or a frame that jumped from the others), if any.
    std::optional<vision::AveragedPose> averagedPose() const { return m_average.average(); }
    //! Whether the average may be acted on (full, σ within the limits) for `robotSize`.
    vision::AverageCheck averageCheck(double robotSize, const std::string& units) const {
        return vision::checkAverage(m_average.average(), m_average.frames(), robotSize, units);
    }
    int averageFrames() const { return m_average.frames(); }
    //! How many frames are averaged (1…PoseAverage::kMaxFrames); the oldest beyond go.
    void setAverageFrames(int frames);
    //! Forgets the frames averaged so far: the machine moves. Frames grabbed before this call
    //! that arrive later are not averaged either.
    void restartAverage();
    //! Stopped workers whose read has not returned yet.
    int retiring() const;
    //! Starting, but waiting for a stopped read of the same source to let it go.
    bool waitingForRelease() const { return m_waiting; }
    std::chrono::milliseconds releaseWait() const { return m_releaseWait; }
    void setReleaseWait(std::chrono::milliseconds wait) { m_releaseWait = wait; }

signals:
    //! A new frame (and measurement) is in latest().
    void frameChanged();
    //! The latest measurement became too old to act on (freshPose() is now empty).
    void freshnessChanged();
    void phaseChanged(rrr::CameraFeed::Phase phase);
    //! waitingForRelease() changed.
    void waitingChanged(bool waiting);
    //! averagedPose() changed (a frame added, a restart, another count).
    void averageChanged();
    //! Paused, and the frame the worker had in hand when it paused has been taken: latest()
    //! and averagedPose() stay as they are until the feed is resumed.
    void holding();

private:
    void setPhase(Phase phase, const QString& message = {});
    void takeFrame();
    void retireCurrent();
    void startWhenFree();
    void giveUpWaiting();
    void setWaiting(bool waiting);

    std::optional<vision::CameraSetup> m_setup;
    QString m_setupPath;
    CameraRun* m_current = nullptr;                 // the run of the last start(), if still needed
    std::vector<QPointer<CameraRun>> m_retiring;    // stopped runs (they delete themselves)
    std::chrono::milliseconds m_releaseWait = kReleaseWait;
    bool m_waiting = false;
    QTimer m_releaseTimer;
    Phase m_phase = Phase::Idle;
    QString m_message;
    QString m_description;
    int m_sourceFrames = -1;
    bool m_live = false;
    std::optional<CameraFrame> m_latest;
    int m_taken = 0;
    vision::PoseAverage m_average;
    std::chrono::steady_clock::time_point m_averageSince{};
    int m_run = 0;  // which start() the worker is of
    QTimer m_staleTimer;
};

}  // namespace rrr
