#include "path_run_panel.h"


#include "path_player.h"

#include "motion/path_pauses.h"

#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

#include <cmath>

namespace rrr {

namespace {
constexpr int kBarSteps = 1000;  // the progress bar counts thousandths of the run
}  // namespace

PathRunPanel::PathRunPanel(PathModel* path, PausedRun* run, PathPlayer* player, QWidget* parent)
    : QWidget(parent), m_path(path), m_controller(run->controller()), m_pausedRun(run), m_player(player) {
    setObjectName(QStringLiteral("pathRunPanel"));
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    auto* box = new QGroupBox(tr("Run on machine"), this);
    auto* layout = new QVBoxLayout(box);
    outer->addWidget(box);

    m_run = new QPushButton(tr("Run on machine"), box);
    m_run->setObjectName(QStringLiteral("runOnMachine"));
    m_run->setToolTip(tr("Moves the machine to the path's start along a checked crank path, then runs the "
                         "timed path (the Machine dock's connection, limits and E-stop)"));
    m_hold = new QPushButton(tr("Hold"), box);
    m_hold->setObjectName(QStringLiteral("runHold"));
    m_resume = new QPushButton(tr("Resume"), box);
    m_resume->setObjectName(QStringLiteral("runResume"));
    m_cancel = new QPushButton(tr("Cancel"), box);
    m_cancel->setObjectName(QStringLiteral("runCancel"));
    m_cancel->setToolTip(tr("Decelerates and drops the rest of the run"));
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(m_run, 1);
    buttons->addWidget(m_hold);
    buttons->addWidget(m_resume);
    buttons->addWidget(m_cancel);
    layout->addLayout(buttons);

    m_bar = new QProgressBar(box);
    m_bar->setObjectName(QStringLiteral("runProgress"));
    m_bar->setRange(0, kBarSteps);
    m_bar->setValue(0);
    m_bar->setTextVisible(false);
    layout->addWidget(m_bar);
    m_progress = new QLabel(box);
    m_progress->setObjectName(QStringLiteral("runProgressText"));
    m_progress->setWordWrap(true);
    layout->addWidget(m_progress);
    m_readiness = new QLabel(box);
    m_readiness->setObjectName(QStringLiteral("runReadiness"));
    m_readiness->setWordWrap(true);
    layout->addWidget(m_readiness);
    m_message = new QLabel(box);
    m_message->setObjectName(QStringLiteral("runMessage"));
    m_message->setWordWrap(true);
    m_message->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_message->hide();
    layout->addWidget(m_message);

    connect(m_run, &QPushButton::clicked, this, &PathRunPanel::run);
    connect(m_hold, &QPushButton::clicked, this, &PathRunPanel::hold);
    connect(m_resume, &QPushButton::clicked, this, &PathRunPanel::resume);
    connect(m_cancel, &QPushButton::clicked, this, &PathRunPanel::cancel);

    using control::MachineController;
    using control::MachineSession;
    connect(m_pausedRun, &PausedRun::progress, this, &PathRunPanel::onProgress);
    connect(m_pausedRun, &PausedRun::finished, this, &PathRunPanel::onFinished);
    connect(m_pausedRun, &PausedRun::paused, this, &PathRunPanel::onPaused);
    for (auto signal : {&MachineController::estopChanged, &MachineController::zeroedChanged}) {
        connect(m_controller, signal, this, &PathRunPanel::updateState);
    }
    connect(m_controller, &MachineController::motionFinished, this, &PathRunPanel::updateState);
    connect(m_controller->session(), &MachineSession::stateChanged, this, &PathRunPanel::updateState);
    connect(m_controller->session(), &MachineSession::machineChanged, this, &PathRunPanel::updateState);
    connect(m_path, &PathModel::changed, this, [this] {
        m_followsPath = false;
        updateState();
    });
    updateState();
}

std::optional<QString> PathRunPanel::whyNotReady() const {
    if (m_controller->running() || m_pausedRun->phase() != PausedRun::Phase::Idle) return tr("A run is in progress.");
    if (const drive::Refused why = m_controller->mayRunPath()) {
        QString text = why->text;
        if (!text.isEmpty()) text[0] = text[0].toUpper();
        return text + QLatin1Char('.');
    }
    switch (m_path->state()) {
    case PathState::Empty: return tr("There is no path to run.");
    case PathState::Invalid: return tr("The path has no trajectory: %1").arg(m_path->error());
    case PathState::Fails: return tr("The path fails its check, so it is not run: %1").arg(m_path->failureText());
    case PathState::Ok: break;
    }
    if (!m_path->hasTrajectory()) return tr("The path has no trajectory.");
    return std::nullopt;
}

void PathRunPanel::run() {
    if (const std::optional<QString> why = whyNotReady()) {
        showMessage(tr("Run refused: %1").arg(*why), true);
        return;
    }
    // The path is the tool point's: it runs on the robot seen from the tool (same cranks).
    const Robot& robot = m_path->pathRobot();
    if (const drive::Refused why = m_pausedRun->start(robot, *m_path->path(), m_path->samples())) {
        showMessage(tr("Run refused: %1").arg(why->text), true);
        updateState();
        return;
    }
    m_followsPath = true;
    // The animation gives way to the machine: the player's time becomes the run's.
    if (m_player) m_player->pause();
    m_path->robotModel()->clearTrace();
    showMessage(QString(), false);
    updateState();
    emit runStarted();
}

void PathRunPanel::hold() { m_controller->hold(); }

void PathRunPanel::resume() {
    if (m_pausedRun->phase() != PausedRun::Phase::Paused) return m_controller->resume();
    if (const drive::Refused why = m_pausedRun->resume()) {
        showMessage(tr("Resume refused: %1").arg(why->text), true);
    } else {
        showMessage(QString(), false);
    }
    updateState();
}

void PathRunPanel::cancel() { m_pausedRun->cancel(); }

void PathRunPanel::onPaused(int line) {
    showMessage(tr("Paused at the program pause (M0/M1) on line %1: the machine is idle there with the pen up. "
                   "Resume goes on; Cancel or the E-stop end the run.")
                    .arg(line),
                false);
    emit resultShown(m_message->text());
    updateState();
}

void PathRunPanel::onProgress(const control::RunProgress& p) {
    using Phase = control::RunProgress::Phase;
    if (p.phase == Phase::Approach) {
        m_bar->setValue(0);
        m_progress->setText(tr("Moving to the path's start…"));
    } else {
        m_bar->setValue(static_cast<int>(std::lround(std::clamp(p.fraction, 0.0, 1.0) * kBarSteps)));
        QString text = tr("Segment %1 of %2 · %3 s of %4 s")
                           .arg(p.segment)
                           .arg(p.segments)
                           .arg(p.t_s, 0, 'f', 2)
                           .arg(p.duration_s, 0, 'f', 2);
        if (p.pathSegment >= 0) text += tr(" · path segment %1").arg(p.pathSegment + 1);
        if (p.sourceLine > 0) text += tr(", line %1").arg(p.sourceLine);
        m_progress->setText(text);
        if (m_player && m_followsPath && m_path->hasTrajectory()) m_player->seek(p.t_s);
    }
    updateState();
}

void PathRunPanel::onFinished(const drive::MotionOutcome& outcome, const control::RunProgress& at) {
    using drive::MotionEnd;
    if (outcome.done()) {
        m_bar->setValue(kBarSteps);
        if (m_player && m_followsPath && m_path->hasTrajectory()) m_player->seek(at.t_s);
        showMessage(tr("Run done: the machine is idle at the path's last point (%1 s, %2 segments).")
                        .arg(at.t_s, 0, 'f', 2)
                        .arg(at.segments),
                    false);
        emit resultShown(m_message->text());
    } else {
        QString how;
        switch (outcome.end) {
        case MotionEnd::Cancelled: how = tr("Run cancelled"); break;
        case MotionEnd::Stopped: how = tr("Run stopped"); break;
        case MotionEnd::Aborted: how = tr("Run aborted"); break;
        case MotionEnd::Lost: how = tr("Run lost"); break;
        case MotionEnd::Done: break;
        }
        const QString detail = outcome.detail.isEmpty() ? tr("no reason given") : outcome.detail;
        showMessage(tr("%1: %2").arg(how, detail), outcome.end != MotionEnd::Cancelled);
        emit resultShown(m_message->text());
    }
    m_followsPath = false;
    updateState();
}

void PathRunPanel::updateState() {
    const bool paused = m_pausedRun->phase() == PausedRun::Phase::Paused;
    const bool running = m_controller->running() || paused;
    const std::optional<QString> why = whyNotReady();
    m_run->setEnabled(!why);
    const drive::Machine* m = m_controller->machine();
    const bool held = m->state() == drive::MachineState::Hold;
    m_hold->setEnabled(running && !held && !paused);
    m_resume->setEnabled(running && (held || paused) && !m_controller->estopLatched());
    m_cancel->setEnabled(running);
    if (paused) {
        m_readiness->setText(tr("Paused at line %1: Resume goes on, Cancel ends the run.").arg(m_pausedRun->pauseLine()));
    } else if (running) {
        m_readiness->setText(held ? tr("Held: Resume goes on, Cancel drops the rest.") : QString());
    } else if (why) {
        m_readiness->setText(*why);
    } else {
        const int pauses = m_path->path() ? pauseCount(*m_path->path()) : 0;
        m_readiness->setText(pauses > 0 ? tr("Ready: %1 s on %2; the run pauses at each M0/M1 (%3 in the path).")
                                              .arg(m_path->duration(), 0, 'f', 2)
                                              .arg(m->description())
                                              .arg(pauses)
                                        : tr("Ready: %1 s on %2.").arg(m_path->duration(), 0, 'f', 2).arg(m->description()));
    }
    m_readiness->setStyleSheet(!running && why ? QStringLiteral("color: #6b7280;") : QString());
    m_readiness->setVisible(!m_readiness->text().isEmpty());
    m_progress->setVisible(running || !m_progress->text().isEmpty());
}

void PathRunPanel::showMessage(const QString& text, bool isError) {
    m_message->setStyleSheet(isError ? QStringLiteral("color: #b00000; font-weight: bold;") : QStringLiteral("color: #15803d;"));
    m_message->setText(text);
    m_message->setVisible(!text.isEmpty());
}

}  // namespace rrr
