#include "camera_panel.h"

#include "camera_calibration_dialog.h"
#include "camera_image.h"
#include "camera_zero.h"
#include "marker_sheet_dialog.h"
#include "panel_util.h"
#include "robot_model.h"

#include "control/machine_controller.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QVBoxLayout>

namespace rrr {

namespace {

QString ids(const std::vector<int>& list) { return QString::fromStdString(vision::idList(list)); }

}  // namespace

CameraPanel::CameraPanel(CameraFeed* feed, RobotModel* model, control::MachineController* controller, QWidget* parent)
    : QWidget(parent), m_feed(feed), m_model(model), m_controller(controller) {
    setObjectName(QStringLiteral("cameraPanel"));
    auto* column = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);

    auto* setupRow = new QHBoxLayout;
    m_setupEdit = new QLineEdit(this);
    m_setupEdit->setObjectName(QStringLiteral("cameraSetup"));
    m_setupEdit->setReadOnly(true);
    m_setupEdit->setPlaceholderText(tr("camera and markers (JSON)"));
    auto* setupButton = new QPushButton(tr("Choose…"), this);
    setupButton->setObjectName(QStringLiteral("cameraSetupChoose"));
    setupRow->addWidget(m_setupEdit, 1);
    setupRow->addWidget(setupButton);
    form->addRow(tr("Setup:"), setupRow);

    m_kind = new QComboBox(this);
    m_kind->setObjectName(QStringLiteral("cameraSourceKind"));
    m_kind->addItem(tr("Camera"), static_cast<int>(vision::SourceKind::Camera));
    m_kind->addItem(tr("Video file"), static_cast<int>(vision::SourceKind::Video));
    m_kind->addItem(tr("Image folder"), static_cast<int>(vision::SourceKind::Folder));
    form->addRow(tr("Source:"), m_kind);
    auto* locationRow = new QHBoxLayout;
    m_location = new QLineEdit(QStringLiteral("0"), this);
    m_location->setObjectName(QStringLiteral("cameraLocation"));
    m_browse = new QPushButton(tr("Browse…"), this);
    m_browse->setObjectName(QStringLiteral("cameraBrowse"));
    locationRow->addWidget(m_location, 1);
    locationRow->addWidget(m_browse);
    form->addRow(tr("Location:"), locationRow);
    m_loop = new QCheckBox(tr("Loop (files and folders)"), this);
    m_loop->setObjectName(QStringLiteral("cameraLoop"));
    m_loop->setToolTip(tr("Start a video or folder again from its first frame at its end"));
    form->addRow(QString(), m_loop);
    column->addLayout(form);

    auto* buttons = new QHBoxLayout;
    m_start = new QPushButton(tr("Start"), this);
    m_start->setObjectName(QStringLiteral("cameraStart"));
    m_pause = new QPushButton(tr("Pause"), this);
    m_pause->setObjectName(QStringLiteral("cameraPause"));
    m_pause->setCheckable(true);
    m_stop = new QPushButton(tr("Stop"), this);
    m_stop->setObjectName(QStringLiteral("cameraStop"));
    buttons->addWidget(m_start);
    buttons->addWidget(m_pause);
    buttons->addWidget(m_stop);
    buttons->addStretch();
    column->addLayout(buttons);

    m_image = new CameraImageView(this);
    m_image->setObjectName(QStringLiteral("cameraImage"));
    column->addWidget(m_image, 1);

    const auto info = [this](const char* name) {
        auto* l = new QLabel(this);
        l->setObjectName(QLatin1String(name));
        l->setWordWrap(true);
        l->setTextInteractionFlags(Qt::TextSelectableByMouse);
        return l;
    };
    m_pose = info("cameraPose");
    m_error = info("cameraError");
    m_rate = info("cameraRate");
    m_status = info("cameraStatus");
    for (QLabel* l : {m_pose, m_error, m_rate, m_status}) column->addWidget(l);
    auto* averageRow = new QHBoxLayout;
    m_averageFrames = new QSpinBox(this);
    m_averageFrames->setObjectName(QStringLiteral("cameraAverageFrames"));
    m_averageFrames->setRange(1, vision::PoseAverage::kMaxFrames);
    m_averageFrames->setSuffix(tr(" frames"));
    m_averageFrames->setToolTip(tr("While the machine stands still, the pose is averaged over this many of the latest frames; "
                                   "Set zero from camera and calibration samples use the average"));
    averageRow->addWidget(new QLabel(tr("Average:"), this));
    averageRow->addWidget(m_averageFrames);
    averageRow->addStretch();
    column->addLayout(averageRow);
    m_averageLabel = info("cameraAverage");
    column->addWidget(m_averageLabel);

    if (m_controller) {
        m_zero = new QPushButton(tr("Set zero from camera"), this);
        m_zero->setObjectName(QStringLiteral("cameraSetZero"));
        column->addWidget(m_zero);
        connect(m_zero, &QPushButton::clicked, this, [this] { static_cast<void>(setZeroFromCamera()); });
        control::MachineSession* session = m_controller->session();
        connect(session, &control::MachineSession::stateChanged, this, &CameraPanel::updateZero);
        connect(session, &control::MachineSession::machineChanged, this, &CameraPanel::updateZero);
        // Frames taken while the machine moves are of no still pose: the average starts again.
        connect(session, &control::MachineSession::positionChanged, m_feed, &CameraFeed::restartAverage);
        connect(session, &control::MachineSession::stateChanged, this, [this](drive::MachineState state) {
            if (state == drive::MachineState::Run || state == drive::MachineState::Jog || state == drive::MachineState::Home)
                m_feed->restartAverage();
        });
        connect(m_controller, &control::MachineController::zeroFinished, this, [this](const drive::RequestOutcome& outcome) {
            if (!m_zeroPending) return;
            m_zeroPending = false;
            if (outcome.confirmed()) {
                const drive::CrankDegrees& c = m_controller->commanded();
                showMessage(tr("Zero set from the camera: the machine is at %1°, %2°, %3°")
                                .arg(QString::number(c[0], 'f', 3), QString::number(c[1], 'f', 3), QString::number(c[2], 'f', 3)),
                            false);
            } else {
                showMessage(tr("Set zero from camera failed: %1").arg(outcome.detail), true);
            }
        });
    }
    auto* tools = new QHBoxLayout;
    m_calibrate = new QPushButton(tr("Calibrate camera…"), this);
    m_calibrate->setObjectName(QStringLiteral("cameraCalibrate"));
    m_sheets = new QPushButton(tr("Print marker sheets…"), this);
    m_sheets->setObjectName(QStringLiteral("cameraSheets"));
    m_calibrateRobot = new QPushButton(tr("Calibrate robot…"), this);
    m_calibrateRobot->setObjectName(QStringLiteral("cameraCalibrateRobot"));
    m_calibrateRobot->setToolTip(tr("Identify the robot's real geometry from camera samples (Tools → Calibrate robot…)"));
    tools->addWidget(m_calibrate);
    tools->addWidget(m_sheets);
    tools->addWidget(m_calibrateRobot);
    tools->addStretch();
    column->addLayout(tools);
    connect(m_calibrate, &QPushButton::clicked, this, &CameraPanel::showCalibrationDialog);
    connect(m_sheets, &QPushButton::clicked, this, &CameraPanel::showSheetDialog);
    connect(m_calibrateRobot, &QPushButton::clicked, this, &CameraPanel::calibrateRobotRequested);
    m_message = panel::messageLabel(this, QStringLiteral("cameraMessage"));
    column->addWidget(m_message);

    connect(setupButton, &QPushButton::clicked, this, &CameraPanel::chooseSetup);
    connect(m_browse, &QPushButton::clicked, this, &CameraPanel::browse);
    connect(m_kind, &QComboBox::currentIndexChanged, this, [this] {
        const bool camera = kind() == vision::SourceKind::Camera;
        m_browse->setEnabled(!camera);
        m_location->setPlaceholderText(camera ? tr("0, 1, … or /dev/video0")
                                              : kind() == vision::SourceKind::Video ? tr("a video file") : tr("a folder of images"));
        if (camera && m_location->text().contains(QLatin1Char('.'))) m_location->setText(QStringLiteral("0"));
        updateState();
    });
    connect(m_start, &QPushButton::clicked, this, [this] { static_cast<void>(start()); });
    connect(m_pause, &QPushButton::toggled, m_feed, &CameraFeed::setPaused);
    connect(m_stop, &QPushButton::clicked, m_feed, &CameraFeed::stop);
    connect(m_feed, &CameraFeed::frameChanged, this, &CameraPanel::updateFrame);
    connect(m_feed, &CameraFeed::freshnessChanged, this, &CameraPanel::updateZero);
    connect(m_feed, &CameraFeed::phaseChanged, this, &CameraPanel::updateState);
    connect(m_feed, &CameraFeed::waitingChanged, this, &CameraPanel::updateState);
    connect(m_feed, &CameraFeed::averageChanged, this, &CameraPanel::updateAverage);
    connect(m_averageFrames, &QSpinBox::valueChanged, this, [this](int frames) {
        m_feed->setAverageFrames(frames);
        QSettings().setValue(QStringLiteral("camera/averageFrames"), frames);
    });
    connect(m_model, &RobotModel::robotChanged, this, &CameraPanel::updateFrame);
    connect(m_model, &RobotModel::changed, this, &CameraPanel::updateZero);  // the working mode in its tooltip
    m_browse->setEnabled(false);
    // The choices of the last run come back; a setup file that no longer loads says why.
    const QSettings settings;
    const int kindIndex = m_kind->findData(settings.value(QStringLiteral("camera/kind"), 0).toInt());
    if (kindIndex >= 0) m_kind->setCurrentIndex(kindIndex);
    m_location->setText(settings.value(QStringLiteral("camera/location"), m_location->text()).toString());
    m_loop->setChecked(settings.value(QStringLiteral("camera/loop"), false).toBool());
    m_averageFrames->setValue(settings.value(QStringLiteral("camera/averageFrames"), vision::PoseAverage::kDefaultFrames).toInt());
    m_feed->setAverageFrames(m_averageFrames->value());
    const QString lastSetup = settings.value(QStringLiteral("camera/setup")).toString();
    if (m_feed->hasSetup()) {
        m_setupEdit->setText(m_feed->setupPath());
    } else if (!lastSetup.isEmpty()) {
        static_cast<void>(openSetup(lastSetup));
    }
    updateFrame();
    updateState();
    updateAverage();
}

vision::SourceKind CameraPanel::kind() const { return static_cast<vision::SourceKind>(m_kind->currentData().toInt()); }

void CameraPanel::showMessage(const QString& text, bool error) {
    m_message->setStyleSheet(error ? QStringLiteral("color: #b91c1c;") : QStringLiteral("color: #166534;"));
    panel::showMessage(m_message, text);
}

std::optional<QString> CameraPanel::openSetup(const QString& path) {
    if (std::optional<QString> error = m_feed->loadSetup(path)) {
        showMessage(*error, true);
        return error;
    }
    m_setupEdit->setText(m_feed->setupPath());
    m_setupEdit->setToolTip(m_feed->setupPath());
    QSettings().setValue(QStringLiteral("camera/setup"), m_feed->setupPath());
    showMessage({}, false);
    updateState();
    return std::nullopt;
}

std::optional<QString> CameraPanel::reloadSetup(const QString& path) {
    const bool wasActive = m_feed->active();
    if (wasActive) m_feed->stop();
    if (std::optional<QString> why = openSetup(path)) return why;
    return wasActive ? start() : std::nullopt;
}

CameraCalibrationDialog* CameraPanel::showCalibrationDialog() {
    if (!m_calibrationDialog)
        m_calibrationDialog = new CameraCalibrationDialog(m_feed, [this](const QString& path) { return reloadSetup(path); }, this);
    m_calibrationDialog->show();
    m_calibrationDialog->raise();
    m_calibrationDialog->activateWindow();
    return m_calibrationDialog;
}

MarkerSheetDialog* CameraPanel::showSheetDialog() {
    if (!m_sheetDialog) m_sheetDialog = new MarkerSheetDialog(m_feed, m_model, this);
    else if (m_feed->hasSetup() && m_sheetDialog->setupEdit()->text() != m_feed->setupPath())
        static_cast<void>(m_sheetDialog->openSetup(m_feed->setupPath()));  // the dock's setup, as it is now
    m_sheetDialog->show();
    m_sheetDialog->raise();
    m_sheetDialog->activateWindow();
    return m_sheetDialog;
}

void CameraPanel::chooseSetup() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Camera setup"), m_feed->setupPath(),
                                                      tr("Camera setup (*.json);;All files (*)"));
    if (!path.isEmpty()) static_cast<void>(openSetup(path));
}

void CameraPanel::browse() {
    QString path;
    if (kind() == vision::SourceKind::Video) {
        path = QFileDialog::getOpenFileName(this, tr("Video file"), m_location->text(),
                                            tr("Videos (*.avi *.mp4 *.mkv *.mov *.webm);;All files (*)"));
    } else if (kind() == vision::SourceKind::Folder) {
        path = QFileDialog::getExistingDirectory(this, tr("Image folder"), m_location->text());
    }
    if (!path.isEmpty()) m_location->setText(path);
}

void CameraPanel::setSource(vision::SourceKind kind, const QString& location) {
    m_kind->setCurrentIndex(m_kind->findData(static_cast<int>(kind)));
    m_location->setText(location);
}

std::optional<QString> CameraPanel::start() {
    m_pause->setChecked(false);
    const vision::SourceSpec spec{kind(), m_location->text().trimmed().toStdString()};
    if (std::optional<QString> refusal = m_feed->start(spec, m_loop->isChecked())) {
        showMessage(*refusal, true);
        return refusal;
    }
    QSettings settings;
    settings.setValue(QStringLiteral("camera/kind"), static_cast<int>(kind()));
    settings.setValue(QStringLiteral("camera/location"), m_location->text());
    settings.setValue(QStringLiteral("camera/loop"), m_loop->isChecked());
    showMessage({}, false);
    return std::nullopt;
}

std::optional<QString> CameraPanel::setZeroFromCamera() {
    if (!m_controller) return tr("There is no machine.");
    // Pending before the call: a machine may finish setting zero within it.
    m_zeroPending = true;
    showMessage(tr("Setting zero from the camera…"), false);
    if (std::optional<QString> why = CameraZero::apply(*m_controller, *m_feed, m_model->robot(), m_model->workingMode())) {
        m_zeroPending = false;
        showMessage(tr("Set zero from camera refused: %1").arg(*why), true);
        return why;
    }
    return std::nullopt;
}

void CameraPanel::updateFrame() {
    const std::optional<CameraFrame>& frame = m_feed->latest();
    const vision::CameraSetup* setup = m_feed->setup() ? &*m_feed->setup() : nullptr;
    m_image->setFrame(frame ? &*frame : nullptr, setup);
    const QString units = panel::unitsName(m_model->robot());
    if (!frame) {
        m_pose->setText(tr("Measured pose: —"));
        m_error->clear();
        m_rate->clear();
    } else {
        const vision::Measurement& m = frame->measurement;
        if (m.status == vision::MeasureStatus::Ok) {
            const Pose& p = m.platform.pose;
            m_pose->setText(tr("Measured pose: x = %1, y = %2, φ = %3")
                                .arg(panel::lengthText(p.x, units), panel::lengthText(p.y, units), panel::degreesText(p.phi)));
            const vision::PoseError& e = m.platform.error;
            m_error->setText(tr("Error estimate: corners RMS %1 (%2 px), largest %3; σ x %4, y %5, φ %6°")
                                 .arg(panel::lengthText(e.rms, units), QString::number(e.rmsPx, 'f', 2), panel::lengthText(e.max, units),
                                      QString::number(e.sigmaX, 'f', 3), QString::number(e.sigmaY, 'f', 3) + QLatin1Char(' ') + units,
                                      QString::number(radToDeg(e.sigmaPhi), 'f', 4)));
        } else {
            m_pose->setText(tr("Measured pose: — (not measured in this frame)"));
            m_error->clear();
        }
        m_rate->setText(tr("Frame %1: %2 frames/s measured, %3 skipped by the display")
                            .arg(frame->index + 1)
                            .arg(QString::number(frame->rate_hz, 'f', 1))
                            .arg(frame->dropped));
    }
    updateState();
}

void CameraPanel::updateState() {
    using Phase = CameraFeed::Phase;
    const Phase phase = m_feed->phase();
    const bool active = m_feed->active();
    m_start->setEnabled(!active && m_feed->hasSetup());
    m_start->setToolTip(m_feed->hasSetup() ? QString() : tr("Choose a camera setup file first"));
    m_pause->setEnabled(phase == Phase::Running || phase == Phase::Paused);
    m_stop->setEnabled(active);
    m_kind->setEnabled(!active);
    m_location->setEnabled(!active);
    m_browse->setEnabled(!active && kind() != vision::SourceKind::Camera);
    m_loop->setEnabled(!active);

    QString state;
    switch (phase) {
    case Phase::Idle: state = m_feed->hasSetup() ? tr("Not started.") : tr("Choose a setup file, then a source."); break;
    case Phase::Starting:
        state = m_feed->waitingForRelease()
                    ? tr("Waiting for the stopped read of this source to return (at most %1 s)…").arg(m_feed->releaseWait().count() / 1000.0)
                    : tr("Opening the source…");
        break;
    case Phase::Running: state = tr("Running: %1.").arg(m_feed->sourceDescription()); break;
    case Phase::Paused: state = tr("Paused: %1.").arg(m_feed->sourceDescription()); break;
    case Phase::Stopped: state = tr("Stopped."); break;
    case Phase::Ended: state = tr("Ended: %1.").arg(m_feed->message()); break;
    case Phase::Failed: state = tr("Failed: %1").arg(m_feed->message()); break;
    }
    QString markers;
    if (const std::optional<CameraFrame>& frame = m_feed->latest()) {
        const vision::Measurement& m = frame->measurement;
        if (m.status != vision::MeasureStatus::Ok) {
            markers = QString::fromStdString(m.message);
        } else if (m.base.missing.empty() && m.platform.missing.empty()) {
            markers = tr("All markers seen.");
        } else {
            QStringList missing;
            if (!m.base.missing.empty()) missing << tr("base %1").arg(ids(m.base.missing));
            if (!m.platform.missing.empty()) missing << tr("platform %1").arg(ids(m.platform.missing));
            markers = tr("Markers not seen: %1.").arg(missing.join(QStringLiteral("; ")));
        }
    }
    const bool bad = phase == Phase::Failed ||
                     (m_feed->latest() && m_feed->latest()->measurement.status != vision::MeasureStatus::Ok);
    m_status->setText(markers.isEmpty() ? state : state + QLatin1Char('\n') + markers);
    m_status->setStyleSheet(bad ? QStringLiteral("color: #b91c1c;") : QString());
    updateZero();
}

void CameraPanel::updateAverage() {
    const std::optional<vision::AveragedPose> a = m_feed->averagedPose();
    if (!a) {
        m_averageLabel->setText(tr("Averaged pose: — (no measured frame since the machine last moved)"));
    } else {
        const QString units = panel::unitsName(m_model->robot());
        const vision::AverageCheck check = m_feed->averageCheck(m_model->robot().size(), m_model->robot().units());
        QString text = tr("Averaged over %1 of %2 frames while the machine stands still: x = %3, y = %4, φ = %5; σ x %6, y %7, φ %8°")
                           .arg(a->frames)
                           .arg(m_feed->averageFrames())
                           .arg(panel::lengthText(a->pose.x, units), panel::lengthText(a->pose.y, units), panel::degreesText(a->pose.phi),
                                QString::number(a->sigmaX, 'f', 3), QString::number(a->sigmaY, 'f', 3) + QLatin1Char(' ') + units,
                                QString::number(radToDeg(a->sigmaPhi), 'f', 4));
        if (check.verdict == vision::AverageVerdict::TooUncertain) text += QLatin1Char('\n') + QString::fromStdString(check.message);
        m_averageLabel->setText(text);
    }
    updateZero();
}

void CameraPanel::updateZero() {
    if (!m_zero) return;
    const std::optional<QString> why = CameraZero::unavailable(*m_controller, *m_feed, m_model->robot());
    m_zero->setEnabled(!why);
    m_zero->setToolTip(why ? tr("Not now: %1").arg(*why)
                           : tr("Solve the averaged pose in the model's working mode (%1) and declare those cranks "
                                "the machine's present position")
                                 .arg(QString::fromStdString(m_model->workingMode().toString())));
}

}  // namespace rrr
