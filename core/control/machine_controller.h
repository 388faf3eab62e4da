#pragma once
//! The one place where machine behaviour lives, for the studio and for `rrr` alike: the
//! E-stop latch, the commanded crank positions, step and held jogs, absolute moves, follow,
//! set zero and the "not zeroed" guard. A QObject without widgets; every call returns at
//! once and every refusal is typed.
//!
//! Commanded positions: the controller keeps the crank angles it was asked for in exact
//! degrees; every step target is round(commanded × steps per degree) (through
//! MotorSettings::stepsForDegrees), so small jogs accumulate instead of rounding away.
//! Whenever the machine is idle and reports steps that the commanded angles do not round
//! to (a cancelled jog, an alarm, a reset, another program), the reported position wins.
//! Between runs the commanded angles are kept per machine (MachineMemoryStore) and used
//! again only while the machine still reports the steps they were saved with.

#include "control/machine_memory.h"
#include "control/machine_session.h"
#include "drive/clock_timer.h"
#include "drive/motion_outcome.h"

#include "motion/path.h"
#include "motion/trajectory.h"

#include "kinematics/jacobian.h"
#include "kinematics/robot.h"
#include "kinematics/types.h"

#include <QObject>

#include <optional>
#include <vector>

namespace rrr::control {

//! Where a path run is.
struct RunProgress {
    enum class Phase {
        Approach,  //!< the checked move from the machine's position to the path's start
        Running,   //!< the timed trajectory
        Finished,  //!< runFinished says how
    };
    Phase phase = Phase::Approach;
    int segment = 0;   //!< run segments reached (0..segments)
    int segments = 0;  //!< run segments in all (knots − 1)
    double t_s = 0.0;         //!< trajectory time reached [s]
    double duration_s = 0.0;  //!< [s]
    double fraction = 0.0;    //!< t_s / duration_s
    int pathSegment = -1;     //!< the path segment there (0-based), -1 before the run
    int sourceLine = 0;       //!< its source line (G-code, CSV), 0 when none
};

//! Follow turned on or off, and why when the controller ended it.
struct FollowChange {
    enum class Kind {
        On,     //!< setFollow(true)
        Off,    //!< setFollow(false)
        Ended,  //!< the controller ended it: the machine lost, a path run, a refused move, the E-stop
    };
    Kind kind = Kind::Off;
    QString why;  //!< Ended: what ended it (translated); empty otherwise
    bool on() const { return kind == Kind::On; }
};

//! How a path is run.
struct RunOptions {
    //! Length of the machine's linear segments [s] (drive/crank_run.h).
    double segment_s = drive::kRunSegment_s;
    //! Crank speed of the move to the path's start [°/s]; 0: the slowest motor's limit.
    double approachSpeed_deg_s = 0.0;
};

//! A path's trajectory as the machine will take it: the samples' cranks in degrees on the
//! turns that start at `start`, resampled into segments of whole steps (drive/crank_run.h),
//! with what names a place in it (each sample's path segment, each segment's source line
//! and pen line).
struct PlannedRun {
    drive::CrankRun run;
    std::vector<int> sampleSegment;  //!< path segment of each sample
    std::vector<int> segmentLine;    //!< source line of each path segment
    std::vector<int> segmentPenLine; //!< source line of the pen command of each path segment
};

//! The planned run, or why the trajectory cannot be run as it is.
struct RunPlanning {
    std::optional<PlannedRun> plan;
    drive::Refused refusal;  //!< set when `plan` is not
};

//! Plans the run of `samples` (of `path`) for motors `motors`, the first sample's cranks
//! at `start` [°] and the rest continuous from there: refused for fewer than two samples,
//! a segment length not in (0, 10] s, an unsolved sample, samples not in time order or
//! not finite, a path that moves no motor a step, or a knot beyond a soft limit. Pure: no
//! machine, no controller state.
[[nodiscard]] RunPlanning planRun(const Path& path, const std::vector<TrajectorySample>& samples,
                                  const drive::CrankDegrees& start, const drive::MotorSet& motors, double segment_s);

class MachineController : public QObject {
    Q_OBJECT
public:
    //! `memory` nullopt: nothing is kept between runs (tests, the simulated machine).
    MachineController(MachineSession* session, std::optional<MachineMemoryStore> memory, QObject* parent = nullptr);
    ~MachineController() override;

    MachineSession* session() const { return m_session; }
    drive::Machine* machine() const { return m_session->machine(); }

    //! Latched by emergencyStop() until clearEstop(), across reconnects (and, for a
    //! remembered machine, across runs): every motion request is refused meanwhile.
    bool estopLatched() const { return m_estop; }
    //! False once the machine's position is unknown (fresh boot on connect, reset banner,
    //! hard-limit alarm) until Set zero or homing: absolute moves are refused meanwhile.
    bool zeroed() const { return m_zeroed; }
    //! Commanded crank angles [°], absolute and multi-turn (meaningful while connected).
    const drive::CrankDegrees& commanded() const { return m_commanded; }
    //! Step targets of the commanded angles.
    drive::Steps commandedSteps() const;
    //! A step jog, move or held jog requested here is in progress.
    bool busy() const;
    //! Anything that can move the motors is under way: a jog, move or run (its approach
    //! included), follow, the machine itself in motion, hold or homing, or a procedure that
    //! claimed the machine (a collection, between its moves too). While it is, Esc is the
    //! studio's E-stop before anything else.
    bool driving() const;
    //! A procedure that drives the machine over several moves (a calibration collection)
    //! claims it from its start to its end, so that it counts as driving() between moves.
    void claim(const QObject* procedure);
    void release(const QObject* procedure);

    //! Step jog of one motor by `delta_deg` [°] from the commanded angle. While a step jog
    //! is still running the request is added to it (so quick clicks all count).
    [[nodiscard]] drive::Refused jogBy(int motor, double delta_deg, double speed_deg_s);
    //! Step jog of exactly one motor step in `direction` (±1) of the crank.
    [[nodiscard]] drive::Refused jogOneStep(int motor, int direction, double speed_deg_s);
    //! Held jog: runs until releaseHeldJog(), at the soft limit at the latest. Pressing
    //! again while the previous one still decelerates restarts it once it has stopped.
    [[nodiscard]] drive::Refused startHeldJog(int motor, int direction, double speed_deg_s);
    void releaseHeldJog();
    //! Absolute coordinated move to multi-turn crank angles [°]; refused while not zeroed.
    [[nodiscard]] drive::Refused moveTo(const drive::CrankDegrees& deg, double speed_deg_s);
    //! Coordinated move by `delta` [°] from the commanded angles; allowed while not zeroed
    //! (it is how the machine is brought to a known pose).
    [[nodiscard]] drive::Refused moveBy(const drive::CrankDegrees& delta, double speed_deg_s);
    //! Absolute move to model crank angles [rad] (modulo a turn): each motor takes the
    //! turn nearest its commanded angle, inside its soft limits when possible.
    [[nodiscard]] drive::Refused moveToCranks(const Cranks& cranks, double speed_deg_s);
    //! The multi-turn angles [°] moveToCranks() would command.
    drive::CrankDegrees nearestTurn(const Cranks& cranks) const;

    //! The configuration of the commanded cranks nearest `hint` (the model's pose, say),
    //! in working mode `mode` when given; nullopt when they do not assemble the robot so.
    std::optional<Configuration> presentConfiguration(const Robot& robot, const Pose& hint,
                                                      std::optional<WorkingMode> mode = std::nullopt) const;
    //! Every configuration the commanded cranks assemble the robot in (in working mode `mode`
    //! when given), with the commanded multi-turn crank angles.
    std::vector<Configuration> presentConfigurations(const Robot& robot, std::optional<WorkingMode> mode = std::nullopt) const;
    //! Absolute move to model cranks like moveToCranks(), but first the crank path the
    //! machine will take is checked (motion/crank_move.h): refused, with where along the
    //! move and why, when it loses the assembly branch, comes within the type II threshold,
    //! changes working mode or leaves the soft limits. `hint` picks the present assembly.
    //! `ends`, when given, gets the configuration the checked path ends in (a move started).
    [[nodiscard]] drive::Refused moveAlong(const Robot& robot, const Pose& hint, const Cranks& cranks, double speed_deg_s,
                                    Configuration* ends = nullptr);
    //! Platform move to `target` in the present working mode, checked the same way along
    //! the crank path (motion/pose_move.h).
    [[nodiscard]] drive::Refused movePlatform(const Robot& robot, const Pose& hint, const Pose& target, double speed_deg_s);

    //! Runs a timed path (samples from motion/trajectory.h, in the path's working mode):
    //! refused while the E-stop is latched, the machine is not zeroed or busy, or when a
    //! sample is unsolved. When the machine is not at the path's first point, a move there
    //! comes first, checked as moveAlong() and required to arrive at the path's first pose,
    //! with the pen up (lifted and settled before the motors turn, on every backend);
    //! then the trajectory runs in joint space (each motor on the turn nearest its commanded
    //! angle, kept along the run). runProgress reports it and runFinished ends it exactly
    //! once; Done only when the machine is idle at the last sample's steps, and then the
    //! commanded angles are the last sample's cranks. Every run ends with the pen up: one
    //! that ends otherwise while the machine cannot confirm it (link lost, port failed)
    //! says so in the outcome (MotionOutcome::penUnknown).
    [[nodiscard]] drive::Refused runPath(const Robot& robot, const Path& path, const std::vector<TrajectorySample>& samples,
                                  const RunOptions& options = {});
    //! Why runPath() would be refused now whatever the path (E-stop, not connected, not
    //! zeroed, busy, in alarm or hold), or nullopt when a checked path may run.
    [[nodiscard]] drive::Refused mayRunPath() const;
    //! Stops a run short: during the trajectory the machine decelerates and drops the rest
    //! (it ends Cancelled once stopped); during the move to the start, that move completes
    //! and the trajectory does not start. Hold and resume pause a run as they do a move.
    void cancelRun();
    //! A run (its approach included) is in progress.
    bool running() const { return m_run.has_value(); }

    //! Follow: the machine goes to every cranks given to follow() (the latest wins, at
    //! most 10 moves a second), each move checked as moveAlong(), until setFollow(false)
    //! or a refusal, which turns it off.
    void setFollow(bool on);
    bool following() const { return m_follow; }
    void follow(const Robot& robot, const Pose& pose, const Cranks& cranks, double speed_deg_s);

    //! Declares the present physical position to be `deg` [°]; zeroFinished ends it.
    [[nodiscard]] drive::Refused setZero(const drive::CrankDegrees& deg);
    //! Starts a machine that can (the simulation, Machine::firstStart()) afresh: what is
    //! kept of it is forgotten, the E-stop latch ends and it stands at its first-start
    //! cranks, zeroed, as on its first start. Refused for hardware and while moving.
    [[nodiscard]] drive::Refused startAfresh();
    //! The thesis home cranks (9°, 115°, 235°).
    static drive::CrankDegrees homeCranks() { return drive::kHomeCranks_deg; }

    //! Stops everything and latches the E-stop; emergencyStopFinished says when the
    //! controller confirmed.
    void emergencyStop();
    //! Ends the latch; the position is re-read (an alarm still needs Unlock).
    void clearEstop();

    void hold();
    void resume();
    void reset();
    void unlock();
    void home();

signals:
    void estopChanged(bool latched);
    void zeroedChanged(bool zeroed);
    void commandedChanged();
    //! A motion requested here ended (a coalesced step jog ends once, at its last target).
    void motionFinished(const rrr::drive::MotionOutcome& outcome);
    //! Follow was switched off; `why` empty when by the user.
    void followChanged(const rrr::control::FollowChange& change);
    void zeroFinished(const rrr::drive::RequestOutcome& outcome);
    void emergencyStopFinished(const rrr::drive::RequestOutcome& outcome);
    void runProgress(const rrr::control::RunProgress& progress);
    //! A run ended; `at` says where (the segment and source line refused or reached).
    void runFinished(const rrr::drive::MotionOutcome& outcome, const rrr::control::RunProgress& at);
    //! Something the user should read (not an error of the machine's own).
    void notice(const rrr::drive::Notice& notice);
    //! A request made here was refused (`request`: "jog", "move", "run", ... for a log);
    //! the caller has the refusal too. Nested requests are reported once, by the outer one.
    void refused(const QString& request, const rrr::drive::Refusal& refusal);

private:
    enum class Request { None, StepJog, HeldJog, Move, RunApproach, Run };
    //! Runs the request `body` and reports its refusal (refused()) when it is the outer one.
    template <class Body> drive::Refused reported(const char* request, Body&& body);
    [[nodiscard]] drive::Refused jogByNow(int motor, double delta_deg, double speed_deg_s);
    [[nodiscard]] drive::Refused jogOneStepNow(int motor, int direction, double speed_deg_s);
    [[nodiscard]] drive::Refused startHeldJogNow(int motor, int direction, double speed_deg_s);
    [[nodiscard]] drive::Refused moveToCranksNow(const Cranks& cranks, double speed_deg_s);
    [[nodiscard]] drive::Refused moveAlongNow(const Robot& robot, const Pose& hint, const Cranks& cranks, double speed_deg_s,
                                       Configuration* ends);
    [[nodiscard]] drive::Refused movePlatformNow(const Robot& robot, const Pose& hint, const Pose& target, double speed_deg_s);
    [[nodiscard]] drive::Refused runPathNow(const Robot& robot, const Path& path, const std::vector<TrajectorySample>& samples,
                                     const RunOptions& options);
    [[nodiscard]] drive::Refused setZeroNow(const drive::CrankDegrees& deg);
    [[nodiscard]] drive::Refused startAfreshNow();
    //! The first start of a machine that has one (nothing kept of it): at its first-start
    //! cranks, zeroed; false when it cannot take that position.
    bool firstStart(drive::CrankDegrees& commanded, bool& zeroed);
    [[nodiscard]] drive::Refused mayMove(bool absolute) const;
    [[nodiscard]] drive::Refused startStepJog(int motor, double newCommanded, double speed_deg_s);
    [[nodiscard]] drive::Refused startMove(const drive::CrankDegrees& deg, double speed_deg_s, bool absolute, drive::PenTravel pen = drive::PenTravel::Keep);
    //! Soft limits as crank-angle limits [rad] for the move checks.
    std::array<std::array<double, 3>, 2> crankLimits() const;
    void attach();
    void onConnected();
    void onStateChanged(drive::MachineState state);
    void onPositionChanged();
    void onMotionFinished(const drive::MotionOutcome& outcome);
    void onPositionLost(const QString& why);
    void setZeroed(bool zeroed);
    void setCommanded(const drive::CrankDegrees& deg);
    void syncToReported();
    void remember();
    void followTick();
    void startRunNow();
    void onRunProgress(int knot);
    RunProgress progressAt(int knot, RunProgress::Phase phase) const;
    void finishRun(const drive::MotionOutcome& outcome);
    //! The source line of the pen command before the run segment after `knot`, 0 when none.
    int penLineAfter(int knot) const;

    MachineSession* m_session;
    std::optional<MachineMemoryStore> m_memory;
    bool m_estop = false;
    bool m_estopping = false;  //!< inside emergencyStop(): a run ending now ends by it
    int m_requestDepth = 0;    //!< requests in progress (reported() nests)
    bool m_zeroed = true;
    bool m_connected = false;
    drive::CrankDegrees m_commanded{};
    Request m_request = Request::None;
    double m_stepSpeed = 0.0;
    struct HeldRestart {
        int motor, direction;
        double speed;
    };
    std::optional<HeldRestart> m_heldRestart;
    bool m_heldReleased = false;
    std::optional<drive::CrankDegrees> m_zeroPending;
    bool m_follow = false;
    std::vector<const QObject*> m_claims;  //!< procedures driving the machine (claim())
    struct FollowTarget {
        Robot robot;
        Pose pose;
        Cranks cranks;
    };
    std::optional<FollowTarget> m_followTarget;
    double m_followSpeed = 10.0;
    drive::ClockTimer m_followTimer;
    struct RunPlan : PlannedRun {
        bool cancelled = false;
        RunProgress last;
    };
    std::optional<RunPlan> m_run;
};

}  // namespace rrr::control
