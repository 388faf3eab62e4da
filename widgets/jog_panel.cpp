#include "jog_panel.h"

#include "jog_cartesian.h"
#include "jog_motor_dialog.h"
#include "jog_parport_dialog.h"

#include "drive/grbl_machine.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QSerialPortInfo>
#include <QShortcut>
#include <QStackedWidget>
#include <QVBoxLayout>

#include <cmath>

namespace rrr {

namespace {
// Follow sends at most this often; in between the latest model pose wins.
constexpr int kFollowInterval_ms = 100;
}  // namespace

JogPanel::JogPanel(RobotModel* model, drive::MachineSession* session, QWidget* parent)
    : QWidget(parent), m_model(model), m_session(session) {
    setObjectName(QStringLiteral("jogPanel"));
    setFocusPolicy(Qt::StrongFocus);
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    outer->setSpacing(0);
    // The E-stop, the state and the messages stay in view; only the controls below scroll.
    outer->addWidget(buildSafetyBar());
    auto* scroll = new QScrollArea(this);
    scroll->setObjectName(QStringLiteral("jogScroll"));
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidgetResizable(true);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    auto* content = new QWidget(scroll);
    auto* layout = new QVBoxLayout(content);
    layout->addWidget(buildConnection());
    layout->addWidget(buildJointJog());
    layout->addWidget(buildCartesianJog());
    layout->addWidget(buildActions());
    layout->addStretch(1);
    scroll->setWidget(content);
    outer->addWidget(scroll, 1);

    auto* esc = new QShortcut(QKeySequence(Qt::Key_Escape), this);
    esc->setContext(Qt::WindowShortcut);
    connect(esc, &QShortcut::activated, this, &JogPanel::emergencyStop);

    m_followTimer.setInterval(kFollowInterval_ms);
    m_followTimer.setSingleShot(true);
    connect(&m_followTimer, &QTimer::timeout, this, &JogPanel::followTick);

    connect(m_model, &RobotModel::changed, this, &JogPanel::onModelChanged);
    connect(m_session, &drive::MachineSession::stateChanged, this, &JogPanel::onStateChanged);
    connect(m_session, &drive::MachineSession::positionChanged, this, &JogPanel::onPositionChanged);
    connect(m_session, &drive::MachineSession::motionFinished, this, &JogPanel::onMotionFinished);
    connect(m_session, &drive::MachineSession::error, this, [this](const QString& e) { showMessage(e, true); });
    connect(m_session, &drive::MachineSession::message, this, [this](const QString& m) { showMessage(m, false); });
    connect(m_session, &drive::MachineSession::machineChanged, this, &JogPanel::onStateChanged);
    onStateChanged();
}

QWidget* JogPanel::buildSafetyBar() {
    auto* bar = new QWidget(this);
    bar->setObjectName(QStringLiteral("jogSafetyBar"));
    auto* layout = new QVBoxLayout(bar);
    auto* row = new QHBoxLayout;
    m_estop = new QPushButton(tr("E-STOP (Esc)"), bar);
    m_estop->setObjectName(QStringLiteral("jogEstop"));
    m_estop->setMinimumHeight(48);
    m_estop->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    m_estop->setStyleSheet(QStringLiteral("QPushButton { background: #c00000; color: white; font-weight: bold; }"
                                          "QPushButton:disabled { background: #e0a0a0; }"));
    m_clearEstop = new QPushButton(tr("Clear E-stop"), bar);
    m_clearEstop->setObjectName(QStringLiteral("jogClearEstop"));
    m_clearEstop->setToolTip(tr("Allow motion again once the machine is safe"));
    m_clearEstop->setMinimumHeight(48);
    m_clearEstop->setVisible(false);
    row->addWidget(m_estop, 1);
    row->addWidget(m_clearEstop);
    layout->addLayout(row);
    m_state = new QLabel(bar);
    m_state->setObjectName(QStringLiteral("jogState"));
    m_state->setWordWrap(true);
    layout->addWidget(m_state);
    m_message = new QLabel(bar);
    m_message->setObjectName(QStringLiteral("jogMessage"));
    m_message->setWordWrap(true);
    m_message->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_message->setVisible(false);
    layout->addWidget(m_message);
    connect(m_estop, &QPushButton::clicked, this, &JogPanel::emergencyStop);
    connect(m_clearEstop, &QPushButton::clicked, this, &JogPanel::clearEstop);
    return bar;
}

QWidget* JogPanel::buildConnection() {
    auto* box = new QGroupBox(tr("Connection"), this);
    auto* form = new QFormLayout(box);
    m_backend = new QComboBox(box);
    m_backend->setObjectName(QStringLiteral("jogBackend"));
    m_backend->addItem(tr("Simulated"), static_cast<int>(drive::Backend::Simulated));
    m_backend->addItem(tr("GRBL (serial)"), static_cast<int>(drive::Backend::Grbl));
    m_backend->addItem(tr("Parallel port"), static_cast<int>(drive::Backend::Parport));
    form->addRow(tr("Drive"), m_backend);

    m_backendPages = new QStackedWidget(box);
    m_backendPages->addWidget(new QLabel(tr("No hardware: the motors are simulated."), m_backendPages));
    auto* serial = new QWidget(m_backendPages);
    auto* serialLayout = new QGridLayout(serial);
    serialLayout->setContentsMargins(0, 0, 0, 0);
    m_port = new QComboBox(serial);
    m_port->setObjectName(QStringLiteral("jogPort"));
    m_port->setEditable(true);  // any path, e.g. a pty
    m_port->setToolTip(tr("Serial port, or any device path"));
    m_refresh = new QPushButton(tr("Refresh"), serial);
    m_baud = new QComboBox(serial);
    m_baud->setObjectName(QStringLiteral("jogBaud"));
    for (int b : {9600, 19200, 38400, 57600, 115200, 230400, 250000}) m_baud->addItem(QString::number(b), b);
    m_baud->setCurrentText(QStringLiteral("115200"));
    serialLayout->addWidget(new QLabel(tr("Port"), serial), 0, 0);
    serialLayout->addWidget(m_port, 0, 1);
    serialLayout->addWidget(m_refresh, 0, 2);
    serialLayout->addWidget(new QLabel(tr("Baud"), serial), 1, 0);
    serialLayout->addWidget(m_baud, 1, 1);
    m_backendPages->addWidget(serial);
    auto* par = new QWidget(m_backendPages);
    auto* parLayout = new QHBoxLayout(par);
    parLayout->setContentsMargins(0, 0, 0, 0);
    m_parport = new QLineEdit(QString::fromStdString(m_session->parportConfig().device), par);
    m_parport->setObjectName(QStringLiteral("jogParport"));
    auto* pins = new QPushButton(tr("Pins…"), par);
    parLayout->addWidget(new QLabel(tr("Device"), par));
    parLayout->addWidget(m_parport);
    parLayout->addWidget(pins);
    connect(pins, &QPushButton::clicked, this, [this] {
        JogParportDialog dialog(m_session->parportConfig(), this);
        if (dialog.exec() != QDialog::Accepted) return;
        if (auto why = m_session->setParportConfig(dialog.config())) refuse(tr("Pins refused: %1").arg(*why));
    });
    m_backendPages->addWidget(par);
    form->addRow(m_backendPages);

    m_connect = new QPushButton(tr("Connect"), box);
    m_connect->setObjectName(QStringLiteral("jogConnect"));
    form->addRow(m_connect);
    for (int i = 0; i < 3; ++i) {
        m_positions[i] = new QLabel(box);
        m_positions[i]->setObjectName(QStringLiteral("jogPosition%1").arg(i + 1));
        m_positions[i]->setTextInteractionFlags(Qt::TextSelectableByMouse);
        form->addRow(tr("M%1 (θ%2)").arg(i + 1).arg(2 * i + 1), m_positions[i]);
    }

    connect(m_backend, &QComboBox::currentIndexChanged, m_backendPages, &QStackedWidget::setCurrentIndex);
    connect(m_refresh, &QPushButton::clicked, this, &JogPanel::refreshPorts);
    connect(m_connect, &QPushButton::clicked, this, &JogPanel::toggleConnection);
    refreshPorts();
    return box;
}

QWidget* JogPanel::buildJointJog() {
    auto* box = new QGroupBox(tr("Joint jog"), this);
    auto* grid = new QGridLayout(box);
    m_step = new QComboBox(box);
    m_step->setObjectName(QStringLiteral("jogStep"));
    m_step->addItem(tr("Continuous (hold)"));
    m_step->addItem(tr("1 step"));
    m_step->addItem(tr("0.1°"));
    m_step->addItem(tr("1°"));
    m_step->addItem(tr("5°"));
    m_step->setCurrentIndex(static_cast<int>(JogStep::One));
    m_speed = new QDoubleSpinBox(box);
    m_speed->setObjectName(QStringLiteral("jogSpeed"));
    m_speed->setRange(0.1, 1000.0);
    m_speed->setValue(10.0);
    m_speed->setSuffix(tr(" °/s"));
    grid->addWidget(new QLabel(tr("Step"), box), 0, 0);
    grid->addWidget(m_step, 0, 1, 1, 2);
    grid->addWidget(new QLabel(tr("Speed"), box), 1, 0);
    grid->addWidget(m_speed, 1, 1, 1, 2);
    for (int i = 0; i < 3; ++i) {
        grid->addWidget(new QLabel(tr("M%1").arg(i + 1), box), i + 2, 0);
        for (int d = 0; d < 2; ++d) {
            const int direction = d == 0 ? -1 : 1;
            auto* b = new QPushButton(direction < 0 ? tr("−") : tr("+"), box);
            b->setObjectName(QStringLiteral("jogM%1%2").arg(i + 1).arg(direction < 0 ? "minus" : "plus"));
            b->setToolTip(tr("Hold for a continuous jog; keys %1").arg(
                QStringLiteral("Q/A W/S E/D").section(' ', i, i)));
            b->setAutoRepeat(false);
            m_jog[i][d] = b;
            grid->addWidget(b, i + 2, 1 + d);
            connect(b, &QPushButton::pressed, this, [this, i, direction] { jogPressed(i, direction); });
            connect(b, &QPushButton::released, this, &JogPanel::jogReleased);
        }
    }
    return box;
}

QWidget* JogPanel::buildCartesianJog() {
    auto* box = new QGroupBox(tr("Platform jog (current working mode)"), this);
    auto* grid = new QGridLayout(box);
    m_cartLength = new QDoubleSpinBox(box);
    m_cartLength->setObjectName(QStringLiteral("jogCartLength"));
    m_cartLength->setDecimals(2);
    m_cartLength->setRange(0.01, 1e6);
    m_cartLength->setValue(std::max(0.01, std::round(m_model->robot().size() / 100.0)));
    m_cartAngle = new QDoubleSpinBox(box);
    m_cartAngle->setObjectName(QStringLiteral("jogCartAngle"));
    m_cartAngle->setRange(0.01, 90.0);
    m_cartAngle->setValue(1.0);
    m_cartAngle->setSuffix(QStringLiteral("°"));
    grid->addWidget(new QLabel(tr("Step"), box), 0, 0);
    grid->addWidget(m_cartLength, 0, 1);
    grid->addWidget(m_cartAngle, 0, 2);
    const QString names[3] = {tr("X"), tr("Y"), tr("φ")};
    for (int a = 0; a < 3; ++a) {
        for (int d = 0; d < 2; ++d) {
            const int direction = d == 0 ? -1 : 1;
            auto* b = new QPushButton((direction < 0 ? QStringLiteral("−") : QStringLiteral("+")) + names[a], box);
            b->setObjectName(QStringLiteral("jogCart%1%2").arg(a).arg(direction < 0 ? "minus" : "plus"));
            m_cart[a][d] = b;
            grid->addWidget(b, 1 + a, 1 + d);
            connect(b, &QPushButton::clicked, this, [this, a, direction] { cartesianJog(a, direction); });
        }
    }
    return box;
}

QWidget* JogPanel::buildActions() {
    auto* box = new QGroupBox(tr("Machine"), this);
    auto* grid = new QGridLayout(box);
    m_goTo = new QPushButton(tr("Go to model pose"), box);
    m_goTo->setObjectName(QStringLiteral("jogGoTo"));
    m_follow = new QCheckBox(tr("Follow the model"), box);
    m_follow->setObjectName(QStringLiteral("jogFollow"));
    // Short labels (the dock is narrow, Spanish is longer); the details are in the tooltips.
    m_zeroModel = new QPushButton(tr("Set zero: model"), box);
    m_zeroModel->setToolTip(tr("Declare the machine to be at the cranks shown by the model now"));
    m_zeroHome = new QPushButton(tr("Set zero: home"), box);
    m_zeroHome->setToolTip(tr("Declare the machine to be at the thesis home cranks (9°, 115°, 235°)"));
    m_hold = new QPushButton(tr("Hold"), box);
    m_resume = new QPushButton(tr("Resume"), box);
    m_reset = new QPushButton(tr("Reset"), box);
    m_unlock = new QPushButton(tr("Unlock"), box);
    m_home = new QPushButton(tr("Home"), box);
    m_configure = new QPushButton(tr("Configure"), box);
    m_configure->setToolTip(tr("Configure the controller: write $100..$132 from the motor settings"));
    m_motors = new QPushButton(tr("Motor settings…"), box);
    // The longest labels get a row of their own.
    grid->addWidget(m_goTo, 0, 0, 1, 2);
    grid->addWidget(m_follow, 1, 0, 1, 2);
    grid->addWidget(m_zeroModel, 2, 0);
    grid->addWidget(m_zeroHome, 2, 1);
    grid->addWidget(m_hold, 3, 0);
    grid->addWidget(m_resume, 3, 1);
    grid->addWidget(m_reset, 4, 0);
    grid->addWidget(m_unlock, 4, 1);
    grid->addWidget(m_home, 5, 0);
    grid->addWidget(m_configure, 5, 1);
    grid->addWidget(m_motors, 6, 0, 1, 2);
    for (QPushButton* b : {m_zeroModel, m_zeroHome, m_hold, m_resume, m_reset, m_unlock, m_home, m_configure})
        b->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);  // share the width; tooltips explain
    connect(m_goTo, &QPushButton::clicked, this, &JogPanel::goToModelPose);
    connect(m_follow, &QCheckBox::toggled, this, [this](bool on) {
        if (on) onModelChanged();
    });
    connect(m_zeroModel, &QPushButton::clicked, this, &JogPanel::setZeroAtModel);
    connect(m_zeroHome, &QPushButton::clicked, this, &JogPanel::setZeroAtHome);
    connect(m_hold, &QPushButton::clicked, this, [this] { m_session->machine()->hold(); });
    connect(m_resume, &QPushButton::clicked, this, [this] { m_session->machine()->resume(); });
    connect(m_reset, &QPushButton::clicked, this, [this] { m_session->machine()->reset(); });
    connect(m_unlock, &QPushButton::clicked, this, [this] { m_session->machine()->unlock(); });
    connect(m_home, &QPushButton::clicked, this, [this] { m_session->machine()->home(); });
    connect(m_configure, &QPushButton::clicked, this, [this] {
        drive::Machine* m = m_session->machine();
        connect(m, &drive::Machine::configured, this, [this](bool ok, const QString& why) {
            showMessage(ok ? tr("Controller configured from the motor settings") : tr("Configuration failed: %1").arg(why), !ok);
        }, Qt::SingleShotConnection);
        m->configure();
    });
    connect(m_motors, &QPushButton::clicked, this, &JogPanel::editMotors);
    return box;
}

void JogPanel::refreshPorts() {
    const QString current = m_port->currentText();
    m_port->clear();
    for (const QSerialPortInfo& info : QSerialPortInfo::availablePorts()) {
        const QString label = info.description().isEmpty() ? info.systemLocation()
                                                            : info.systemLocation() + QStringLiteral(" — ") + info.description();
        m_port->addItem(label, info.systemLocation());
    }
    if (!current.isEmpty()) m_port->setCurrentText(current);
}

void JogPanel::toggleConnection() {
    drive::Machine* m = m_session->machine();
    if (m->state() != drive::MachineState::Disconnected) {
        m_follow->setChecked(false);
        m->disconnectMachine();
        return;
    }
    const auto backend = static_cast<drive::Backend>(m_backend->currentData().toInt());
    switch (backend) {
    case drive::Backend::Simulated:
        if (m_session->backend() != drive::Backend::Simulated) m_session->useSimulated();
        break;
    case drive::Backend::Grbl: {
        // An item's data is its device path; typed text is taken as a path as it is.
        const int idx = m_port->findText(m_port->currentText());
        const QString path = idx >= 0 ? m_port->itemData(idx).toString() : m_port->currentText().trimmed();
        if (path.isEmpty()) {
            refuse(tr("Choose a serial port or type its path"));
            return;
        }
        drive::GrblOptions options;
        options.baud = m_baud->currentData().toInt();
        m_session->useGrbl(path, options);
        break;
    }
    case drive::Backend::Parport: {
        drive::ParportConfig config = m_session->parportConfig();
        config.device = m_parport->text().trimmed().toStdString();
        if (config.device.empty()) {
            refuse(tr("Type the parallel port device, e.g. /dev/parport0"));
            return;
        }
        if (auto why = m_session->setParportConfig(config)) {
            refuse(*why);
            return;
        }
        m_session->useParport(config);
        break;
    }
    }
    showMessage({}, false);
    m_session->machine()->connectMachine();
}

double JogPanel::jogSpeed() const { return m_speed->value(); }

bool JogPanel::refusedByEstop() {
    if (!m_estopLatched) return false;
    refuse(tr("E-stop is active: press Clear E-stop before moving the machine"));
    return true;
}

void JogPanel::jogPressed(int motor, int direction) {
    if (refusedByEstop()) return;
    drive::Machine* m = m_session->machine();
    const auto step = static_cast<JogStep>(m_step->currentIndex());
    if (step == JogStep::Continuous) {
        if (auto why = m->jogContinuous(motor, direction, jogSpeed())) {
            refuse(*why);
            return;
        }
        m_continuousJog = true;
        return;
    }
    const drive::MotorSettings& ms = m_session->motors()[motor];
    drive::Steps target = m->position();
    if (step == JogStep::OneStep) {
        target[motor] += direction;
    } else {
        const double deg = step == JogStep::Tenth ? 0.1 : step == JogStep::One ? 1.0 : 5.0;
        // From the absolute angle, so that repeated small jogs never lose fractions.
        target[motor] = ms.toSteps(ms.toRadians(target[motor]) + degToRad(direction * deg));
        if (target[motor] == m->position()[motor]) target[motor] += ms.invert ? -direction : direction;
    }
    if (auto why = m->jogTo(target, jogSpeed())) refuse(*why);
}

void JogPanel::jogReleased() {
    if (!m_continuousJog) return;
    m_continuousJog = false;
    m_session->machine()->cancelJog();
}

void JogPanel::keyPressEvent(QKeyEvent* event) {
    static const int keys[3][2] = {{Qt::Key_A, Qt::Key_Q}, {Qt::Key_S, Qt::Key_W}, {Qt::Key_D, Qt::Key_E}};
    if (!event->isAutoRepeat() && m_heldKey == 0) {
        for (int i = 0; i < 3; ++i) {
            for (int d = 0; d < 2; ++d) {
                if (event->key() != keys[i][d]) continue;
                event->accept();
                if (refusedByEstop()) return;
                drive::Machine* m = m_session->machine();
                if (auto why = m->jogContinuous(i, d == 0 ? -1 : 1, jogSpeed())) {
                    refuse(*why);
                } else {
                    m_heldKey = event->key();
                    m_continuousJog = true;
                }
                event->accept();
                return;
            }
        }
    }
    QWidget::keyPressEvent(event);
}

void JogPanel::keyReleaseEvent(QKeyEvent* event) {
    if (!event->isAutoRepeat() && event->key() == m_heldKey && m_heldKey != 0) {
        m_heldKey = 0;
        jogReleased();
        event->accept();
        return;
    }
    QWidget::keyReleaseEvent(event);
}

void JogPanel::cartesianJog(int axis, int direction) {
    if (refusedByEstop()) return;
    drive::Machine* m = m_session->machine();
    if (auto why = m->notReadyReason()) {
        refuse(tr("Platform jog refused: %1").arg(*why));
        return;
    }
    const std::optional<Configuration> from = m_model->machineConfiguration();
    if (!from) {
        refuse(tr("Platform jog refused: the machine's cranks do not assemble the robot (set zero first)"));
        return;
    }
    Pose target = from->pose;
    if (axis == 0) target.x += direction * m_cartLength->value();
    if (axis == 1) target.y += direction * m_cartLength->value();
    if (axis == 2) target.phi += direction * degToRad(m_cartAngle->value());
    const CartesianPlan plan = planCartesianJog(m_model->robot(), *from, target, m_model->workingMode());
    if (!plan.cranks) {
        refuse(tr("Platform jog %1").arg(plan.refusal));
        return;
    }
    if (auto why = m->moveTo(m_session->stepsFor(*plan.cranks), jogSpeed())) refuse(*why);
}

void JogPanel::goToModelPose() {
    if (refusedByEstop()) return;
    drive::Machine* m = m_session->machine();
    if (auto why = m->moveTo(m_session->stepsFor(m_model->cranks()), jogSpeed())) refuse(*why);
}

void JogPanel::setZeroAtModel() {
    drive::Machine* m = m_session->machine();
    if (auto why = m->notReadyReason()) {
        refuse(*why);
        return;
    }
    drive::Steps steps{};
    for (int i = 0; i < 3; ++i) steps[i] = m_session->motors()[i].toSteps(wrapTwoPi(m_model->cranks().theta[i]));
    m->setZero(steps);
}

void JogPanel::setZeroAtHome() {
    drive::Machine* m = m_session->machine();
    if (auto why = m->notReadyReason()) {
        refuse(*why);
        return;
    }
    const Cranks home = RobotModel::homeCranks();
    drive::Steps steps{};
    for (int i = 0; i < 3; ++i) steps[i] = m_session->motors()[i].toSteps(home.theta[i]);
    m->setZero(steps);
}

void JogPanel::emergencyStop() {
    m_follow->setChecked(false);
    m_continuousJog = false;
    m_heldKey = 0;
    drive::Machine* m = m_session->machine();
    m->emergencyStop();
    if (m->state() != drive::MachineState::Disconnected) m_estopLatched = true;
    showMessage(tr("Emergency stop: motion stopped. Press Clear E-stop when the machine is safe."), true);
    onStateChanged();
}

void JogPanel::clearEstop() {
    if (!m_estopLatched) return;
    m_estopLatched = false;
    showMessage({}, false);
    onStateChanged();
}

void JogPanel::onModelChanged() {
    if (!m_follow->isChecked()) return;
    m_followPending = true;
    if (!m_followTimer.isActive()) m_followTimer.start();
}

void JogPanel::followTick() {
    if (!m_followPending || !m_follow->isChecked()) return;
    drive::Machine* m = m_session->machine();
    if (!m->isConnected()) {
        m_follow->setChecked(false);
        return;
    }
    if (m->isMoving()) return;  // onMotionFinished sends the latest pose
    m_followPending = false;
    if (auto why = m->moveTo(m_session->stepsFor(m_model->cranks()), jogSpeed())) {
        m_follow->setChecked(false);
        refuse(tr("Follow stopped: %1").arg(*why));
    }
}

void JogPanel::onStateChanged() {
    drive::Machine* m = m_session->machine();
    if (m->state() == drive::MachineState::Disconnected) m_estopLatched = false;
    if (m_estopLatched) {
        m_state->setText(tr("%1 — E-STOP (drive: %2)").arg(m->description(), drive::stateName(m->state())));
        m_state->setStyleSheet(QStringLiteral("QLabel { color: white; background: #c00000; font-weight: bold;"
                                              " padding: 3px; }"));
    } else {
        m_state->setText(tr("%1 — %2").arg(m->description(), drive::stateName(m->state())));
        m_state->setStyleSheet(QString());
    }
    m_clearEstop->setVisible(m_estopLatched);
    m_connect->setText(m->state() == drive::MachineState::Disconnected ? tr("Connect") : tr("Disconnect"));
    if (m->state() == drive::MachineState::Disconnected) {
        m_continuousJog = false;
        m_model->setMachineCranks(std::nullopt);
    }
    // Connecting does not move the motors, but the positions become known.
    onPositionChanged();
    updateEnabled();
}

void JogPanel::onPositionChanged() {
    drive::Machine* m = m_session->machine();
    const drive::Steps& p = m->position();
    for (int i = 0; i < 3; ++i) {
        const double deg = m_session->motors()[i].toDegrees(p[i]);
        m_positions[i]->setText(m->isConnected() ? tr("%1°  (%2 steps)").arg(deg, 0, 'f', 2).arg(p[i]) : tr("—"));
    }
    const auto cranks = m_session->reportedCranks();
    if (cranks || m_model->machineCranks()) m_model->setMachineCranks(cranks);
}

void JogPanel::onMotionFinished(bool ok, const QString& reason) {
    if (!ok && !reason.isEmpty() && reason != tr("jog cancelled") && reason != QObject::tr("stopped"))
        showMessage(tr("Move ended: %1").arg(reason), true);
    if (m_follow->isChecked() && m_followPending && !m_followTimer.isActive()) m_followTimer.start();
}

void JogPanel::showMessage(const QString& text, bool isError) {
    m_message->setStyleSheet(isError ? QStringLiteral("color: #b00000;") : QString());
    m_message->setText(text);
    m_message->setVisible(!text.isEmpty());
}

void JogPanel::refuse(const QString& text) { showMessage(text, true); }

void JogPanel::updateEnabled() {
    drive::Machine* m = m_session->machine();
    const bool connected = m->isConnected();
    // Latched: nothing that can move the motors until the E-stop is cleared.
    const bool mayMove = connected && !m_estopLatched;
    const bool disconnected = m->state() == drive::MachineState::Disconnected;
    m_backend->setEnabled(disconnected);
    m_backendPages->setEnabled(disconnected);
    for (auto& row : m_jog)
        for (auto* b : row) b->setEnabled(mayMove);
    for (auto& row : m_cart)
        for (auto* b : row) b->setEnabled(mayMove);
    for (QWidget* w : std::initializer_list<QWidget*>{m_goTo, m_follow, m_resume, m_home})
        w->setEnabled(mayMove);
    for (QWidget* w : std::initializer_list<QWidget*>{m_zeroModel, m_zeroHome, m_hold, m_reset, m_unlock, m_configure})
        w->setEnabled(connected);
    m_motors->setEnabled(!m->isMoving());
    // Always available while connected, whatever else is going on.
    m_estop->setEnabled(connected);
}

void JogPanel::editMotors() {
    JogMotorDialog dialog(m_session->motors(), this);
    if (dialog.exec() != QDialog::Accepted) return;
    if (auto why = m_session->setMotors(dialog.motors())) refuse(tr("Motor settings refused: %1").arg(*why));
    else showMessage(tr("Motor settings saved"), false);
}

}  // namespace rrr
