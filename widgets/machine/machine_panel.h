#pragma once
//! Machine panel: connect to the stepper drive, jog the motors or the platform, send the
//! robot to the model pose or let it follow, set zero, E-stop. Layout and wiring over a
//! control::MachineController, which owns every piece of machine behaviour (the E-stop
//! latch, commanded positions, held jogs, follow, set zero, the platform-move check); the
//! panel keeps only what the user is doing with it (which key or button is held) and what
//! it shows. Never blocks: every drive call returns at once.

#include "robot_model.h"

#include "control/machine_controller.h"
#include "drive/motion_outcome.h"

#include <QTimer>
#include <QWidget>

#include <array>
#include <optional>

class QAction;
class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QStackedWidget;

namespace rrr::control {
class MachineLog;
}

namespace rrr {

class MachineConsole;

//! The machine panel of the studio.
class MachinePanel : public QWidget {
    Q_OBJECT
public:
    //! Keys while the panel has focus: Q/A, W/S, E/D jog M1, M2, M3 (+/−) while held. Esc is
    //! the studio's E-stop (EmergencyStop), from anywhere.
    MachinePanel(RobotModel* model, control::MachineController* controller, QWidget* parent = nullptr);
    //! The same with a Console tab beside the controls, showing `log` (the machine log).
    MachinePanel(RobotModel* model, control::MachineController* controller, control::MachineLog* log, QWidget* parent = nullptr);
    ~MachinePanel() override;

    //! Step sizes of the joint jog, in the order of stepBox().
    enum class JogStep { Continuous, OneStep, Tenth, One, Five };

    //! Simulated, GRBL (serial), Parallel port.
    QComboBox* backendBox() const { return m_backend; }
    //! Serial ports found, editable for any path.
    QComboBox* portBox() const { return m_port; }
    //! Serial speed (115200 by default).
    QComboBox* baudBox() const { return m_baud; }
    //! Keep DTR up (clear HUPCL), so that an Arduino is not rebooted by every reconnect.
    QCheckBox* keepDtrCheck() const { return m_keepDtr; }
    //! GRBL: the pen's settle time after each M3/M5 [s] (drive/grbl/penSettle_s), 0 to 5.
    QDoubleSpinBox* penSettleSpin() const { return m_penSettle; }
    //! Parallel port device path.
    QLineEdit* parportEdit() const { return m_parport; }
    //! Connect / Disconnect.
    QPushButton* connectButton() const { return m_connect; }
    //! Backend and machine state (and the E-stop latch).
    QLabel* stateLabel() const { return m_state; }
    //! Shown while connected and the position is not known (controller.zeroed() false).
    QLabel* zeroLabel() const { return m_zero; }
    //! Reported crank angle and steps of `motor` (0..2).
    QLabel* positionLabel(int motor) const { return m_positions[motor]; }
    //! Joint jog step size, in JogStep order.
    QComboBox* stepBox() const { return m_step; }
    //! Speed of jogs and moves [°/s of the fastest crank].
    QDoubleSpinBox* speedSpin() const { return m_speed; }
    //! Joint jog button of `motor` (0..2) in `direction` (+1 / -1).
    QPushButton* jogButton(int motor, int direction) const { return m_jog[motor][direction > 0 ? 1 : 0]; }
    //! Cartesian jog button: axis 0 x, 1 y, 2 φ.
    QPushButton* cartesianButton(int axis, int direction) const { return m_cart[axis][direction > 0 ? 1 : 0]; }
    //! Platform jog step [robot units] and [°].
    QDoubleSpinBox* cartesianLengthSpin() const { return m_cartLength; }
    QDoubleSpinBox* cartesianAngleSpin() const { return m_cartAngle; }
    //! Moves the machine to the model's cranks, checked along the crank path.
    QPushButton* goToModelButton() const { return m_goTo; }
    //! The machine follows model changes (at most 10 moves/s).
    QCheckBox* followCheck() const { return m_follow; }
    QPushButton* holdButton() const { return m_hold; }
    QPushButton* resumeButton() const { return m_resume; }
    QPushButton* resetButton() const { return m_reset; }
    QPushButton* unlockButton() const { return m_unlock; }
    QPushButton* homeButton() const { return m_home; }
    QPushButton* configureButton() const { return m_configure; }
    QPushButton* zeroHomeButton() const { return m_zeroHome; }
    QPushButton* zeroModelButton() const { return m_zeroModel; }
    QPushButton* motorSettingsButton() const { return m_motors; }
    //! E-stop, enabled whenever a machine is on the line; above the scrolling part, so
    //! always in view.
    QPushButton* estopButton() const { return m_estop; }
    //! Clears the controller's E-stop latch; shown only while latched.
    QPushButton* clearEstopButton() const { return m_clearEstop; }
    //! Refusals, errors and controller messages.
    QLabel* messageLabel() const { return m_message; }
    //! The controller the panel lays out (shared with the path's Run on machine).
    control::MachineController* controller() const { return m_controller; }
    //! Starts the simulated machine afresh (shown while the Simulated drive is chosen).
    QPushButton* startAfreshButton() const { return m_startAfresh; }
    //! The Console tab, when the panel was given a log.
    MachineConsole* console() const { return m_console; }

public slots:
    void toggleConnection();
    void refreshPorts();
    //! The controller's E-stop: jog cancel, feed hold and reset (GRBL) or pulses off
    //! (parallel port), latched until cleared.
    void emergencyStop();
    void goToModelPose();
    //! Declares the machine to be at the model's cranks now.
    void setZeroAtModel();
    //! Declares the machine to be at the thesis home cranks (9°, 115°, 235°).
    void setZeroAtHome();
    //! Ends the E-stop latch: motion is allowed again.
    void clearEstop();
    //! Configure: reads what the controller stores, then asks before writing the motor
    //! settings ($100..$132), listing the old and new values (a window-modal question).
    void askToConfigure();

protected:
    void keyPressEvent(QKeyEvent* event) override;
    void keyReleaseEvent(QKeyEvent* event) override;
    void changeEvent(QEvent* event) override;
    void hideEvent(QHideEvent* event) override;

private:
    void configureNow();
    QWidget* buildSafetyBar();
    QWidget* buildConnection();
    QWidget* buildJointJog();
    QWidget* buildCartesianJog();
    QWidget* buildActions();
    void jogPressed(int motor, int direction);
    void jogReleased();
    void releaseHeldKey();
    void cartesianJog(int axis, int direction);
    void onModelChanged();
    void onFollowChanged(const control::FollowChange& change);
    void onStateChanged();
    void onPositionChanged();
    void onMotionFinished(const drive::MotionOutcome& outcome);
    void showMessage(const QString& text, bool isError);
    //! Shows a refusal of `action` ("Jog", "Go to model pose", …); false when refused.
    bool accepted(const drive::Refused& refused, const QString& action);
    //! Takes a refusal off the screen once what caused it is over.
    void clearStaleRefusal();
    void updateEnabled();
    void editMotors();
    void startAfresh();
    //! Puts the controls and a Console tab over `log` in tabs.
    void addConsole(control::MachineLog* log);
    double jogSpeed() const;
    drive::Machine* machine() const { return m_controller->machine(); }

    RobotModel* m_model;
    control::MachineController* m_controller;
    control::MachineSession* m_session;
    QComboBox* m_backend = nullptr;
    QStackedWidget* m_backendPages = nullptr;
    QComboBox* m_port = nullptr;
    QPushButton* m_refresh = nullptr;
    QComboBox* m_baud = nullptr;
    QCheckBox* m_keepDtr = nullptr;
    QDoubleSpinBox* m_penSettle = nullptr;
    QLineEdit* m_parport = nullptr;
    QPushButton* m_connect = nullptr;
    QLabel* m_state = nullptr;
    QLabel* m_zero = nullptr;
    std::array<QLabel*, 3> m_positions{};
    QComboBox* m_step = nullptr;
    QDoubleSpinBox* m_speed = nullptr;
    std::array<std::array<QPushButton*, 2>, 3> m_jog{};
    std::array<std::array<QPushButton*, 2>, 3> m_cart{};
    QDoubleSpinBox* m_cartLength = nullptr;
    QDoubleSpinBox* m_cartAngle = nullptr;
    double m_cartSize = 1.0;  //!< robot size the length step was chosen for
    QPushButton* m_goTo = nullptr;
    QCheckBox* m_follow = nullptr;
    QPushButton* m_zeroModel = nullptr;
    QPushButton* m_zeroHome = nullptr;
    QPushButton* m_hold = nullptr;
    QPushButton* m_resume = nullptr;
    QPushButton* m_reset = nullptr;
    QPushButton* m_unlock = nullptr;
    QPushButton* m_home = nullptr;
    QPushButton* m_configure = nullptr;
    QPushButton* m_motors = nullptr;
    QPushButton* m_estop = nullptr;
    QPushButton* m_clearEstop = nullptr;
    QLabel* m_message = nullptr;
    QPushButton* m_startAfresh = nullptr;
    MachineConsole* m_console = nullptr;

    // UI state only: what the user holds, and what kind of refusal is on screen.
    int m_heldKey = 0;             //!< the jog key held down (Qt::Key), 0 for none
    bool m_heldButton = false;     //!< a jog button is held in Continuous mode
    QTimer m_keyRelease;           //!< a key release waits this long for its auto-repeat press
    std::optional<drive::Refusal::Reason> m_shownRefusal;
};

}  // namespace rrr
