#pragma once
//! Machine panel: connect to the stepper drive, jog the motors or the platform, send the
//! robot to the model pose or let it follow, set zero, E-stop. Observes a RobotModel and a
//! MachineSession; never blocks (every drive call returns at once).

#include "robot_model.h"

#include "drive/machine_session.h"

#include <QTimer>
#include <QWidget>

#include <array>
#include <optional>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QStackedWidget;

namespace rrr {

//! The machine panel of the studio.
class JogPanel : public QWidget {
    Q_OBJECT
public:
    //! Keys while the panel has focus: Q/A, W/S, E/D jog M1, M2, M3 (+/−) while held; Esc
    //! is the E-stop anywhere in the window.
    JogPanel(RobotModel* model, drive::MachineSession* session, QWidget* parent = nullptr);

    //! Step sizes of the joint jog, in the order of stepBox().
    enum class JogStep { Continuous, OneStep, Tenth, One, Five };

    //! Simulated, GRBL (serial), Parallel port.
    QComboBox* backendBox() const { return m_backend; }
    //! Serial ports found, editable for any path.
    QComboBox* portBox() const { return m_port; }
    //! Serial speed (115200 by default).
    QComboBox* baudBox() const { return m_baud; }
    //! Parallel port device path.
    QLineEdit* parportEdit() const { return m_parport; }
    //! Connect / Disconnect.
    QPushButton* connectButton() const { return m_connect; }
    //! Backend and machine state.
    QLabel* stateLabel() const { return m_state; }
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
    //! Moves the machine to the model's cranks, coordinated.
    QPushButton* goToModelButton() const { return m_goTo; }
    //! The machine follows model changes (at most 10 moves/s).
    QCheckBox* followCheck() const { return m_follow; }
    //! E-stop, enabled whenever connected; above the scrolling part, so always in view.
    QPushButton* estopButton() const { return m_estop; }
    //! Clears the E-stop latch; shown only while latched.
    QPushButton* clearEstopButton() const { return m_clearEstop; }
    //! After an E-stop the panel refuses motion until the user clears it (or disconnects),
    //! whatever state the drive reports (a simulated machine is simply Idle again).
    bool estopLatched() const { return m_estopLatched; }
    //! Refusals, errors and controller messages.
    QLabel* messageLabel() const { return m_message; }

public slots:
    void toggleConnection();
    void refreshPorts();
    //! Jog cancel + feed hold (GRBL) or pulses off (parallel port).
    void emergencyStop();
    void goToModelPose();
    //! Declares the machine to be at the model's cranks now.
    void setZeroAtModel();
    //! Declares the machine to be at the thesis home cranks (9°, 115°, 235°).
    void setZeroAtHome();
    //! Ends the E-stop latch: motion is allowed again.
    void clearEstop();

protected:
    void keyPressEvent(QKeyEvent* event) override;
    void keyReleaseEvent(QKeyEvent* event) override;

private:
    QWidget* buildSafetyBar();
    QWidget* buildConnection();
    QWidget* buildJointJog();
    QWidget* buildCartesianJog();
    QWidget* buildActions();
    void jogPressed(int motor, int direction);
    void jogReleased();
    void cartesianJog(int axis, int direction);
    void onModelChanged();
    void followTick();
    void onStateChanged();
    void onPositionChanged();
    void onMotionFinished(bool ok, const QString& reason);
    void showMessage(const QString& text, bool isError);
    void refuse(const QString& text);
    void updateEnabled();
    void editMotors();
    double jogSpeed() const;
    bool refusedByEstop();

    RobotModel* m_model;
    drive::MachineSession* m_session;
    QComboBox* m_backend = nullptr;
    QStackedWidget* m_backendPages = nullptr;
    QComboBox* m_port = nullptr;
    QPushButton* m_refresh = nullptr;
    QComboBox* m_baud = nullptr;
    QLineEdit* m_parport = nullptr;
    QPushButton* m_connect = nullptr;
    QLabel* m_state = nullptr;
    std::array<QLabel*, 3> m_positions{};
    QComboBox* m_step = nullptr;
    QDoubleSpinBox* m_speed = nullptr;
    std::array<std::array<QPushButton*, 2>, 3> m_jog{};
    std::array<std::array<QPushButton*, 2>, 3> m_cart{};
    QDoubleSpinBox* m_cartLength = nullptr;
    QDoubleSpinBox* m_cartAngle = nullptr;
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
    QTimer m_followTimer;
    bool m_followPending = false;
    bool m_continuousJog = false;
    int m_heldKey = 0;
    bool m_estopLatched = false;
};

}  // namespace rrr
