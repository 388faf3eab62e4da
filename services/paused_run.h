#pragma once
//! A studio path run that holds at the path's program pauses (G-code M0/M1): the timed path
//! is cut there (motion/path_pauses.h) and the MachineController runs each piece in turn, the
//! first with its approach move, the others from where the last one stopped. Between pieces
//! the run is Paused — the machine idle at the pause's point, the pen up, as every run ends —
//! until resume() runs the next piece; cancel() or the E-stop end it there. A path without
//! pauses is one piece: the controller's own run. `rrr run` does not stop at pauses. QtCore
//! over the drive, no widgets.

#include "control/machine_controller.h"
#include "motion/path_pauses.h"

#include <QObject>

#include <optional>
#include <vector>

namespace rrr {

class PausedRun : public QObject {
    Q_OBJECT
public:
    enum class Phase {
        Idle,     //!< no run
        Running,  //!< the controller runs a piece (its approach included)
        Paused,   //!< at a pause, waiting for resume() or cancel()
    };

    //! Runs through `controller` (not owned).
    explicit PausedRun(control::MachineController* controller, QObject* parent = nullptr);

    control::MachineController* controller() const { return m_controller; }
    Phase phase() const { return m_phase; }
    //! The source line of the pause held at (Paused), else 0.
    int pauseLine() const { return m_phase == Phase::Paused ? m_pieces[m_next].pauseBeforeLine : 0; }
    //! The pieces of the run under way (one more than its pauses after the first move).
    int pieceCount() const { return static_cast<int>(m_pieces.size()); }

    //! Starts a run of `path` with its `samples` on `robot`; refused as runPath() is. A pause
    //! before the first move holds before anything moves.
    [[nodiscard]] drive::Refused start(const Robot& robot, const Path& path, const std::vector<TrajectorySample>& samples);
    //! Paused: runs the next piece (refused as runPath() is, the run still paused then).
    [[nodiscard]] drive::Refused resume();
    //! Ends the run: a piece running is cancelled by the controller; paused, it ends at once.
    void cancel();

signals:
    //! start() took the run (the machine moves, or holds at a first pause).
    void started();
    //! Where the run is, in the whole path's time and segments.
    void progress(const rrr::control::RunProgress& progress);
    //! The run reached the pause on source line `line` and holds there.
    void paused(int line);
    //! The run ended (done after its last piece, or how a piece or the pause ended), `at`
    //! in the whole path's time and segments.
    void finished(const rrr::drive::MotionOutcome& outcome, const rrr::control::RunProgress& at);

private:
    drive::Refused runNext();
    void onProgress(const control::RunProgress& p);
    void onFinished(const drive::MotionOutcome& outcome, const control::RunProgress& at);
    void onEstop(bool latched);
    //! A piece's progress as the whole run's.
    control::RunProgress whole(control::RunProgress p) const;
    void end(const drive::MotionOutcome& outcome, const control::RunProgress& at);

    control::MachineController* m_controller;
    Phase m_phase = Phase::Idle;
    Robot m_robot = Robot::thesis();
    std::vector<PathPiece> m_pieces;
    double m_duration_s = 0.0;
    int m_segments = 0;       // the whole path's
    std::size_t m_next = 0;   // the piece to run next (Paused) or running now + 1
    bool m_ours = false;      // the controller's run under way is one of our pieces
    control::RunProgress m_last;
};

}  // namespace rrr
