#pragma once
//! Run on machine, in the Path dock: sends the path model's checked trajectory to the
//! machine through the MachineController (the Machine dock's), which moves the machine to
//! the path's start along a checked crank path first and then streams the run — the same
//! call `rrr run` makes. Shows whether a run may start and why not, the progress (segment,
//! time, source line), Hold / Resume / Cancel, and how the run ended. A path's program pauses
//! (M0/M1) pause the run there (PausedRun): Resume goes on, Cancel or the E-stop end it.
//! Layout and wiring only: every rule is the controller's or PausedRun's, every call returns
//! at once.

#include "path_model.h"
#include "paused_run.h"

#include "control/machine_controller.h"

#include <QWidget>

class QLabel;
class QProgressBar;
class QPushButton;

namespace rrr {

class PathPlayer;

class PathRunPanel : public QWidget {
    Q_OBJECT
public:
    //! Runs `path` through `run` (and its controller). `player` (optional) follows the run:
    //! its time is the run's, so the robot, the timeline cursor and the trace go along with
    //! the machine. Owns none of them; the run's ink is RunInk's (services/run_ink.h).
    PathRunPanel(PathModel* path, PausedRun* run, PathPlayer* player = nullptr, QWidget* parent = nullptr);

    //! Enabled only when the machine may take a run (connected, zeroed, idle, no E-stop)
    //! and the path passes its check.
    QPushButton* runButton() const { return m_run; }
    QPushButton* holdButton() const { return m_hold; }
    QPushButton* resumeButton() const { return m_resume; }
    QPushButton* cancelButton() const { return m_cancel; }
    QProgressBar* progressBar() const { return m_bar; }
    //! "Segment 12 of 150 · 0.24 s of 3.10 s · line 4", or the move to the start.
    QLabel* progressLabel() const { return m_progress; }
    //! Why a run cannot start now, or that it can.
    QLabel* readinessLabel() const { return m_readiness; }
    //! The last refusal or the end of the last run.
    QLabel* messageLabel() const { return m_message; }
    //! The run under way, which holds at the path's pauses.
    PausedRun* pausedRun() const { return m_pausedRun; }

    //! Why a run cannot start now (translated), or nullopt.
    [[nodiscard]] std::optional<QString> whyNotReady() const;

public slots:
    //! Starts the run; a refusal is shown in the message label.
    void run();
    void hold();
    void resume();
    void cancel();

signals:
    //! A run was accepted by the controller (the machine moves to the start or runs).
    void runStarted();
    //! A run ended: what the message line says of it (for the status bar).
    void resultShown(const QString& text);

private:
    void updateState();
    void onProgress(const control::RunProgress& p);
    void onFinished(const drive::MotionOutcome& outcome, const control::RunProgress& at);
    void onPaused(int line);
    void showMessage(const QString& text, bool isError);

    PathModel* m_path;
    control::MachineController* m_controller;
    PausedRun* m_pausedRun;
    PathPlayer* m_player;
    QPushButton* m_run;
    QPushButton* m_hold;
    QPushButton* m_resume;
    QPushButton* m_cancel;
    QProgressBar* m_bar;
    QLabel* m_progress;
    QLabel* m_readiness;
    QLabel* m_message;
    //! The run in progress was started from the path model's present trajectory (a path
    //! changed meanwhile is no longer the one the machine follows).
    bool m_followsPath = false;
};

}  // namespace rrr
