#pragma once
//! Automatic calibration samples: the machine visits poses one after the other (each a move
//! checked along its crank path, MachineController::moveAlong), and once it reports Idle at the
//! target steps a camera measures the platform; (commanded cranks, measured pose, error) is
//! recorded. A move the check refuses is made through the configuration the collection started
//! from (a straight crank move between two poses may cross a singularity where moves from
//! the start do not). A refused or failed move, a lost machine or a failed measurement ends the
//! collection at that pose, saying which and why; what was collected before is kept.

#include "control/machine_controller.h"

#include "kinematics/calibration.h"
#include "kinematics/calibration_design.h"

#include <Eigen/Core>
#include <QObject>
#include <QPointer>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace rrr::control {

//! One camera measurement of the platform's pose.
struct PoseReading {
    bool ok = false;
    std::string message;  //!< why not, when !ok (which markers were not found, …)
    Pose pose;
    std::optional<Eigen::Matrix3d> covariance;  //!< of (x, y, φ) [robot units², rad²], when known
};

//! What the collector measures with: a camera with its frame worker, a video file, a folder of
//! pictures, a synthetic camera in the tests.
class PoseCamera {
public:
    virtual ~PoseCamera() = default;
    //! Measures the platform as it stands now (a frame taken after this call) and calls `done`
    //! exactly once, at once or later, on the thread of the caller's event loop.
    virtual void measure(std::function<void(const PoseReading&)> done) = 0;
};

struct CollectedSample {
    int pose = 0;              //!< index in the poses given to start()
    drive::CrankDegrees commanded{};  //!< [°], absolute, multi-turn
    drive::Steps steps{};             //!< where the machine reported it stood
    PoseReading reading;
    //! The sample for calibrateRobot().
    CalibrationSample sample() const;
};

//! How a collection ended.
enum class CollectEnd {
    Done,           //!< every pose measured
    MoveRefused,    //!< the move to a pose was refused (check, soft limit, E-stop, …)
    MoveFailed,     //!< the move did not end at its target (aborted, stopped)
    MachineLost,    //!< the link or the position is gone
    MeasureFailed,  //!< the camera gave no pose
    Cancelled,      //!< cancel() was called
};

struct CollectOutcome {
    CollectEnd end = CollectEnd::Done;
    int pose = -1;       //!< the pose it ended at (0-based), -1 when Done
    std::string detail;  //!< why, for the user
};

class CalibrationCollector : public QObject {
    Q_OBJECT
public:
    CalibrationCollector(MachineController* controller, PoseCamera* camera, QObject* parent = nullptr);
    ~CalibrationCollector() override;

    //! Starts visiting `poses` of `robot` in working mode `mode` at `speed_deg_s`; refused when
    //! already running, when there are no poses or when the machine's cranks do not assemble
    //! the robot in that mode. The cranks may assemble it twice in one mode: `from` picks the
    //! assembly the machine stands in (the one nearest it, as for the planning: see
    //! machineDesignOptions()). Each move after is checked from where the one before ended.
    //! finished() ends it exactly once.
    [[nodiscard]] drive::Refused start(const Robot& robot, const WorkingMode& mode, std::vector<CalibrationPose> poses, double speed_deg_s,
                                const Pose& from);
    //! Stops at once: a move in progress is cut short by the controller's E-stop (the one stop
    //! every backend makes at once; it stays latched until cleared), a measurement under way
    //! is dropped with its pose. finished() says Cancelled.
    void cancel();
    bool running() const { return m_phase != Phase::Idle; }
    const std::vector<CollectedSample>& samples() const { return m_samples; }

signals:
    //! Pose `pose` of `poses` was measured.
    void progress(int pose, int poses);
    void finished(const rrr::control::CollectOutcome& outcome);

private:
    enum class Phase { Idle, Moving, Measuring };
    void next();
    void onMotionFinished(const drive::MotionOutcome& outcome);
    void onReading(int pose, const PoseReading& reading);
    void finish(CollectEnd end, const std::string& detail);

    MachineController* m_controller;
    PoseCamera* m_camera;
    Phase m_phase = Phase::Idle;
    std::optional<Robot> m_robot;
    WorkingMode m_mode;
    std::vector<CalibrationPose> m_poses;
    double m_speed = 0.0;
    int m_index = 0;
    QPointer<MachineController> m_claimed;  //!< claimed while running (MachineController::claim)
    Configuration m_hub;   //!< where the collection started: the way round a refused move
    bool m_toHub = false;  //!< the present move goes to the hub
    bool m_atHub = false;  //!< the machine stands at the hub
    //! Where the platform stands: the pose the last checked move ended in (which may be
    //! another assembly of the target's cranks), which picks the one the next move is
    //! checked from; m_moving is the present move's.
    Pose m_at, m_moving;
    std::vector<CollectedSample> m_samples;
    unsigned m_generation = 0;  //!< readings of an earlier collection are ignored
};

}  // namespace rrr::control

Q_DECLARE_METATYPE(rrr::control::CollectOutcome)
