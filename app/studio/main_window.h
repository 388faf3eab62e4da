#pragma once
//! The studio's main window: the robot view in the centre, the inverse, direct and machine
//! panels as docks, menus, toolbar and status bar. It holds no robot state: the model does.

#include <QMainWindow>

#include <optional>

class QActionGroup;
class QComboBox;
class QDockWidget;
class QLabel;
class QMenu;
class QToolBar;
class QToolButton;

namespace rrr {
class BaseJointDrag;
class CameraFeed;
class CameraPanel;
class DocumentHistory;
class GeometryPanel;
class NamedPoseList;
class NamedPosesPanel;
struct Session;
class PathModel;
class PathPanel;
class InkModel;
class MachinePanel;
class PausedRun;
class PathPlayer;
class PathPlots;
class PathRunPanel;
class PathTimeline;
class RobotCalibrationDialog;
class RobotModel;
class RobotView;
class InversePanel;
class DirectPanel;
class EmergencyStop;
namespace control {
class MachineController;
class MachineLog;
}  // namespace control
}  // namespace rrr

namespace rrr::studio {

//! The documents a window shows, owned by the caller like the model (the Studio), so that
//! they outlive a window rebuilt in another language. Each may be null: the window leaves
//! out what would show it. Without a camera feed the window makes its own.
struct WindowDocuments {
    //! The path and its timeline: both or neither (the Path dock, the timeline and plots).
    PathModel* path = nullptr;
    PathPlayer* player = nullptr;
    //! The ink of the path played or run (the view's ink, File → Export drawing).
    InkModel* ink = nullptr;
    DocumentHistory* history = nullptr;
    NamedPoseList* poses = nullptr;
    CameraFeed* camera = nullptr;
};

//! The machine a window drives, owned by the caller. Without a controller there is no
//! Machine dock and nothing moves; with one the window shows its panel.
struct WindowMachine {
    control::MachineController* controller = nullptr;
    //! Where the machine panel's console reads the log from (may be null).
    control::MachineLog* log = nullptr;
    //! The studio's E-stop over the controller; without one the window makes its own.
    EmergencyStop* emergencyStop = nullptr;
    //! The path runs over the controller (Run on machine in the Path dock, with a path).
    PausedRun* run = nullptr;
};

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    MainWindow(RobotModel* model, const QString& language, WindowDocuments documents = {}, WindowMachine machine = {},
               QWidget* parent = nullptr);

    GeometryPanel* geometryPanel() const { return m_geometry; }
    BaseJointDrag* baseJointDrag() const { return m_baseDrag; }
    //! The Poses dock's panel; null without named poses.
    NamedPosesPanel* namedPosesPanel() const { return m_posesPanel; }

    //! Opens a session file into the documents, then its layers and view; the reason (naming the
    //! field and the file) when it is refused, in which case nothing changed.
    [[nodiscard]] std::optional<QString> openSessionFile(const QString& path);
    //! Writes the session to `path` and reads it back; the reason when it cannot.
    [[nodiscard]] std::optional<QString> saveSessionFile(const QString& path);
    //! Writes the model's robot as a robot file and reads it back; the robot's source becomes
    //! that file. The reason when it cannot.
    [[nodiscard]] std::optional<QString> saveRobotFile(const QString& path);
    //! The session file last opened or saved, or empty.
    const QString& sessionPath() const { return m_sessionPath; }
    //! The session of the documents, the layers and the view as they are now.
    Session currentSession() const;
    //! Takes a session's layers and framing (the documents are applySession()'s).
    void applySessionView(const Session& session);

    RobotView* view() const { return m_view; }
    InversePanel* inversePanel() const { return m_inverse; }
    DirectPanel* directPanel() const { return m_direct; }
    //! The Path dock's panel, timeline and plots; null without a path document.
    PathPanel* pathPanel() const { return m_pathPanel; }
    PathTimeline* pathTimeline() const { return m_timeline; }
    PathPlots* pathPlots() const { return m_plots; }
    //! Run on machine in the Path dock; null without a machine panel or a path document.
    PathRunPanel* pathRunPanel() const { return m_pathRun; }
    //! The ink of the path being played or run; null without a path.
    InkModel* inkModel() const { return m_ink; }
    //! The Camera dock's panel and its feed.
    CameraPanel* cameraPanel() const { return m_cameraPanel; }
    CameraFeed* cameraFeed() const { return m_camera; }
    //! The studio's E-stop; null without a machine panel.
    EmergencyStop* emergencyStop() const { return m_estop; }
    //! "E-stop latched" in the status bar, shown while it is.
    QLabel* estopLabel() const { return m_estopLabel; }
    //! The status bar's model (or machine) pose minus the measured one; hidden without a measurement.
    QLabel* cameraOffsetLabel() const { return m_cameraLabel; }

    //! Loads a preset or robot file into the model (which keeps where it came from); the
    //! reason when it cannot.
    [[nodiscard]] std::optional<QString> loadRobot(const QString& nameOrPath);
    //! loadRobot() with a message box on failure (menu and toolbar).
    bool openRobot(const QString& nameOrPath);
    //! Tells the user why the robot asked for at start could not be used (message box, not
    //! modal, and the status bar), the default robot being shown instead.
    void showStartupError(const QString& text);
    //! Tells the user why a pose, cranks or working mode given at start was refused (message
    //! box, not modal, and the status bar); the robot stays where it was.
    void showStartupRefusal(const QString& text);
    //! Restores the window geometry, dock layout and overlay choices.
    void restoreLayout();
    //! Shows the user manual in the window's language.
    void showManual();
    void showShortcuts();
    //! Tools → Calibrate robot… (and the Camera dock's button): shows the calibration dialog,
    //! made on first use and kept, with its samples, for the window's life.
    RobotCalibrationDialog* showRobotCalibration();

    //! With unsaved session changes, asks whether to save them (Save, Discard, Cancel); true
    //! when the window may close (saved or discarded, or nothing to save).
    bool confirmDiscard();

signals:
    //! The user picked another interface language ("en", "es").
    void languageRequested(const QString& language);

protected:
    void closeEvent(QCloseEvent* event) override;
    bool event(QEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

private:
    //! The constructor's parts, in order: the Machine dock (returned, or null without a
    //! controller) and the Path dock with its run panel, timeline and plots; the designer's
    //! Geometry, Poses and History docks; the Camera dock; the status bar's labels.
    QDockWidget* buildMachineAndPathDocks(const WindowMachine& machine);
    void buildDesignerDocks(QDockWidget* directDock);
    void buildCameraDock(QDockWidget* machineDock, QDockWidget* directDock);
    void buildStatusBar();
    void buildActions(const QString& language);
    void buildDocumentActions(QMenu* file, QMenu* edit);
    void rebuildRecentMenu();
    void openSessionDialog();
    //! True when the session was saved.
    bool saveSessionDialog(bool askPath);
    void saveRobotDialog();
    void openRobotFile();
    void exportImage();
    //! File > Export drawing…: the ink as SVG or PNG at true scale.
    void exportDrawing();
    void copyImage();
    void about();
    void updateStatus();
    void updateCameraStatus();
    //! The toolbar's E-STOP (first, so that it never goes into the overflow) and the status
    //! bar's latch.
    void buildEmergencyStop(QToolBar* bar);
    void updateEstopLook(bool latched);
    void updateRobotChooser();
    void saveLayout();
    //! Narrows the side docks (and lowers the bottom one) so that the view keeps half the
    //! window's width; looks again up to `tries` times as the layout follows.
    void keepViewWide(int tries);

    RobotModel* m_model;
    RobotView* m_view;
    InversePanel* m_inverse;
    DirectPanel* m_direct;
    MachinePanel* m_machine = nullptr;
    PathPanel* m_pathPanel = nullptr;
    PathTimeline* m_timeline = nullptr;
    PathPlots* m_plots = nullptr;
    PathRunPanel* m_pathRun = nullptr;
    QComboBox* m_robotChooser = nullptr;
    QLabel* m_poseLabel;
    QLabel* m_modeLabel;
    QLabel* m_singularLabel;
    QLabel* m_cameraLabel = nullptr;
    EmergencyStop* m_estop = nullptr;
    QLabel* m_estopLabel = nullptr;
    QToolButton* m_estopButton = nullptr;
    CameraFeed* m_camera = nullptr;
    CameraPanel* m_cameraPanel = nullptr;
    WindowDocuments m_documents;
    control::MachineController* m_controller = nullptr;
    PathModel* m_pathModel = nullptr;
    InkModel* m_ink = nullptr;
    QString m_language;
    GeometryPanel* m_geometry = nullptr;
    BaseJointDrag* m_baseDrag = nullptr;
    NamedPosesPanel* m_posesPanel = nullptr;
    QMenu* m_recentMenu = nullptr;
    QString m_sessionPath;
    RobotCalibrationDialog* m_calibration = nullptr;
};

}  // namespace rrr::studio
