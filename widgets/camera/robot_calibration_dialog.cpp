#include "robot_calibration_dialog.h"

#include "camera_feed.h"
#include "feed_pose_camera.h"
#include "panel_util.h"
#include "robot_model.h"

#include "control/machine_session.h"
#include "kinematics/inverse.h"
#include "vision/view_check.h"

#include <QCloseEvent>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace rrr {

namespace {

QTableWidgetItem* cell(const QString& text) {
    auto* item = new QTableWidgetItem(text);
    item->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    return item;
}

QString number(double v, int decimals) { return QString::number(v + 0.0, 'f', decimals); }

}  // namespace

RobotCalibrationDialog::RobotCalibrationDialog(RobotModel* model, control::MachineController* controller, CameraFeed* feed,
                                               control::PoseCamera* camera, QWidget* parent)
    : QDialog(parent), m_model(model), m_controller(controller), m_feed(feed) {
    setObjectName(QStringLiteral("robotCalibrationDialog"));
    setWindowTitle(tr("Calibrate robot"));
    if (!camera && m_feed) {
        m_feedCamera = std::make_unique<FeedPoseCamera>(m_feed);
        m_feedCamera->setRobotSize(m_model->robot().size(), m_model->robot().units());
        camera = m_feedCamera.get();
    }
    m_hasCamera = camera != nullptr;
    m_calibrator = std::make_unique<RobotCalibrator>(m_controller, camera);

    auto* column = new QVBoxLayout(this);
    m_info = new QLabel(this);
    m_info->setObjectName(QStringLiteral("calibrationInfo"));
    m_info->setWordWrap(true);
    column->addWidget(m_info);

    auto* splitter = new QSplitter(Qt::Vertical, this);
    column->addWidget(splitter, 1);
    buildSamplesBox(splitter);
    buildIdentificationBox(splitter);

    m_message = panel::messageLabel(this, QStringLiteral("calibrationMessage"));
    column->addWidget(m_message);
    column->addLayout(buildCloseRow());

    wireButtons();
    wireCalibrator();
    wireMachine();

    fillTable();
    fillReport();
    updateState();
    resize(900, 760);
}

// The samples: their table, the buttons that take, remove, load and save them, and the
// automatic collection's row.
void RobotCalibrationDialog::buildSamplesBox(QSplitter* splitter) {
    auto* samplesBox = new QGroupBox(tr("Samples"), splitter);
    auto* samplesColumn = new QVBoxLayout(samplesBox);
    m_table = new QTableWidget(0, 10, samplesBox);
    m_table->setObjectName(QStringLiteral("calibrationSamples"));
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::ExtendedSelection);
    m_table->verticalHeader()->setVisible(false);
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    samplesColumn->addWidget(m_table, 1);
    auto* sampleButtons = new QHBoxLayout;
    m_take = new QPushButton(tr("Take sample"), samplesBox);
    m_take->setObjectName(QStringLiteral("calibrationTake"));
    m_take->setToolTip(tr("The machine's present commanded cranks and a fresh camera measurement"));
    m_remove = new QPushButton(tr("Remove selected"), samplesBox);
    m_remove->setObjectName(QStringLiteral("calibrationRemove"));
    m_load = new QPushButton(tr("Load samples…"), samplesBox);
    m_load->setObjectName(QStringLiteral("calibrationLoad"));
    m_save = new QPushButton(tr("Save samples…"), samplesBox);
    m_save->setObjectName(QStringLiteral("calibrationSave"));
    for (QPushButton* b : {m_take, m_remove, m_load, m_save}) sampleButtons->addWidget(b);
    sampleButtons->addStretch();
    samplesColumn->addLayout(sampleButtons);

    auto* collectRow = new QHBoxLayout;
    m_poses = new QSpinBox(samplesBox);
    m_poses->setObjectName(QStringLiteral("calibrationPoses"));
    m_poses->setRange(kMinCalibrationSamples, 1000);
    m_poses->setValue(30);
    m_speed = new QDoubleSpinBox(samplesBox);
    m_speed->setObjectName(QStringLiteral("calibrationSpeed"));
    m_speed->setRange(0.1, 10000);
    m_speed->setDecimals(1);
    m_speed->setSuffix(tr(" °/s"));
    double speed = 20.0;
    if (m_controller) {
        const drive::MotorSet& motors = m_controller->session()->motors();
        speed = motors[0].maxSpeed_deg_s;
        for (const auto& mo : motors) speed = std::min(speed, mo.maxSpeed_deg_s);
    }
    m_speed->setValue(speed);
    m_collect = new QPushButton(tr("Collect automatically"), samplesBox);
    m_collect->setObjectName(QStringLiteral("calibrationCollect"));
    m_collect->setToolTip(tr("Visit poses spread over the workspace for identification, measuring each"));
    m_cancel = new QPushButton(tr("Cancel"), samplesBox);
    m_cancel->setObjectName(QStringLiteral("calibrationCancel"));
    m_progress = new QProgressBar(samplesBox);
    m_progress->setObjectName(QStringLiteral("calibrationProgress"));
    m_progress->setRange(0, 1);
    m_progress->setValue(0);
    m_progress->setFormat(tr("%v of %m poses"));
    collectRow->addWidget(new QLabel(tr("Poses:"), samplesBox));
    collectRow->addWidget(m_poses);
    collectRow->addWidget(new QLabel(tr("Speed:"), samplesBox));
    collectRow->addWidget(m_speed);
    collectRow->addWidget(m_collect);
    collectRow->addWidget(m_progress, 1);
    collectRow->addWidget(m_cancel);
    samplesColumn->addLayout(collectRow);
}

// The identification: its buttons, the report and the parameter table.
void RobotCalibrationDialog::buildIdentificationBox(QSplitter* splitter) {
    auto* resultBox = new QGroupBox(tr("Identification"), splitter);
    auto* resultColumn = new QVBoxLayout(resultBox);
    auto* identifyRow = new QHBoxLayout;
    m_identify = new QPushButton(tr("Identify"), resultBox);
    m_identify->setObjectName(QStringLiteral("calibrationIdentify"));
    m_saveRobot = new QPushButton(tr("Save calibrated robot as…"), resultBox);
    m_saveRobot->setObjectName(QStringLiteral("calibrationSaveRobot"));
    m_use = new QPushButton(tr("Use in the studio"), resultBox);
    m_use->setObjectName(QStringLiteral("calibrationUse"));
    m_use->setToolTip(tr("Load the calibrated robot into the document (Edit → Undo takes it back)"));
    for (QPushButton* b : {m_identify, m_saveRobot, m_use}) identifyRow->addWidget(b);
    identifyRow->addStretch();
    resultColumn->addLayout(identifyRow);
    m_report = new QLabel(resultBox);
    m_report->setObjectName(QStringLiteral("calibrationReport"));
    m_report->setWordWrap(true);
    m_report->setTextInteractionFlags(Qt::TextSelectableByMouse);
    resultColumn->addWidget(m_report);
    m_params = new QTableWidget(0, 5, resultBox);
    m_params->setObjectName(QStringLiteral("calibrationParameters"));
    m_params->setHorizontalHeaderLabels({tr("Parameter"), tr("Status"), tr("Nominal"), tr("Identified"), tr("Change")});
    m_params->verticalHeader()->setVisible(false);
    m_params->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_params->setSelectionMode(QAbstractItemView::NoSelection);
    resultColumn->addWidget(m_params, 1);
}

QHBoxLayout* RobotCalibrationDialog::buildCloseRow() {
    auto* closeRow = new QHBoxLayout;
    closeRow->addStretch();
    auto* close = new QPushButton(tr("Close"), this);
    close->setObjectName(QStringLiteral("calibrationClose"));
    closeRow->addWidget(close);
    connect(close, &QPushButton::clicked, this, &QDialog::reject);
    return closeRow;
}

void RobotCalibrationDialog::wireButtons() {
    connect(m_take, &QPushButton::clicked, this, [this] { static_cast<void>(takeSample()); });
    connect(m_collect, &QPushButton::clicked, this, [this] { static_cast<void>(collect()); });
    connect(m_cancel, &QPushButton::clicked, m_calibrator.get(), &RobotCalibrator::cancel);
    connect(m_identify, &QPushButton::clicked, this, [this] { static_cast<void>(identify()); });
    connect(m_use, &QPushButton::clicked, this, [this] { static_cast<void>(useInStudio()); });
    connect(m_remove, &QPushButton::clicked, this, [this] {
        std::vector<int> rows;
        for (const QModelIndex& i : m_table->selectionModel()->selectedRows()) rows.push_back(i.row());
        static_cast<void>(m_calibrator->removeSamples(rows));
    });
    connect(m_load, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Load samples"), QString(), tr("Samples (*.csv);;All files (*)"));
        if (!path.isEmpty()) static_cast<void>(loadSamples(path));
    });
    connect(m_save, &QPushButton::clicked, this, [this] {
        QString path = QFileDialog::getSaveFileName(this, tr("Save samples"), QStringLiteral("samples.csv"), tr("Samples (*.csv)"));
        if (path.isEmpty()) return;
        if (!path.endsWith(QLatin1String(".csv"), Qt::CaseInsensitive)) path += QStringLiteral(".csv");
        static_cast<void>(saveSamples(path));
    });
    connect(m_saveRobot, &QPushButton::clicked, this, [this] {
        const std::optional<Robot> robot = m_calibrator->calibratedRobot();
        QString path = QFileDialog::getSaveFileName(this, tr("Save calibrated robot as"),
                                                    QString::fromStdString(robot ? robot->name() : std::string("robot")) +
                                                        QStringLiteral("-calibrated.json"),
                                                    tr("Robot files (*.json)"));
        if (path.isEmpty()) return;
        if (!path.endsWith(QLatin1String(".json"), Qt::CaseInsensitive)) path += QStringLiteral(".json");
        static_cast<void>(saveRobot(path));
    });
}

// The calibrator's reports shown: the table, the report, the progress and the messages.
void RobotCalibrationDialog::wireCalibrator() {
    RobotCalibrator* c = m_calibrator.get();
    connect(c, &RobotCalibrator::samplesChanged, this, [this] {
        fillTable();
        fillReport();
        updateState();
    });
    connect(c, &RobotCalibrator::phaseChanged, this, &RobotCalibrationDialog::updateState);
    connect(c, &RobotCalibrator::sampleTaken, this, [this](int row) {
        m_table->scrollToItem(m_table->item(row, 0));
        showMessage(tr("Sample %1 taken.").arg(row + 1), false);
    });
    connect(c, &RobotCalibrator::failed, this, [this](const QString& why) { showMessage(why, true); });
    connect(c, &RobotCalibrator::planned, this, [this](int poses) {
        m_progress->setRange(0, poses);
        showMessage(tr("Visiting the planned poses: %1…").arg(poses), false);
    });
    connect(c, &RobotCalibrator::progress, this, [this](int done, int poses) {
        m_progress->setRange(0, poses);
        m_progress->setValue(done);
    });
    connect(c, &RobotCalibrator::collectionFinished, this, [this](const control::CollectOutcome& o, const QString& text) {
        showMessage(text, o.end != control::CollectEnd::Done && o.end != control::CollectEnd::Cancelled);
    });
    connect(c, &RobotCalibrator::identified, this, [this] {
        fillReport();
        updateState();
        const RobotCalibration& r = *m_calibrator->result();
        if (r.ok) showMessage(tr("Identified from %1 samples.").arg(m_calibrator->entries().size()), false);
        else showMessage(tr("The identification failed: %1").arg(QString::fromStdString(r.message)), true);
    });
}

// The buttons follow the machine, the camera and the robot.
void RobotCalibrationDialog::wireMachine() {
    if (m_controller) {
        control::MachineSession* session = m_controller->session();
        connect(session, &control::MachineSession::stateChanged, this, &RobotCalibrationDialog::updateState);
        connect(session, &control::MachineSession::machineChanged, this, &RobotCalibrationDialog::updateState);
        connect(m_controller, &control::MachineController::commandedChanged, this, &RobotCalibrationDialog::updateState);
        connect(m_controller, &control::MachineController::zeroedChanged, this, &RobotCalibrationDialog::updateState);
        connect(m_controller, &control::MachineController::motionFinished, this, &RobotCalibrationDialog::updateState);
        connect(m_controller, &control::MachineController::estopChanged, this, &RobotCalibrationDialog::updateState);
    }
    if (m_feed) connect(m_feed, &CameraFeed::phaseChanged, this, &RobotCalibrationDialog::updateState);
    connect(m_model, &RobotModel::changed, this, &RobotCalibrationDialog::updateState);
    connect(m_model, &RobotModel::machineCranksChanged, this, &RobotCalibrationDialog::updateState);
}

RobotCalibrationDialog::~RobotCalibrationDialog() {
    // The calibrator talks to the camera adapter: it goes first.
    m_calibrator.reset();
    m_feedCamera.reset();
}

WorkingMode RobotCalibrationDialog::collectionMode() const {
    if (const std::optional<Configuration> machine = m_model->machineConfiguration()) return workingModeOf(machine->angles);
    return m_model->workingMode();
}

Pose RobotCalibrationDialog::collectionHint() const {
    if (const std::optional<Configuration> machine = m_model->machineConfiguration()) return machine->pose;
    return m_model->pose();
}

std::function<bool(const Pose&)> RobotCalibrationDialog::viewCheck() const {
    if (!m_feed || !m_feed->setup() || !m_feed->latest() || !m_feed->latest()->measurement.base.ok) return {};
    // Copies: the check runs on the planning thread.
    return [setup = *m_feed->setup(), cam = m_feed->latest()->measurement.base.pose](const Pose& p) {
        return vision::platformInView(setup, cam, p, 40);
    };
}

void RobotCalibrationDialog::showMessage(const QString& text, bool error) {
    m_message->setStyleSheet(error ? QStringLiteral("color: #b91c1c;") : QStringLiteral("color: #166534;"));
    panel::showMessage(m_message, text);
}

std::optional<QString> RobotCalibrationDialog::takeSample() {
    if (std::optional<QString> why = m_calibrator->takeSample()) {
        showMessage(tr("No sample taken: %1").arg(*why), true);
        return why;
    }
    showMessage(tr("Measuring…"), false);
    return std::nullopt;
}

std::optional<QString> RobotCalibrationDialog::collect() {
    std::function<bool(const Pose&)> inView = viewCheck();
    const bool viewChecked = static_cast<bool>(inView);
    if (m_feedCamera) m_feedCamera->setRobotSize(m_model->robot().size(), m_model->robot().units());
    if (std::optional<QString> why =
            m_calibrator->startCollection(m_model->robot(), collectionHint(), collectionMode(), m_poses->value(), m_speed->value(), std::move(inView))) {
        showMessage(tr("Cannot collect: %1").arg(*why), true);
        return why;
    }
    m_progress->setRange(0, m_poses->value());
    m_progress->setValue(0);
    showMessage(viewChecked ? tr("Planning the poses…")
                            : tr("Planning the poses… (no camera pose yet: the camera's view is not checked)"),
                false);
    return std::nullopt;
}

std::optional<QString> RobotCalibrationDialog::identify() {
    if (std::optional<QString> why = m_calibrator->identify(m_model->robot())) {
        showMessage(tr("Cannot identify: %1").arg(*why), true);
        return why;
    }
    showMessage(tr("Identifying…"), false);
    return std::nullopt;
}

std::optional<QString> RobotCalibrationDialog::loadSamples(const QString& path) {
    if (std::optional<QString> why = m_calibrator->loadSamples(path)) {
        showMessage(*why, true);
        return why;
    }
    showMessage(tr("Loaded %1 samples from %2.").arg(m_calibrator->entries().size()).arg(QFileInfo(path).fileName()),
                false);
    return std::nullopt;
}

std::optional<QString> RobotCalibrationDialog::saveSamples(const QString& path) {
    const QString comment = tr("%1 samples of %2")
                                .arg(m_calibrator->entries().size())
                                .arg(QString::fromStdString(m_model->robot().name()));
    if (std::optional<QString> why = m_calibrator->saveSamples(path, comment)) {
        showMessage(*why, true);
        return why;
    }
    showMessage(tr("Saved %1 samples to %2 (read back).").arg(m_calibrator->entries().size()).arg(QFileInfo(path).fileName()),
                false);
    return std::nullopt;
}

std::optional<QString> RobotCalibrationDialog::saveRobot(const QString& path) {
    if (std::optional<QString> why = m_calibrator->saveCalibratedRobot(path)) {
        showMessage(*why, true);
        return why;
    }
    m_savedRobotPath = QFileInfo(path).absoluteFilePath();
    showMessage(tr("Saved the calibrated robot to %1 (read back).").arg(QFileInfo(path).fileName()), false);
    return std::nullopt;
}

std::optional<QString> RobotCalibrationDialog::useInStudio() {
    const std::optional<Robot> robot = m_calibrator->calibratedRobot();
    if (!robot) {
        const QString why = tr("identify the robot first");
        showMessage(tr("Cannot use it: %1").arg(why), true);
        return why;
    }
    // The saved file is where it came from, when it was saved; else it is an edit of the geometry.
    const RobotSource source = m_savedRobotPath.isEmpty() ? RobotSource{RobotSource::Kind::File, QString()} : RobotSource::file(m_savedRobotPath);
    bool kept = true;
    if (!m_model->editRobot(*robot, source)) {
        kept = false;
        if (!m_model->setRobot(*robot, source)) {
            const QString why = m_model->issue() ? m_model->issue()->text : tr("the model refused the robot");
            showMessage(tr("Cannot use it: %1").arg(why), true);
            return why;
        }
    }
    showMessage(kept ? tr("The studio now uses the calibrated robot (Edit → Undo takes it back).")
                     : tr("The studio now uses the calibrated robot, at its home pose: it does not reach the pose it was at "
                          "(Edit → Undo takes it back)."),
                false);
    return std::nullopt;
}

void RobotCalibrationDialog::fillTable() {
    const QString units = panel::unitsName(m_model->robot());
    m_table->setHorizontalHeaderLabels({tr("Pose"), tr("θ1 (°)"), tr("θ3 (°)"), tr("θ5 (°)"), tr("x (%1)").arg(units),
                                        tr("y (%1)").arg(units), tr("φ (°)"), tr("σx (%1)").arg(units), tr("σy (%1)").arg(units),
                                        tr("σφ (°)")});
    const std::vector<CalibrationEntry>& entries = m_calibrator->entries();
    m_table->setRowCount(static_cast<int>(entries.size()));
    for (int r = 0; r < static_cast<int>(entries.size()); ++r) {
        const CalibrationEntry& e = entries[static_cast<std::size_t>(r)];
        QString pose;
        switch (e.origin) {
        case CalibrationEntry::Origin::Hand: pose = tr("%1 (by hand)").arg(r + 1); break;
        case CalibrationEntry::Origin::Collected: pose = tr("%1 (pose %2)").arg(r + 1).arg(e.pose + 1); break;
        case CalibrationEntry::Origin::File: pose = tr("%1 (file)").arg(r + 1); break;
        }
        m_table->setItem(r, 0, cell(pose));
        for (int i = 0; i < 3; ++i) m_table->setItem(r, 1 + i, cell(number(radToDeg(e.sample.commanded.theta[i]), 3)));
        m_table->setItem(r, 4, cell(number(e.sample.measured.x, 3)));
        m_table->setItem(r, 5, cell(number(e.sample.measured.y, 3)));
        m_table->setItem(r, 6, cell(number(radToDeg(e.sample.measured.phi), 3)));
        if (e.sample.covariance) {
            const Eigen::Matrix3d& c = *e.sample.covariance;
            m_table->setItem(r, 7, cell(number(std::sqrt(std::max(c(0, 0), 0.0)), 4)));
            m_table->setItem(r, 8, cell(number(std::sqrt(std::max(c(1, 1), 0.0)), 4)));
            m_table->setItem(r, 9, cell(number(radToDeg(std::sqrt(std::max(c(2, 2), 0.0))), 5)));
        } else {
            for (int k = 7; k < 10; ++k) m_table->setItem(r, k, cell(tr("—")));
        }
    }
}

void RobotCalibrationDialog::fillReport() {
    const std::optional<RobotCalibration>& result = m_calibrator->result();
    if (!result) {
        m_params->setRowCount(0);
        m_report->setText(tr("Not identified yet: take or load at least %1 samples (30 or more spread over the workspace are "
                             "better), then Identify.")
                              .arg(kMinCalibrationSamples));
        return;
    }
    if (!result->ok) {
        m_params->setRowCount(0);
        m_report->setText(tr("The identification failed: %1").arg(QString::fromStdString(result->message)));
        return;
    }
    const QString units = panel::unitsName(m_calibrator->nominal() ? *m_calibrator->nominal() : m_model->robot());
    const RobotCalibration& r = *result;
    m_params->setRowCount(static_cast<int>(r.parameters.size()));
    for (int k = 0; k < static_cast<int>(r.parameters.size()); ++k) {
        const CalibrationParameter& p = r.parameters[static_cast<std::size_t>(k)];
        const double nominal = p.angle ? radToDeg(p.nominal) : p.nominal, now = p.angle ? radToDeg(p.calibrated) : p.calibrated;
        const QString unit = p.angle ? QStringLiteral("°") : QLatin1Char(' ') + units;
        auto* name = cell(QString::fromStdString(p.name));
        name->setTextAlignment(Qt::AlignLeft | Qt::AlignVCenter);
        m_params->setItem(k, 0, name);
        auto* status = cell(p.identified ? tr("identified") : tr("fixed (not identifiable)"));
        status->setTextAlignment(Qt::AlignLeft | Qt::AlignVCenter);
        m_params->setItem(k, 1, status);
        m_params->setItem(k, 2, cell(number(nominal, 4) + unit));
        m_params->setItem(k, 3, cell(number(now, 4) + unit));
        m_params->setItem(k, 4, cell((now - nominal >= 0 ? QStringLiteral("+") : QString()) + number(now - nominal, 4) + unit));
    }
    const auto deg = [](double rad) { return number(radToDeg(rad), 4); };
    QStringList lines;
    lines << tr("%1 of %2 parameters identified; the identification Jacobian has rank %1 and condition %3%4.")
                 .arg(r.rank)
                 .arg(kCalibrationParameters)
                 .arg(number(r.condition, 1))
                 .arg(r.weighted ? tr(" (weighted by the samples' pose covariance)") : QString());
    lines << tr("Pose error before: RMS %1 %2, %3°; max %4 %2, %5°.")
                 .arg(number(r.before.rmsPosition, 4), units, deg(r.before.rmsPhi), number(r.before.maxPosition, 4), deg(r.before.maxPhi));
    lines << tr("Pose error after: RMS %1 %2, %3°; max %4 %2, %5°.")
                 .arg(number(r.after.rmsPosition, 4), units, deg(r.after.rmsPhi), number(r.after.maxPosition, 4), deg(r.after.maxPhi));
    if (r.before.unsolved + r.after.unsolved > 0)
        lines << tr("Samples without an assembly mode: %1 before, %2 after.").arg(r.before.unsolved).arg(r.after.unsolved);
    lines << tr("Closure residual RMS: %1 → %2 %3.").arg(number(r.residualBefore, 4), number(r.residualAfter, 4), units);
    lines << tr("Crank zero offsets (real = commanded + offset): %1°, %2°, %3° — a robot file has no place for them: "
                "apply them with Set zero.")
                 .arg(deg(r.crankOffsets[0]), deg(r.crankOffsets[1]), deg(r.crankOffsets[2]));
    lines << tr("Computed in %1 ms.").arg(number(m_calibrator->identifyMs(), 0));
    m_report->setText(lines.join(QLatin1Char('\n')));
}

void RobotCalibrationDialog::updateState() {
    const RobotCalibrator* c = m_calibrator.get();
    const bool busy = c->busy();
    const std::optional<QString> noSample = c->whyNoSample();
    const std::optional<QString> noCollection = c->whyNoCollection();
    m_take->setEnabled(!noSample);
    m_take->setToolTip(noSample ? tr("Not now: %1").arg(*noSample)
                                : tr("The machine's present commanded cranks and a fresh camera measurement"));
    m_collect->setEnabled(!noCollection);
    m_collect->setToolTip(noCollection ? tr("Not now: %1").arg(*noCollection)
                                       : tr("Visit poses spread over the workspace for identification, measuring each"));
    m_cancel->setEnabled(c->phase() == RobotCalibrator::Phase::Planning || c->phase() == RobotCalibrator::Phase::Collecting ||
                         c->phase() == RobotCalibrator::Phase::Measuring);
    m_poses->setEnabled(!busy);
    m_speed->setEnabled(!busy);
    m_remove->setEnabled(!busy && !c->entries().empty());
    m_load->setEnabled(!busy);
    m_save->setEnabled(!c->entries().empty());
    m_identify->setEnabled(!busy && static_cast<int>(c->entries().size()) >= kMinCalibrationSamples);
    const bool identified = c->calibratedRobot().has_value();
    m_saveRobot->setEnabled(identified && !busy);
    m_use->setEnabled(identified && !busy);

    QString machine = tr("no machine");
    if (m_controller) {
        drive::Machine* m = m_controller->machine();
        machine = m && m->isConnected() ? drive::stateName(m->state()) : tr("not connected");
        if (m && m->isConnected() && !m_controller->zeroed()) machine += tr(", not zeroed");
    }
    QString camera = tr("no camera");
    if (m_feed) {
        switch (m_feed->phase()) {
        case CameraFeed::Phase::Running: camera = tr("running"); break;
        case CameraFeed::Phase::Starting: camera = tr("starting"); break;
        case CameraFeed::Phase::Paused: camera = tr("paused"); break;
        default: camera = tr("not running (start it in the Camera dock)"); break;
        }
    } else if (m_hasCamera) {
        camera = tr("ready");
    }
    m_info->setText(tr("Robot: %1 (nominal geometry). Machine: %2. Camera: %3. Collection working mode: %4.")
                        .arg(QString::fromStdString(m_model->robot().name()), machine, camera,
                             QString::fromStdString(collectionMode().toString())));
}

void RobotCalibrationDialog::closeEvent(QCloseEvent* event) {
    // A collection stops at once, its move cut short by the E-stop; the samples stay with the
    // dialog.
    m_calibrator->cancel();
    QDialog::closeEvent(event);
}

void RobotCalibrationDialog::reject() {
    m_calibrator->cancel();
    QDialog::reject();
}

}  // namespace rrr
