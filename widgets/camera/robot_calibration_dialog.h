#pragma once
//! Tools → Calibrate robot…: the samples table (pose, commanded cranks, measured pose and its
//! σ), Take sample, Collect automatically (poses, speed, progress, Cancel), Load / Save
//! samples, Remove selected; Identify and its report (each parameter identified or fixed,
//! nominal → identified, the Jacobian's rank and condition, pose error before and after);
//! Save calibrated robot as… and Use in the studio. Layout over RobotCalibrator.

#include "robot_calibrator.h"

#include <QDialog>

#include <memory>

class QDoubleSpinBox;
class QHBoxLayout;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QSplitter;
class QTableWidget;

namespace rrr {

class CameraFeed;
class FeedPoseCamera;
class RobotModel;

class RobotCalibrationDialog : public QDialog {
    Q_OBJECT
public:
    //! `controller` and `feed` may be null (no machine, no camera). `camera` measures the
    //! platform; when null, the feed does (FeedPoseCamera). The feed's latest camera pose, when
    //! there is one, keeps the planned poses in its view.
    RobotCalibrationDialog(RobotModel* model, control::MachineController* controller, CameraFeed* feed,
                           control::PoseCamera* camera = nullptr, QWidget* parent = nullptr);
    ~RobotCalibrationDialog() override;

    RobotCalibrator* calibrator() const { return m_calibrator.get(); }
    //! The working mode a collection plans in: the machine's, else the model's.
    WorkingMode collectionMode() const;
    //! Which assembly of the machine's cranks it plans from: the one nearest the machine's pose
    //! in the view, else the model's pose.
    Pose collectionHint() const;

    //! What the buttons do; each returns the refusal (also shown), or nothing.
    [[nodiscard]] std::optional<QString> takeSample();
    [[nodiscard]] std::optional<QString> collect();
    [[nodiscard]] std::optional<QString> identify();
    [[nodiscard]] std::optional<QString> loadSamples(const QString& path);
    [[nodiscard]] std::optional<QString> saveSamples(const QString& path);
    [[nodiscard]] std::optional<QString> saveRobot(const QString& path);
    //! Loads the calibrated robot into the document (a geometry step of the undo history),
    //! keeping the pose when it reaches it, else at its home pose.
    [[nodiscard]] std::optional<QString> useInStudio();

    QTableWidget* samplesTable() const { return m_table; }
    QTableWidget* parametersTable() const { return m_params; }
    QLabel* reportLabel() const { return m_report; }
    QLabel* messageLabel() const { return m_message; }
    QProgressBar* progressBar() const { return m_progress; }
    QSpinBox* posesSpin() const { return m_poses; }
    QDoubleSpinBox* speedSpin() const { return m_speed; }
    QPushButton* takeButton() const { return m_take; }
    QPushButton* collectButton() const { return m_collect; }
    QPushButton* cancelButton() const { return m_cancel; }
    QPushButton* identifyButton() const { return m_identify; }
    QPushButton* saveRobotButton() const { return m_saveRobot; }
    QPushButton* useButton() const { return m_use; }
    QPushButton* removeButton() const { return m_remove; }

protected:
    void closeEvent(QCloseEvent* event) override;
    void reject() override;

private:
    // The constructor's parts, in the order it calls them.
    void buildSamplesBox(QSplitter* splitter);
    void buildIdentificationBox(QSplitter* splitter);
    QHBoxLayout* buildCloseRow();
    void wireButtons();
    void wireCalibrator();
    void wireMachine();

    void fillTable();
    void fillReport();
    void updateState();
    void showMessage(const QString& text, bool error);
    std::function<bool(const Pose&)> viewCheck() const;

    RobotModel* m_model;
    control::MachineController* m_controller;
    CameraFeed* m_feed;
    std::unique_ptr<FeedPoseCamera> m_feedCamera;
    std::unique_ptr<RobotCalibrator> m_calibrator;
    QTableWidget* m_table = nullptr;
    QTableWidget* m_params = nullptr;
    QLabel* m_info = nullptr;
    QLabel* m_report = nullptr;
    QLabel* m_message = nullptr;
    QProgressBar* m_progress = nullptr;
    QSpinBox* m_poses = nullptr;
    QDoubleSpinBox* m_speed = nullptr;
    QPushButton* m_take = nullptr;
    QPushButton* m_remove = nullptr;
    QPushButton* m_load = nullptr;
    QPushButton* m_save = nullptr;
    QPushButton* m_collect = nullptr;
    QPushButton* m_cancel = nullptr;
    QPushButton* m_identify = nullptr;
    QPushButton* m_saveRobot = nullptr;
    QPushButton* m_use = nullptr;
    QString m_savedRobotPath;
    bool m_hasCamera = false;
};

}  // namespace rrr
