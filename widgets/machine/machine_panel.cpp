#include "machine_panel.h"

#include "machine_console.h"
#include "machine_motor_dialog.h"
#include "machine_parport_dialog.h"

#include "drive/grbl_machine.h"
#include "drive/grbl_protocol.h"

#include <QAction>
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
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QSerialPortInfo>
#include <QSignalBlocker>
#include <QStackedWidget>
#include <QTabWidget>
#include <QVBoxLayout>

#include <cmath>

namespace rrr {

namespace {
// A key release that is an auto-repeat in disguise is followed by its press at once: X11
// marks the pair only when the press has already arrived as the release is read, so an
// unmarked release waits this long for a press of the same key before the jog stops.
constexpr int kKeyReleaseWait_ms = 30;

//! A setting as the controller reported it equals the value to write, to the reported precision
//! (GRBL prints three decimals: 2.421 is 2.420635).
bool sameSetting(const QString& reported, const QString& wanted) {
    bool okReported = false, okWanted = false;
    const double r = reported.toDouble(&okReported), w = wanted.toDouble(&okWanted);
    if (!okReported || !okWanted) return reported == wanted;
    const qsizetype dot = reported.indexOf(QLatin1Char('.'));
    const int decimals = dot < 0 ? 0 : static_cast<int>(reported.size() - dot - 1);
    return std::abs(r - w) <= 0.5 * std::pow(10.0, -decimals) * (1.0 + 1e-9);
}

struct JogKey {
    int motor;
    int direction;
};

//! Q/A, W/S, E/D: M1, M2, M3 + and −.
std::optional<JogKey> jogKey(int key) {
    switch (key) {
    case Qt::Key_Q: return JogKey{0, +1};
    case Qt::Key_A: return JogKey{0, -1};
    case Qt::Key_W: return JogKey{1, +1};
    case Qt::Key_S: return JogKey{1, -1};
    case Qt::Key_E: return JogKey{2, +1};
    case Qt::Key_D: return JogKey{2, -1};
    default: return std::nullopt;
    }
}
}  // namespace

MachinePanel::MachinePanel(RobotModel* model, control::MachineController* controller, QWidget* parent)
    : QWidget(parent), m_model(model), m_controller(controller), m_session(controller->session()) {
    setObjectName(QStringLiteral("machinePanel"));
    setFocusPolicy(Qt::StrongFocus);
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    outer->setSpacing(0);
    // The E-stop, the state and the messages stay in view; only the controls below scroll.
    outer->addWidget(buildSafetyBar());
    auto* scroll = new QScrollArea(this);
    scroll->setObjectName(QStringLiteral("machineScroll"));
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidgetResizable(true);
    // Sideways too when the dock is narrower than the controls (a small window): never cut,
    // and the E-stop above stays whole.
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
    auto* content = new QWidget(scroll);
    auto* layout = new QVBoxLayout(content);
    layout->addWidget(buildConnection());
    layout->addWidget(buildJointJog());
    layout->addWidget(buildCartesianJog());
    layout->addWidget(buildActions());
    layout->addStretch(1);
    scroll->setWidget(content);
    outer->addWidget(scroll, 1);

    // Esc is the studio's (EmergencyStop, an application event filter): it stops the machine
    // from every window, dialog and menu, not only while this panel is in view.

    m_keyRelease.setInterval(kKeyReleaseWait_ms);
    m_keyRelease.setSingleShot(true);
    connect(&m_keyRelease, &QTimer::timeout, this, &MachinePanel::releaseHeldKey);

    using control::MachineController;
    connect(m_model, &RobotModel::changed, this, &MachinePanel::onModelChanged);
    connect(m_session, &control::MachineSession::stateChanged, this, &MachinePanel::onStateChanged);
    connect(m_session, &control::MachineSession::positionChanged, this, &MachinePanel::onPositionChanged);
    connect(m_session, &control::MachineSession::machineChanged, this, &MachinePanel::onStateChanged);
    connect(m_session, &control::MachineSession::error, this, [this](const QString& e) { showMessage(e, true); });
    connect(m_session, &control::MachineSession::message, this, [this](const QString& m) { showMessage(m, false); });
    connect(m_controller, &MachineController::motionFinished, this, &MachinePanel::onMotionFinished);
    connect(m_controller, &MachineController::followChanged, this, &MachinePanel::onFollowChanged);
    connect(m_controller, &MachineController::estopChanged, this, [this](bool latched) {
        // Latched from anywhere (Esc, the toolbar, a dialog): no key or button holds a jog now.
        if (latched) {
            m_keyRelease.stop();
            m_heldKey = 0;
            m_heldButton = false;
            showMessage(tr("Emergency stop: motion stopped. Press Clear E-stop when the machine is safe."), true);
        }
        onStateChanged();
    });
    connect(m_controller, &MachineController::zeroedChanged, this, &MachinePanel::onStateChanged);
    connect(m_controller, &MachineController::notice, this, [this](const drive::Notice& n) { showMessage(n.text, n.problem()); });
    connect(m_controller, &MachineController::zeroFinished, this, [this](const drive::RequestOutcome& outcome) {
        if (!outcome.confirmed()) {
            showMessage(tr("Set zero failed: %1").arg(outcome.detail), true);
            return;
        }
        const drive::CrankDegrees& c = m_controller->commanded();
        showMessage(tr("Zero set: the machine is at %1°, %2°, %3°")
                        .arg(c[0], 0, 'f', 2).arg(c[1], 0, 'f', 2).arg(c[2], 0, 'f', 2), false);
    });
    connect(m_controller, &MachineController::emergencyStopFinished, this, [this](const drive::RequestOutcome& outcome) {
        if (!outcome.confirmed())
            showMessage(tr("The controller did not confirm the E-stop (%1): switch the motor power off").arg(outcome.detail), true);
    });
    {
        const QSignalBlocker block(m_follow);
        m_follow->setChecked(m_controller->following());
    }
    onStateChanged();
}

MachinePanel::MachinePanel(RobotModel* model, control::MachineController* controller, control::MachineLog* log, QWidget* parent)
    : MachinePanel(model, controller, parent) {
    if (log) addConsole(log);
}

MachinePanel::~MachinePanel() {
    // A held jog must not outlive the key or button holding it (e.g. a language switch).
    if (m_heldKey != 0 || m_heldButton) m_controller->releaseHeldJog();
}

QWidget* MachinePanel::buildSafetyBar() {
    auto* bar = new QWidget(this);
    bar->setObjectName(QStringLiteral("machineSafetyBar"));
    auto* layout = new QVBoxLayout(bar);
    auto* row = new QHBoxLayout;
    m_estop = new QPushButton(tr("E-STOP (Esc)"), bar);
    m_estop->setObjectName(QStringLiteral("machineEstop"));
    m_estop->setMinimumHeight(48);
    m_estop->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    m_estop->setStyleSheet(QStringLiteral("QPushButton { background: #c00000; color: white; font-weight: bold; }"
                                          "QPushButton:disabled { background: #e0a0a0; }"));
    m_clearEstop = new QPushButton(tr("Clear E-stop"), bar);
    m_clearEstop->setObjectName(QStringLiteral("machineClearEstop"));
    m_clearEstop->setToolTip(tr("Allow motion again once the machine is safe"));
    m_clearEstop->setMinimumHeight(48);
    m_clearEstop->setVisible(false);
    row->addWidget(m_estop, 1);
    row->addWidget(m_clearEstop);
    layout->addLayout(row);
    m_state = new QLabel(bar);
    m_state->setObjectName(QStringLiteral("machineState"));
    m_state->setWordWrap(true);
    layout->addWidget(m_state);
    m_zero = new QLabel(tr("Not zeroed: the position is unknown. Set zero or home before absolute moves."), bar);
    m_zero->setObjectName(QStringLiteral("machineZero"));
    m_zero->setWordWrap(true);
    m_zero->setStyleSheet(QStringLiteral("QLabel { color: black; background: #ffd24d; font-weight: bold; padding: 3px; }"));
    m_zero->setVisible(false);
    layout->addWidget(m_zero);
    m_message = new QLabel(bar);
    m_message->setObjectName(QStringLiteral("machineMessage"));
    m_message->setWordWrap(true);
    m_message->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_message->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    // Room for three lines whether or not there is a message: one appearing must not move
    // the buttons below under the user's pointer (a click meant for one landing on another).
    m_message->setFixedHeight(3 * m_message->fontMetrics().lineSpacing() + 4);
    layout->addWidget(m_message);
    connect(m_estop, &QPushButton::clicked, this, &MachinePanel::emergencyStop);
    connect(m_clearEstop, &QPushButton::clicked, this, &MachinePanel::clearEstop);
    return bar;
}

QWidget* MachinePanel::buildConnection() {
    auto* box = new QGroupBox(tr("Connection"), this);
    auto* form = new QFormLayout(box);
    m_backend = new QComboBox(box);
    m_backend->setObjectName(QStringLiteral("machineBackend"));
    m_backend->addItem(tr("Simulated"), static_cast<int>(control::Backend::Simulated));
    m_backend->addItem(tr("GRBL (serial)"), static_cast<int>(control::Backend::Grbl));
    m_backend->addItem(tr("Parallel port"), static_cast<int>(control::Backend::Parport));
    form->addRow(tr("Drive"), m_backend);

    m_backendPages = new QStackedWidget(box);
    auto* simulated = new QLabel(tr("No hardware: the motors are simulated."), m_backendPages);
    simulated->setWordWrap(true);
    m_backendPages->addWidget(simulated);
    auto* serial = new QWidget(m_backendPages);
    auto* serialLayout = new QGridLayout(serial);
    serialLayout->setContentsMargins(0, 0, 0, 0);
    m_port = new QComboBox(serial);
    m_port->setObjectName(QStringLiteral("machinePort"));
    m_port->setEditable(true);  // any path, e.g. a pty
    m_port->setToolTip(tr("Serial port, or any device path"));
    m_refresh = new QPushButton(tr("Refresh"), serial);
    m_baud = new QComboBox(serial);
    m_baud->setObjectName(QStringLiteral("machineBaud"));
    for (int b : {9600, 19200, 38400, 57600, 115200, 230400, 250000}) m_baud->addItem(QString::number(b), b);
    m_baud->setCurrentText(QStringLiteral("115200"));
    serialLayout->addWidget(new QLabel(tr("Port"), serial), 0, 0);
    serialLayout->addWidget(m_port, 0, 1);
    serialLayout->addWidget(m_refresh, 0, 2);
    serialLayout->addWidget(new QLabel(tr("Baud"), serial), 1, 0);
    serialLayout->addWidget(m_baud, 1, 1);
    m_keepDtr = new QCheckBox(tr("Keep DTR"), serial);
    m_keepDtr->setObjectName(QStringLiteral("machineKeepDtr"));
    m_keepDtr->setToolTip(tr("Keep DTR up when the port closes, so that an Arduino does not reboot (and lose its "
                             "position) on every reconnect; the first connection after plugging in still reboots it"));
    m_keepDtr->setChecked(m_session->grblSettings().keepDtr);
    connect(m_keepDtr, &QCheckBox::toggled, this, [this](bool on) {
        drive::GrblSettings grbl = m_session->grblSettings();
        grbl.keepDtr = on;
        if (auto why = m_session->setGrblSettings(grbl)) showMessage(*why, true);
    });
    serialLayout->addWidget(m_keepDtr, 2, 0, 1, 3);
    m_penSettle = new QDoubleSpinBox(serial);
    m_penSettle->setObjectName(QStringLiteral("machinePenSettle"));
    m_penSettle->setRange(0.0, drive::kMaxPenSettle_s);
    m_penSettle->setDecimals(2);
    m_penSettle->setSingleStep(0.05);
    m_penSettle->setSuffix(tr(" s"));
    m_penSettle->setToolTip(tr("After each pen down (M3) or up (M5) the motion waits this long for the pen's "
                               "electromagnet to settle (0 to 5 s; the next connection uses it)"));
    m_penSettle->setValue(m_session->grblSettings().penSettle_s);
    connect(m_penSettle, &QDoubleSpinBox::valueChanged, this, [this](double s) {
        drive::GrblSettings grbl = m_session->grblSettings();
        grbl.penSettle_s = s;
        if (auto why = m_session->setGrblSettings(grbl)) showMessage(*why, true);
    });
    serialLayout->addWidget(new QLabel(tr("Pen settle"), serial), 3, 0);
    serialLayout->addWidget(m_penSettle, 3, 1);
    m_backendPages->addWidget(serial);
    auto* par = new QWidget(m_backendPages);
    auto* parLayout = new QHBoxLayout(par);
    parLayout->setContentsMargins(0, 0, 0, 0);
    m_parport = new QLineEdit(QString::fromStdString(m_session->parportConfig().device), par);
    m_parport->setObjectName(QStringLiteral("machineParport"));
    auto* pins = new QPushButton(tr("Pins…"), par);
    parLayout->addWidget(new QLabel(tr("Device"), par));
    parLayout->addWidget(m_parport);
    parLayout->addWidget(pins);
    connect(pins, &QPushButton::clicked, this, [this] {
        MachineParportDialog dialog(m_session->parportConfig(), this);
        if (dialog.exec() != QDialog::Accepted) return;
        if (auto why = m_session->setParportConfig(dialog.config())) showMessage(tr("Pins refused: %1").arg(*why), true);
    });
    m_backendPages->addWidget(par);
    form->addRow(m_backendPages);

    m_connect = new QPushButton(tr("Connect"), box);
    m_connect->setObjectName(QStringLiteral("machineConnect"));
    form->addRow(m_connect);
    m_startAfresh = new QPushButton(tr("Start afresh"), box);
    m_startAfresh->setObjectName(QStringLiteral("machineStartAfresh"));
    m_startAfresh->setToolTip(tr("The simulated machine keeps its position, zero and E-stop latch between sessions, like a "
                                 "powered controller; this starts it afresh at the home cranks, zeroed"));
    form->addRow(m_startAfresh);
    connect(m_startAfresh, &QPushButton::clicked, this, &MachinePanel::startAfresh);
    connect(m_backend, &QComboBox::currentIndexChanged, this, &MachinePanel::updateEnabled);
    for (int i = 0; i < 3; ++i) {
        m_positions[i] = new QLabel(box);
        m_positions[i]->setObjectName(QStringLiteral("machinePosition%1").arg(i + 1));
        m_positions[i]->setTextInteractionFlags(Qt::TextSelectableByMouse);
        form->addRow(tr("M%1 (θ%2)").arg(i + 1).arg(2 * i + 1), m_positions[i]);
    }

    connect(m_backend, &QComboBox::currentIndexChanged, m_backendPages, &QStackedWidget::setCurrentIndex);
    connect(m_refresh, &QPushButton::clicked, this, &MachinePanel::refreshPorts);
    connect(m_connect, &QPushButton::clicked, this, &MachinePanel::toggleConnection);
    refreshPorts();
    return box;
}

QWidget* MachinePanel::buildJointJog() {
    auto* box = new QGroupBox(tr("Joint jog"), this);
    auto* grid = new QGridLayout(box);
    m_step = new QComboBox(box);
    m_step->setObjectName(QStringLiteral("machineStep"));
    m_step->addItem(tr("Continuous (hold)"));
    m_step->addItem(tr("1 step"));
    m_step->addItem(tr("0.1°"));
    m_step->addItem(tr("1°"));
    m_step->addItem(tr("5°"));
    m_step->setCurrentIndex(static_cast<int>(JogStep::One));
    m_speed = new QDoubleSpinBox(box);
    m_speed->setObjectName(QStringLiteral("machineSpeed"));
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
            b->setObjectName(QStringLiteral("machineM%1%2").arg(i + 1).arg(direction < 0 ? "minus" : "plus"));
            b->setToolTip(tr("Hold for a continuous jog; keys %1").arg(
                QStringLiteral("Q/A W/S E/D").section(' ', i, i)));
            b->setAutoRepeat(false);
            m_jog[i][d] = b;
            grid->addWidget(b, i + 2, 1 + d);
            connect(b, &QPushButton::pressed, this, [this, i, direction] { jogPressed(i, direction); });
            connect(b, &QPushButton::released, this, &MachinePanel::jogReleased);
        }
    }
    return box;
}

QWidget* MachinePanel::buildCartesianJog() {
    // (A short title: a group box is never narrower than its title.)
    auto* box = new QGroupBox(tr("Platform jog"), this);
    box->setToolTip(tr("Moves the platform in the current working mode"));
    auto* grid = new QGridLayout(box);
    m_cartLength = new QDoubleSpinBox(box);
    m_cartLength->setObjectName(QStringLiteral("machineCartLength"));
    m_cartLength->setDecimals(2);
    m_cartLength->setRange(0.01, 1e6);
    m_cartLength->setValue(std::max(0.01, std::round(m_model->robot().size() / 100.0)));
    m_cartSize = m_model->robot().size();
    // The step is a length in the robot's units: a robot of another size (a preset at ¼ scale,
    // a robot file in metres) gets the same step relative to its size.
    connect(m_model, &RobotModel::robotChanged, this, [this] {
        const double size = m_model->robot().size();
        const double scaled = m_cartLength->value() * size / m_cartSize;
        // Two decimals are shown: keep three significant digits of the scaled step.
        const double digits = std::pow(10.0, std::floor(std::log10(scaled)) - 2);
        m_cartLength->setValue(std::round(scaled / digits) * digits);
        m_cartSize = size;
    });
    m_cartAngle = new QDoubleSpinBox(box);
    m_cartAngle->setObjectName(QStringLiteral("machineCartAngle"));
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
            b->setObjectName(QStringLiteral("machineCart%1%2").arg(a).arg(direction < 0 ? "minus" : "plus"));
            m_cart[a][d] = b;
            grid->addWidget(b, 1 + a, 1 + d);
            connect(b, &QPushButton::clicked, this, [this, a, direction] { cartesianJog(a, direction); });
        }
    }
    return box;
}

QWidget* MachinePanel::buildActions() {
    auto* box = new QGroupBox(tr("Machine"), this);
    auto* grid = new QGridLayout(box);
    m_goTo = new QPushButton(tr("Go to model pose"), box);
    m_goTo->setObjectName(QStringLiteral("machineGoTo"));
    m_follow = new QCheckBox(tr("Follow the model"), box);
    m_follow->setObjectName(QStringLiteral("machineFollow"));
    // Short labels (the dock is narrow, Spanish is longer); the details are in the tooltips.
    m_zeroModel = new QPushButton(tr("Set zero: model"), box);
    m_zeroModel->setToolTip(tr("Declare the machine to be at the cranks shown by the model now"));
    m_zeroHome = new QPushButton(tr("Set zero: home cranks"), box);
    m_zeroHome->setToolTip(tr("Declare the machine to be at the thesis home cranks (9°, 115°, 235°)"));
    m_hold = new QPushButton(tr("Hold"), box);
    m_resume = new QPushButton(tr("Resume"), box);
    m_reset = new QPushButton(tr("Reset"), box);
    m_unlock = new QPushButton(tr("Unlock"), box);
    m_home = new QPushButton(tr("Homing cycle"), box);
    m_home->setToolTip(tr("Run the controller's homing cycle ($H) to its limit switches; a machine without switches cannot home"));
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
    // Two equal columns, each at least as wide as its longest label (the dock widens for them).
    grid->setColumnStretch(0, 1);
    grid->setColumnStretch(1, 1);
    connect(m_goTo, &QPushButton::clicked, this, &MachinePanel::goToModelPose);
    connect(m_follow, &QCheckBox::toggled, this, [this](bool on) {
        m_controller->setFollow(on);
        if (on) onModelChanged();
    });
    connect(m_zeroModel, &QPushButton::clicked, this, &MachinePanel::setZeroAtModel);
    connect(m_zeroHome, &QPushButton::clicked, this, &MachinePanel::setZeroAtHome);
    connect(m_hold, &QPushButton::clicked, m_controller, &control::MachineController::hold);
    connect(m_resume, &QPushButton::clicked, m_controller, &control::MachineController::resume);
    connect(m_reset, &QPushButton::clicked, m_controller, &control::MachineController::reset);
    connect(m_unlock, &QPushButton::clicked, m_controller, &control::MachineController::unlock);
    connect(m_home, &QPushButton::clicked, m_controller, &control::MachineController::home);
    connect(m_configure, &QPushButton::clicked, this, &MachinePanel::askToConfigure);
    connect(m_motors, &QPushButton::clicked, this, &MachinePanel::editMotors);
    return box;
}

void MachinePanel::askToConfigure() {
    // What the controller stores now first, so that the user sees what would change.
    drive::Machine* m = machine();
    connect(m, &drive::Machine::settingsRead, this, [this](const drive::ControllerSettings& read) {
        using S = drive::ControllerSettings::Status;
        if (read.status == S::Refused) {
            showMessage(tr("Cannot read the controller's settings: %1").arg(read.detail), true);
            return;
        }
        if (read.status == S::NotStored) return configureNow();
        const QString kinds[] = {tr("steps per crank degree"), tr("maximum rate [°/min]"), tr("acceleration [°/s²]"), tr("travel [°]")};
        QStringList rows;
        for (const QByteArray& line : drive::grbl::settingsLines(m_session->motors())) {
            const qsizetype eq = line.indexOf('=');
            const int n = line.mid(1, eq - 1).toInt();
            const auto old = read.values.find(n);
            const QString was = old == read.values.end() ? tr("(not reported)") : old->second;
            const QString now = QString::fromLatin1(line.mid(eq + 1));
            rows << tr("$%1  M%2 %3:  %4 → %5%6")
                        .arg(n)
                        .arg(n % 10 + 1)
                        .arg(kinds[(n / 10) % 10])
                        .arg(was, now, old != read.values.end() && sameSetting(was, now) ? QString() : tr("   (changes)"));
        }
        auto* box = new QMessageBox(QMessageBox::Question, tr("Configure the controller"),
                                    tr("Configure writes the motor settings into the controller's stored settings:"), QMessageBox::NoButton, this);
        box->setObjectName(QStringLiteral("configureConfirmation"));
        box->setInformativeText(rows.join(QLatin1Char('\n')));
        box->addButton(tr("Write them"), QMessageBox::AcceptRole);
        box->addButton(QMessageBox::Cancel);
        box->setAttribute(Qt::WA_DeleteOnClose);
        connect(box, &QMessageBox::accepted, this, &MachinePanel::configureNow);
        box->open();
    }, Qt::SingleShotConnection);
    m->readSettings();
}

void MachinePanel::configureNow() {
    drive::Machine* m = machine();
    connect(m, &drive::Machine::configured, this, [this](const drive::RequestOutcome& outcome) {
        const bool ok = outcome.confirmed();
        showMessage(ok ? tr("Controller configured from the motor settings") : tr("Configuration failed: %1").arg(outcome.detail), !ok);
    }, Qt::SingleShotConnection);
    m->configure();
}

void MachinePanel::refreshPorts() {
    const QString current = m_port->currentText();
    m_port->clear();
    for (const QSerialPortInfo& info : QSerialPortInfo::availablePorts()) {
        const QString label = info.description().isEmpty() ? info.systemLocation()
                                                            : info.systemLocation() + QStringLiteral(" — ") + info.description();
        m_port->addItem(label, info.systemLocation());
    }
    if (!current.isEmpty()) m_port->setCurrentText(current);
}

void MachinePanel::toggleConnection() {
    if (machine()->state() != drive::MachineState::Disconnected) {
        m_controller->setFollow(false);
        machine()->disconnectMachine();
        return;
    }
    const auto backend = static_cast<control::Backend>(m_backend->currentData().toInt());
    switch (backend) {
    case control::Backend::Simulated:
        if (m_session->backend() != control::Backend::Simulated) m_session->useSimulated();
        break;
    case control::Backend::Grbl: {
        // An item's data is its device path; typed text is taken as a path as it is.
        const int idx = m_port->findText(m_port->currentText());
        const QString path = idx >= 0 ? m_port->itemData(idx).toString() : m_port->currentText().trimmed();
        if (path.isEmpty()) {
            showMessage(tr("Choose a serial port or type its path"), true);
            return;
        }
        drive::GrblOptions options = m_session->grblOptions();
        options.baud = m_baud->currentData().toInt();
        m_session->useGrbl(path, options);
        break;
    }
    case control::Backend::Parport: {
        drive::ParportConfig config = m_session->parportConfig();
        config.device = m_parport->text().trimmed().toStdString();
        if (config.device.empty()) {
            showMessage(tr("Type the parallel port device, e.g. /dev/parport0"), true);
            return;
        }
        if (auto why = m_session->setParportConfig(config)) {
            showMessage(*why, true);
            return;
        }
        m_session->useParport(config);
        break;
    }
    }
    showMessage({}, false);
    machine()->connectMachine();
}

double MachinePanel::jogSpeed() const { return m_speed->value(); }

bool MachinePanel::accepted(const drive::Refused& refused, const QString& action) {
    if (!refused) {
        if (m_shownRefusal) showMessage({}, false);
        return true;
    }
    // The panel names its own button; every other reason is the controller's to explain.
    const QString why = refused->reason == drive::Refusal::Reason::Estop
                            ? tr("the E-stop is latched: press Clear E-stop when the machine is safe")
                            : refused->text;
    showMessage(tr("%1 refused: %2").arg(action, why), true);
    m_shownRefusal = refused->reason;
    return false;
}

void MachinePanel::jogPressed(int motor, int direction) {
    const auto step = static_cast<JogStep>(m_step->currentIndex());
    const double speed = jogSpeed();
    switch (step) {
    case JogStep::Continuous:
        m_heldButton = accepted(m_controller->startHeldJog(motor, direction, speed), tr("Jog"));
        return;
    case JogStep::OneStep: accepted(m_controller->jogOneStep(motor, direction, speed), tr("Jog")); return;
    case JogStep::Tenth: accepted(m_controller->jogBy(motor, direction * 0.1, speed), tr("Jog")); return;
    case JogStep::One: accepted(m_controller->jogBy(motor, direction * 1.0, speed), tr("Jog")); return;
    case JogStep::Five: accepted(m_controller->jogBy(motor, direction * 5.0, speed), tr("Jog")); return;
    }
}

void MachinePanel::jogReleased() {
    if (!m_heldButton) return;
    m_heldButton = false;
    m_controller->releaseHeldJog();
}

void MachinePanel::keyPressEvent(QKeyEvent* event) {
    const std::optional<JogKey> jog = jogKey(event->key());
    if (!jog) {
        QWidget::keyPressEvent(event);
        return;
    }
    event->accept();
    if (event->isAutoRepeat()) return;  // still held: the jog goes on
    if (event->key() == m_heldKey) {
        // Pressed again within the release wait: an auto-repeat pair that was not marked.
        m_keyRelease.stop();
        return;
    }
    if (m_heldKey != 0 || m_heldButton) return;  // one held jog at a time
    if (accepted(m_controller->startHeldJog(jog->motor, jog->direction, jogSpeed()), tr("Jog")))
        m_heldKey = event->key();
}

void MachinePanel::keyReleaseEvent(QKeyEvent* event) {
    if (!jogKey(event->key()) || event->key() != m_heldKey) {
        QWidget::keyReleaseEvent(event);
        return;
    }
    event->accept();
    if (event->isAutoRepeat()) return;
    m_keyRelease.start();
}

void MachinePanel::releaseHeldKey() {
    m_keyRelease.stop();
    if (m_heldKey == 0) return;
    m_heldKey = 0;
    m_controller->releaseHeldJog();
}

void MachinePanel::changeEvent(QEvent* event) {
    // The release of a key held while the window loses focus never arrives here.
    if (event->type() == QEvent::ActivationChange && !isActiveWindow()) releaseHeldKey();
    QWidget::changeEvent(event);
}

void MachinePanel::hideEvent(QHideEvent* event) {
    releaseHeldKey();
    jogReleased();
    QWidget::hideEvent(event);
}

void MachinePanel::cartesianJog(int axis, int direction) {
    // The machine's own pose (the commanded cranks' assembly nearest the machine outline,
    // or the model pose when the machine has none), moved by one step.
    const Robot& robot = m_model->robot();
    const std::optional<Configuration> shown = m_model->machineConfiguration();
    const Pose hint = shown ? shown->pose : m_model->pose();
    const std::optional<Configuration> present = m_controller->presentConfiguration(robot, hint);
    Pose target = present ? present->pose : hint;
    if (axis == 0) target.x += direction * m_cartLength->value();
    if (axis == 1) target.y += direction * m_cartLength->value();
    if (axis == 2) target.phi += direction * degToRad(m_cartAngle->value());
    accepted(m_controller->movePlatform(robot, hint, target, jogSpeed()), tr("Platform jog"));
}

void MachinePanel::goToModelPose() {
    accepted(m_controller->moveAlong(m_model->robot(), m_model->pose(), m_model->cranks(), jogSpeed()),
             tr("Go to model pose"));
}

void MachinePanel::setZeroAtModel() {
    // The model's cranks as the machine's first turn, [0°, 360°).
    drive::CrankDegrees deg{};
    for (int i = 0; i < 3; ++i) deg[i] = wrapTwoPi(m_model->cranks().theta[i]) * 180.0 / kPi;
    accepted(m_controller->setZero(deg), tr("Set zero"));
}

void MachinePanel::setZeroAtHome() { accepted(m_controller->setZero(control::MachineController::homeCranks()), tr("Set zero")); }

void MachinePanel::emergencyStop() {
    if (machine()->state() == drive::MachineState::Disconnected) return;
    m_keyRelease.stop();
    m_heldKey = 0;
    m_heldButton = false;
    m_controller->emergencyStop();
}

void MachinePanel::clearEstop() {
    showMessage({}, false);
    m_controller->clearEstop();
}

void MachinePanel::onModelChanged() {
    if (m_controller->following())
        m_controller->follow(m_model->robot(), m_model->pose(), m_model->cranks(), jogSpeed());
}

void MachinePanel::onFollowChanged(const control::FollowChange& change) {
    {
        const QSignalBlocker block(m_follow);
        m_follow->setChecked(change.on());
    }
    if (change.kind == control::FollowChange::Kind::Ended) showMessage(tr("Follow stopped: %1").arg(change.why), true);
}

void MachinePanel::onStateChanged() {
    drive::Machine* m = machine();
    const bool latched = m_controller->estopLatched();
    if (latched) {
        m_state->setText(tr("%1 — E-STOP (drive: %2)").arg(m->description(), drive::stateName(m->state())));
        m_state->setStyleSheet(QStringLiteral("QLabel { color: white; background: #c00000; font-weight: bold;"
                                              " padding: 3px; }"));
    } else {
        m_state->setText(tr("%1 — %2").arg(m->description(), drive::stateName(m->state())));
        m_state->setStyleSheet(QString());
    }
    m_clearEstop->setVisible(latched);
    m_zero->setVisible(m->isConnected() && !m_controller->zeroed());
    const bool disconnected = m->state() == drive::MachineState::Disconnected;
    m_connect->setText(disconnected ? tr("Connect") : tr("Disconnect"));
    if (disconnected) {
        m_keyRelease.stop();
        m_heldKey = 0;
        m_heldButton = false;
        m_model->setMachineCranks(std::nullopt);
        // Whatever was refused concerned the machine that is gone.
        if (m_shownRefusal) showMessage({}, false);
    }
    clearStaleRefusal();
    // Connecting does not move the motors, but the positions become known.
    onPositionChanged();
    updateEnabled();
}

void MachinePanel::onPositionChanged() {
    drive::Machine* m = machine();
    const drive::Steps& p = m->position();
    for (int i = 0; i < 3; ++i) {
        const double deg = m_session->motors()[i].toDegrees(p[i]);
        m_positions[i]->setText(m->isConnected() ? tr("%1°  (%2 steps)").arg(deg, 0, 'f', 2).arg(p[i]) : tr("—"));
    }
    const auto cranks = m_session->reportedCranks();
    if (cranks || m_model->machineCranks()) m_model->setMachineCranks(cranks);
}

void MachinePanel::onMotionFinished(const drive::MotionOutcome& outcome) {
    using drive::MotionEnd;
    switch (outcome.end) {
    case MotionEnd::Done:
    case MotionEnd::Cancelled:  // a released jog: stopped short on purpose
        break;
    case MotionEnd::Stopped:
        // The E-stop and Reset say so themselves; anything else that stopped the motion
        // is worth a line.
        if (!m_controller->estopLatched() && !outcome.detail.isEmpty())
            showMessage(tr("Motion stopped: %1").arg(outcome.detail), false);
        break;
    case MotionEnd::Aborted:
    case MotionEnd::Lost: showMessage(tr("Move ended: %1").arg(outcome.detail), true); break;
    }
    clearStaleRefusal();
    updateEnabled();
}

void MachinePanel::clearStaleRefusal() {
    if (!m_shownRefusal) return;
    using R = drive::Refusal::Reason;
    const drive::Machine* m = machine();
    bool over = false;
    switch (*m_shownRefusal) {
    case R::NotConnected: over = m->isConnected(); break;
    case R::Estop: over = !m_controller->estopLatched(); break;
    case R::Busy: {
        const drive::Refused now = m->notReady();
        over = !m_controller->busy() && !(now && now->reason == R::Busy);
        break;
    }
    case R::Alarm: over = m->state() != drive::MachineState::Alarm; break;
    case R::NotZeroed: over = m_controller->zeroed(); break;
    case R::SoftLimit:
    case R::BadRequest:
    case R::PathRefused:
    case R::Controller: break;  // still true: the next request or a disconnect ends them
    }
    if (over) showMessage({}, false);
}

void MachinePanel::showMessage(const QString& text, bool isError) {
    m_shownRefusal.reset();
    m_message->setStyleSheet(isError ? QStringLiteral("color: #b00000;") : QString());
    m_message->setText(text);
    m_message->setToolTip(text);  // all of it, should it need more than its three lines
}

void MachinePanel::updateEnabled() {
    drive::Machine* m = machine();
    const bool connected = m->isConnected();
    const bool disconnected = m->state() == drive::MachineState::Disconnected;
    // Latched: nothing that can move the motors until the E-stop is cleared. Not zeroed:
    // relative jogs only, since an absolute target means nothing yet.
    const bool mayMove = connected && !m_controller->estopLatched();
    const bool mayMoveAbsolute = mayMove && m_controller->zeroed();
    m_backend->setEnabled(disconnected);
    m_backendPages->setEnabled(disconnected);
    for (auto& row : m_jog)
        for (auto* b : row) b->setEnabled(mayMove);
    for (auto& row : m_cart)
        for (auto* b : row) b->setEnabled(mayMoveAbsolute);
    for (QWidget* w : std::initializer_list<QWidget*>{m_goTo, m_follow}) w->setEnabled(mayMoveAbsolute);
    for (QWidget* w : std::initializer_list<QWidget*>{m_resume, m_home}) w->setEnabled(mayMove);
    for (QWidget* w : std::initializer_list<QWidget*>{m_zeroModel, m_zeroHome, m_hold, m_reset, m_unlock, m_configure})
        w->setEnabled(connected);
    m_motors->setEnabled(!m_controller->busy());
    // Whenever a machine is on the line, whatever else is going on.
    m_estop->setEnabled(!disconnected);
    m_startAfresh->setVisible(static_cast<control::Backend>(m_backend->currentData().toInt()) == control::Backend::Simulated);
    m_startAfresh->setEnabled(!m_controller->busy());
}

void MachinePanel::editMotors() {
    MachineMotorDialog dialog(m_session->motors(), this);
    if (dialog.exec() != QDialog::Accepted) return;
    if (auto why = m_session->setMotors(dialog.motors())) showMessage(tr("Motor settings refused: %1").arg(*why), true);
    else showMessage(tr("Motor settings saved"), false);
}

void MachinePanel::startAfresh() {
    // The button stands for the simulated machine, whichever drive was used last.
    if (machine()->state() == drive::MachineState::Disconnected && m_session->backend() != control::Backend::Simulated)
        m_session->useSimulated();
    if (accepted(m_controller->startAfresh(), tr("Start afresh"))) onStateChanged();
}

void MachinePanel::addConsole(control::MachineLog* log) {
    // The controls and the console share the space below the E-stop bar.
    auto* outer = qobject_cast<QVBoxLayout*>(layout());
    auto* scroll = findChild<QScrollArea*>(QStringLiteral("machineScroll"));
    if (!outer || !scroll || m_console) return;
    auto* tabs = new QTabWidget(this);
    tabs->setObjectName(QStringLiteral("machineTabs"));
    // The layout hands back the scroll area's old item, which is ours to delete.
    delete outer->replaceWidget(scroll, tabs);
    tabs->addTab(scroll, tr("Controls"));
    m_console = new MachineConsole(log, tabs);
    tabs->addTab(m_console, tr("Console"));
    connect(log, &control::MachineLog::writeFailed, this, [this](const QString& why) { showMessage(why, true); });
}

}  // namespace rrr
