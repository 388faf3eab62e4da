#pragma once
//! The Camera dock: the setup file and the source (camera, video file, image folder), Start,
//! Pause and Stop, the live picture with the markers outlined, the measured pose with its
//! error estimate, the frame rate and which markers are missing, the pose averaged over the
//! last N frames while the machine stands still (N chosen here), and Set zero from camera.
//! Layout over CameraFeed (the worker thread) and CameraZero.

#include "camera_feed.h"

#include <QWidget>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;

namespace rrr {

class CameraCalibrationDialog;
class CameraImageView;
class MarkerSheetDialog;
class RobotModel;
namespace control {
class MachineController;
}

class CameraPanel : public QWidget {
    Q_OBJECT
public:
    //! `controller` null: no Set zero from camera.
    CameraPanel(CameraFeed* feed, RobotModel* model, control::MachineController* controller = nullptr,
                QWidget* parent = nullptr);

    //! Loads a setup file into the feed; the reason when refused (also shown in the panel).
    [[nodiscard]] std::optional<QString> openSetup(const QString& path);
    //! Sets the source chooser (what the user would pick).
    void setSource(vision::SourceKind kind, const QString& location);
    //! Starts the feed from the chosen source; the reason when refused (also shown).
    [[nodiscard]] std::optional<QString> start();
    //! Set zero from camera; the reason when refused (also shown).
    [[nodiscard]] std::optional<QString> setZeroFromCamera();

    //! Loads a setup file, stopping the feed for it and starting it again if it was running.
    [[nodiscard]] std::optional<QString> reloadSetup(const QString& path);
    //! Opens (and keeps) the camera calibration and marker sheet dialogs.
    CameraCalibrationDialog* showCalibrationDialog();
    MarkerSheetDialog* showSheetDialog();

    CameraFeed* feed() const { return m_feed; }
    CameraImageView* imageView() const { return m_image; }
    QLabel* poseLabel() const { return m_pose; }
    QLabel* errorLabel() const { return m_error; }
    QLabel* rateLabel() const { return m_rate; }
    QLabel* statusLabel() const { return m_status; }
    QLabel* messageLabel() const { return m_message; }
    QLabel* averageLabel() const { return m_averageLabel; }
    QSpinBox* averageFramesBox() const { return m_averageFrames; }
    QPushButton* zeroButton() const { return m_zero; }
    QPushButton* startButton() const { return m_start; }
    QPushButton* pauseButton() const { return m_pause; }
    QPushButton* stopButton() const { return m_stop; }
    QCheckBox* loopBox() const { return m_loop; }
    QPushButton* calibrateButton() const { return m_calibrate; }
    QPushButton* sheetButton() const { return m_sheets; }
    QPushButton* calibrateRobotButton() const { return m_calibrateRobot; }

signals:
    //! "Calibrate robot…" was clicked: the window opens its robot calibration.
    void calibrateRobotRequested();

private:
    void chooseSetup();
    void browse();
    void updateFrame();
    void updateState();
    void updateZero();
    void updateAverage();
    void showMessage(const QString& text, bool error);
    vision::SourceKind kind() const;

    CameraFeed* m_feed;
    RobotModel* m_model;
    control::MachineController* m_controller;
    QLineEdit* m_setupEdit = nullptr;
    QComboBox* m_kind = nullptr;
    QLineEdit* m_location = nullptr;
    QPushButton* m_browse = nullptr;
    QCheckBox* m_loop = nullptr;
    QPushButton* m_start = nullptr;
    QPushButton* m_pause = nullptr;
    QPushButton* m_stop = nullptr;
    CameraImageView* m_image = nullptr;
    QLabel* m_pose = nullptr;
    QLabel* m_error = nullptr;
    QLabel* m_rate = nullptr;
    QLabel* m_status = nullptr;
    QSpinBox* m_averageFrames = nullptr;
    QLabel* m_averageLabel = nullptr;
    QPushButton* m_zero = nullptr;
    QLabel* m_message = nullptr;
    QPushButton* m_calibrateRobot = nullptr;
    bool m_zeroPending = false;
    QPushButton* m_calibrate = nullptr;
    QPushButton* m_sheets = nullptr;
    CameraCalibrationDialog* m_calibrationDialog = nullptr;
    MarkerSheetDialog* m_sheetDialog = nullptr;
};

}  // namespace rrr
