#pragma once
//! Robot calibration in the studio (QtCore only): the samples (taken by hand, collected
//! automatically on the machine, loaded from a samples file), the identification of the
//! geometry from them in the background, and the calibrated robot written as a robot file.
//! The dialog is layout over it.
//!
//! By hand, a sample is the machine's present commanded cranks — only while it is idle, zeroed
//! and standing at the steps they round to — with a camera measurement taken after the
//! request; the machine must still stand there when the measurement comes. Automatically,
//! designCalibrationPoses plans the poses (on a worker thread) within what the machine can
//! reach (drive/calibration_plan.h) and the camera sees, and control::CalibrationCollector
//! visits them; every sample measured is kept, whatever ends the collection.

#include "control/calibration_collector.h"
#include "control/machine_controller.h"

#include "kinematics/calibration.h"
#include "kinematics/calibration_design.h"

#include <QObject>
#include <QString>

#include <functional>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

namespace rrr {

//! One sample and where it came from.
struct CalibrationEntry {
    enum class Origin { Hand, Collected, File };
    Origin origin = Origin::Hand;
    int pose = -1;  //!< the planned pose (0-based) a collected sample was taken at, else -1
    CalibrationSample sample;
};

class RobotCalibrator : public QObject {
    Q_OBJECT
public:
    enum class Phase {
        Idle,
        Measuring,    //!< a sample by hand waits for the camera
        Planning,     //!< the poses to visit are being designed
        Collecting,   //!< the machine visits them
        Identifying,  //!< calibrateRobot runs
    };

    //! `controller` and `camera` may be null (no machine, no camera): then samples only come
    //! from files. Neither is owned.
    RobotCalibrator(control::MachineController* controller, control::PoseCamera* camera, QObject* parent = nullptr);
    //! Waits for a worker thread still planning or identifying.
    ~RobotCalibrator() override;

    Phase phase() const { return m_phase; }
    bool busy() const { return m_phase != Phase::Idle; }
    const std::vector<CalibrationEntry>& entries() const { return m_entries; }
    std::vector<CalibrationSample> samples() const;

    //! Why a sample cannot be taken by hand now, or nothing.
    [[nodiscard]] std::optional<QString> whyNoSample() const;
    //! Starts taking a sample by hand; the refusal, or nothing (then sampleTaken or failed).
    [[nodiscard]] std::optional<QString> takeSample();

    //! Why an automatic collection cannot start now, or nothing.
    [[nodiscard]] std::optional<QString> whyNoCollection() const;
    //! Plans `count` poses of `robot` in working mode `mode`, from the assembly of the machine's
    //! cranks nearest `hint` (where the studio shows the machine), each also passing
    //! `inView`, when given; it runs on the worker thread and must hold copies only), then
    //! visits them at `speed_deg_s`. The refusal, or nothing (then progress and
    //! collectionFinished). Samples already in the list stay.
    [[nodiscard]] std::optional<QString> startCollection(const Robot& robot, const Pose& hint, const WorkingMode& mode, int count, double speed_deg_s,
                                                         std::function<bool(const Pose&)> inView = {});
    //! Ends a collection after the present move or measurement (planning: before the first move).
    void cancel();

    //! Identifies `nominal`'s geometry from the samples on a worker thread; the refusal
    //! (too few samples, busy), or nothing (then identified).
    [[nodiscard]] std::optional<QString> identify(const Robot& nominal);
    //! The last identification (cleared when the samples change) and the robot it started from.
    const std::optional<RobotCalibration>& result() const { return m_result; }
    const std::optional<Robot>& nominal() const { return m_nominal; }
    //! The calibrated robot with the nominal robot's tool points (a robot file keeps them).
    std::optional<Robot> calibratedRobot() const;
    //! Wall time of the last identification [ms].
    double identifyMs() const { return m_identifyMs; }

    //! Replaces the samples with a samples file's (refused while busy); the reason naming the
    //! file, line and column when it does not read.
    [[nodiscard]] std::optional<QString> loadSamples(const QString& path);
    //! Writes the samples (read back); the reason when it cannot.
    [[nodiscard]] std::optional<QString> saveSamples(const QString& path, const QString& comment) const;
    //! Removes the samples at these rows (refused while busy: false).
    bool removeSamples(std::vector<int> rows);
    //! Writes calibratedRobot() as a robot file and reads it back (the same geometry); the
    //! reason when it cannot or there is no result.
    [[nodiscard]] std::optional<QString> saveCalibratedRobot(const QString& path) const;

    //! Blocks until a worker thread has delivered (tests).
    void waitForWorker();

signals:
    void phaseChanged(rrr::RobotCalibrator::Phase phase);
    void samplesChanged();
    //! A sample by hand was added at `row`.
    void sampleTaken(int row);
    //! A sample by hand could not be taken, or planning failed: why.
    void failed(const QString& why);
    //! Pose `pose` of `poses` of the collection was measured (1-based count done).
    void progress(int done, int poses);
    //! The poses are planned: the collection starts.
    void planned(int poses);
    //! A collection ended; `text` says how (which pose and why, how many samples were kept).
    void collectionFinished(const rrr::control::CollectOutcome& outcome, const QString& text);
    //! An identification ended: result() holds it (ok or not).
    void identified();

private:
    void setPhase(Phase phase);
    void onPlanned(int generation, std::shared_ptr<CalibrationDesign> design);
    void onCollected(int pose, int poses);
    void onCollectorFinished(const control::CollectOutcome& outcome);
    void onIdentified(int generation, std::shared_ptr<RobotCalibration> result, double ms);
    void changed();
    void joinWorker();

    control::MachineController* m_controller;
    control::PoseCamera* m_camera;
    std::unique_ptr<control::CalibrationCollector> m_collector;
    Phase m_phase = Phase::Idle;
    std::vector<CalibrationEntry> m_entries;
    std::optional<RobotCalibration> m_result;
    std::optional<Robot> m_nominal;
    double m_identifyMs = 0.0;
    std::thread m_worker;
    int m_generation = 0;
    bool m_cancel = false;
    struct Plan {
        Robot robot;
        WorkingMode mode;
        double speed_deg_s;
        Pose from;  //!< picks the machine's assembly, as in the planning
    };
    std::optional<Plan> m_plan;
    int m_collected = 0;  //!< samples of the present collection already in the list
};

}  // namespace rrr

Q_DECLARE_METATYPE(rrr::RobotCalibrator::Phase)
