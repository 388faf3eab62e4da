#pragma once
//! The studio's main window: the robot view in the centre, the inverse, direct and machine
//! panels as docks, menus, toolbar and status bar. It holds no robot state: the model does.

#include <QMainWindow>

#include <functional>
#include <optional>

class QActionGroup;
class QComboBox;
class QLabel;

namespace rrr {
class PathModel;
class PathPanel;
class PathPlayer;
class PathPlots;
class PathRunPanel;
class PathTimeline;
class RobotModel;
class RobotView;
class InversePanel;
class DirectPanel;
}  // namespace rrr

namespace rrr::studio {

//! The path document and its timeline (both or neither), owned by the caller like the model.
struct PathDocument {
    PathModel* path = nullptr;
    PathPlayer* player = nullptr;
};

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    //! Builds a machine panel for a parent widget (the MachinePanel), or none.
    using PanelFactory = std::function<QWidget*(QWidget* parent)>;
    MainWindow(RobotModel* model, const QString& language, PanelFactory machinePanel = {},
               PathDocument paths = {}, QWidget* parent = nullptr);

    RobotView* view() const { return m_view; }
    InversePanel* inversePanel() const { return m_inverse; }
    DirectPanel* directPanel() const { return m_direct; }
    //! The Path dock's panel, timeline and plots; null without a path document.
    PathPanel* pathPanel() const { return m_pathPanel; }
    PathTimeline* pathTimeline() const { return m_timeline; }
    PathPlots* pathPlots() const { return m_plots; }
    //! Run on machine in the Path dock; null without a machine panel or a path document.
    PathRunPanel* pathRunPanel() const { return m_pathRun; }

    //! Loads a preset or robot file into the model (which keeps where it came from); the
    //! reason when it cannot.
    std::optional<QString> loadRobot(const QString& nameOrPath);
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

signals:
    //! The user picked another interface language ("en", "es").
    void languageRequested(const QString& language);

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void buildActions(const QString& language);
    void openRobotFile();
    void exportImage();
    void copyImage();
    void about();
    void updateStatus();
    void updateRobotChooser();
    void saveLayout();

    RobotModel* m_model;
    RobotView* m_view;
    InversePanel* m_inverse;
    DirectPanel* m_direct;
    QWidget* m_machine = nullptr;
    PathPanel* m_pathPanel = nullptr;
    PathTimeline* m_timeline = nullptr;
    PathPlots* m_plots = nullptr;
    PathRunPanel* m_pathRun = nullptr;
    QComboBox* m_robotChooser = nullptr;
    QLabel* m_poseLabel;
    QLabel* m_modeLabel;
    QLabel* m_singularLabel;
};

}  // namespace rrr::studio
