#include "main_window.h"

#include "emergency_stop.h"
#include "machine_panel.h"
#include "map_panel.h"
#include "panel_util.h"
#include "session_settings.h"

#include "base_joint_drag.h"
#include "camera_feed.h"
#include "camera_panel.h"
#include "direct_panel.h"
#include "document_history.h"
#include "export_dialog.h"
#include "geometry_panel.h"
#include "help_window.h"
#include "named_poses_panel.h"
#include "view_hint.h"
#include "image_export.h"
#include "ink_export.h"
#include "ink_model.h"
#include "inverse_panel.h"
#include "path_model.h"
#include "path_panel.h"
#include "path_player.h"
#include "path_plots.h"
#include "path_run_panel.h"
#include "path_timeline.h"
#include "robot_calibration_dialog.h"
#include "robot_model.h"
#include "robot_view.h"

#include "io/robot_file.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QClipboard>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QInputDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QResizeEvent>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QStatusBar>
#include <QTabBar>
#include <QToolBar>
#include <QToolButton>
#include <QUndoView>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace rrr::studio {

namespace {

// The narrowest a dock may be made: in a small window a panel scrolls sideways rather than
// squeezing the robot view ([px]; about the Inverse panel's fields and their labels). How wide
// the docks are is MainWindow::keepViewWide()'s choice.
constexpr int kNarrowDock_px = 220;

// Keeps a scroll area as wide as its content's minimum, up to kNarrowDock_px (a narrower dock
// scrolls sideways): the content's minimum grows when widgets are shown or their texts change
// (another backend, connected, another language).
class MinimumWidthTracker : public QObject {
public:
    MinimumWidthTracker(QScrollArea* scroll, QWidget* content) : QObject(scroll), m_scroll(scroll), m_content(content) {
        content->installEventFilter(this);
        scroll->installEventFilter(this);
        update();
    }
    bool eventFilter(QObject* watched, QEvent* event) override {
        if (watched == m_content && event->type() == QEvent::LayoutRequest) update();
        if (watched == m_scroll && event->type() == QEvent::Resize) updateScrollBar();
        return false;
    }
    void update() {
        m_full = m_content->minimumSizeHint().width() + m_scroll->verticalScrollBar()->sizeHint().width();
        m_scroll->setMinimumWidth(std::min(kNarrowDock_px, m_full));
        updateScrollBar();
    }

    // Sideways scrolling only for a dock made narrower than its panel (a small window), not for
    // the pixel or two a vertical scroll bar may take.
    void updateScrollBar() {
        const bool narrow = m_scroll->width() + 4 < m_full;
        m_scroll->setHorizontalScrollBarPolicy(narrow ? Qt::ScrollBarAsNeeded : Qt::ScrollBarAlwaysOff);
    }

private:
    QScrollArea* m_scroll;
    QWidget* m_content;
    int m_full = 0;  // the content's minimum width and a vertical scroll bar [px]
};

QDockWidget* dock(QMainWindow* window, QWidget* content, const QString& title, const QString& name) {
    auto* d = new QDockWidget(title, window);
    d->setObjectName(name);
    auto* scroll = new QScrollArea(d);
    scroll->setWidget(content);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    // Wide enough for the panel and a vertical scroll bar, so that a long message wraps
    // instead of widening the panel; sideways only when a small window makes the dock narrower
    // (MinimumWidthTracker sets the policy).
    new MinimumWidthTracker(scroll, content);
    // In a narrow dock a field goes under its label rather than past the dock's edge.
    for (QFormLayout* form : content->findChildren<QFormLayout*>()) form->setRowWrapPolicy(QFormLayout::WrapLongRows);
    d->setWidget(scroll);
    return d;
}

QIcon icon(const char* name) { return QIcon(QStringLiteral(":/icons/%1.svg").arg(QLatin1String(name))); }

}  // namespace

MainWindow::MainWindow(RobotModel* model, const QString& language, WindowDocuments documents, WindowMachine machine,
                       QWidget* parent)
    : QMainWindow(parent), m_model(model), m_documents(documents), m_controller(machine.controller), m_language(language) {
    setObjectName(QStringLiteral("mainWindow"));
    setWindowTitle(tr("RRR Studio") + QStringLiteral("[*]"));
    setWindowIcon(icon("rrr-studio"));
    setDockNestingEnabled(true);
    // The side docks take the full height (a small window keeps the Inverse panel's fields and
    // buttons in sight); the timeline and plots go under the view.
    setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
    setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);

    m_view = new RobotView(m_model, this);
    setCentralWidget(m_view);

    m_inverse = new InversePanel(m_model);
    m_direct = new DirectPanel(m_model);
    QDockWidget* inverseDock = dock(this, m_inverse, tr("Inverse"), QStringLiteral("inverseDock"));
    QDockWidget* directDock = dock(this, m_direct, tr("Direct"), QStringLiteral("directDock"));
    addDockWidget(Qt::RightDockWidgetArea, inverseDock);
    addDockWidget(Qt::RightDockWidgetArea, directDock);
    // Analysis maps, behind the direct panel.
    QDockWidget* mapDock = dock(this, new MapPanel(m_model, m_view), tr("Maps"), QStringLiteral("mapDock"));
    addDockWidget(Qt::RightDockWidgetArea, mapDock);
    tabifyDockWidget(directDock, mapDock);
    directDock->raise();
    QDockWidget* machineDock = buildMachineAndPathDocks(machine);
    buildDesignerDocks(directDock);
    buildCameraDock(machineDock, directDock);
    new ViewHint(m_view, m_model);
    buildStatusBar();

    buildActions(language);
    if (m_documents.player) {
        // The robot animates along the path with its trace.
        connect(m_documents.player, &PathPlayer::phaseChanged, this, [this](PathPlayer::Phase phase) {
            if (phase != PathPlayer::Phase::Playing) return;
            if (auto* a = findChild<QAction*>(QStringLiteral("showTrace"))) a->setChecked(true);
            if (auto* a = findChild<QAction*>(QStringLiteral("showInk"))) a->setChecked(true);
        });
    }
    if (m_pathRun) {
        // So does a run on the machine, the machine's reported pose beside it.
        connect(m_pathRun, &PathRunPanel::runStarted, this, [this] {
            if (auto* a = findChild<QAction*>(QStringLiteral("showTrace"))) a->setChecked(true);
            if (auto* a = findChild<QAction*>(QStringLiteral("showInk"))) a->setChecked(true);
        });
    }
    connect(m_model, &RobotModel::changed, this, &MainWindow::updateStatus);
    connect(m_model, &RobotModel::changed, this, &MainWindow::updateCameraStatus);
    connect(m_model, &RobotModel::issueChanged, this, &MainWindow::updateStatus);
    connect(m_model, &RobotModel::robotChanged, this, &MainWindow::updateRobotChooser);
    updateStatus();
    updateRobotChooser();
    m_view->setMeasuredPose(m_camera->measuredPose());
    resize(1400, 900);
    // The inverse panel needs only its own height; the rest goes to the direct panel, whose
    // assembly-mode list would otherwise be cut.
    // (Setting one direction before the window is shown collapses the other: set both.)
    resizeDocks({inverseDock}, {std::max(inverseDock->sizeHint().width(), directDock->sizeHint().width())},
                Qt::Horizontal);
    // The sizes are proportions of the dock area (about the window less its bars).
    const int inverseHeight = inverseDock->sizeHint().height();
    resizeDocks({inverseDock, directDock}, {inverseHeight, std::max(inverseHeight, height() - 150 - inverseHeight)},
                Qt::Vertical);
}

QDockWidget* MainWindow::buildMachineAndPathDocks(const WindowMachine& machine) {
    QDockWidget* machineDock = nullptr;
    if (m_controller) {
        m_machine = new MachinePanel(m_model, m_controller, machine.log);
        m_estop = machine.emergencyStop ? machine.emergencyStop : new EmergencyStop(m_controller, this);
        machineDock = dock(this, m_machine, tr("Machine"), QStringLiteral("machineDock"));
        addDockWidget(Qt::LeftDockWidgetArea, machineDock);
    }
    if (m_documents.path && m_documents.player) {
        m_pathModel = m_documents.path;
        m_view->setPathModel(m_documents.path);
        m_ink = m_documents.ink;
        if (m_ink) m_view->setInkModel(m_ink);
        m_pathPanel = new PathPanel(m_documents.path);
        QWidget* pathContent = m_pathPanel;
        if (m_controller && machine.run) {
            // Run on machine under the path, over the Machine dock's controller.
            pathContent = new QWidget;
            auto* column = new QVBoxLayout(pathContent);
            column->setContentsMargins(0, 0, 0, 0);
            column->addWidget(m_pathPanel);
            m_pathRun = new PathRunPanel(m_documents.path, machine.run, m_documents.player, pathContent);
            // Paused at an M0, the run is still under way: Esc stops it from any dialog too.
            m_estop->watchRun(machine.run);
            // The run's end where the eye is, whichever dock is in front.
            connect(m_pathRun, &PathRunPanel::resultShown, this,
                    [this](const QString& text) { statusBar()->showMessage(text, 20000); });
            column->addWidget(m_pathRun);
            column->addStretch();
        }
        QDockWidget* pathDock = dock(this, pathContent, tr("Path"), QStringLiteral("pathDock"));
        addDockWidget(Qt::LeftDockWidgetArea, pathDock);
        if (machineDock) tabifyDockWidget(machineDock, pathDock);
        // The machine panel in front: its E-stop and state are what must be seen first.
        if (machineDock) machineDock->raise();
        // Why a path gives nothing, in the status bar too (the dock's message may be scrolled away).
        connect(m_documents.path, &PathModel::changed, this, [this] {
            if (m_pathModel->state() == PathState::Invalid) statusBar()->showMessage(tr("Path: %1").arg(m_pathModel->error()), 10000);
        });
        connect(m_pathPanel, &PathPanel::exported, this, [this](const QString& file, int rows) {
            statusBar()->showMessage(tr("Saved %1 samples to %2 (read back)").arg(rows).arg(QFileInfo(file).fileName()), 6000);
        });
        connect(m_pathPanel, &PathPanel::videoExported, this, [this](const QString& file, int frames) {
            statusBar()->showMessage(tr("Saved a video of %1 frames to %2 (read back)").arg(frames).arg(QFileInfo(file).fileName()), 6000);
        });
        // The timeline over its plots, along the bottom.
        auto* bottom = new QWidget;
        auto* column = new QVBoxLayout(bottom);
        column->setContentsMargins(0, 0, 0, 0);
        column->setSpacing(0);
        m_timeline = new PathTimeline(m_documents.player, m_documents.path, bottom);
        m_plots = new PathPlots(m_documents.path, m_documents.player, bottom);
        column->addWidget(m_timeline);
        column->addWidget(m_plots, 1);
        auto* timelineDock = new QDockWidget(tr("Timeline and plots"), this);
        timelineDock->setObjectName(QStringLiteral("timelineDock"));
        timelineDock->setWidget(bottom);
        addDockWidget(Qt::BottomDockWidgetArea, timelineDock);
    }
    return machineDock;
}

void MainWindow::buildDesignerDocks(QDockWidget* directDock) {
    // The designer's docks: geometry (with the base joints' drag mode), named poses, history.
    m_geometry = new GeometryPanel(m_model);
    QDockWidget* geometryDock = dock(this, m_geometry, tr("Geometry"), QStringLiteral("geometryDock"));
    addDockWidget(Qt::RightDockWidgetArea, geometryDock);
    tabifyDockWidget(directDock, geometryDock);
    directDock->raise();
    m_baseDrag = new BaseJointDrag(m_view, m_model, this);
    connect(m_geometry, &GeometryPanel::dragBaseToggled, m_baseDrag, &BaseJointDrag::setEnabled);
    connect(m_baseDrag, &BaseJointDrag::refused, this, [this](const QString& text) {
        panel::showMessage(m_geometry->messageLabel(), text);
    });
    // A refused edit is said under its field and, where the eye may be, in the status bar.
    connect(m_geometry, &GeometryPanel::messageShown, this, [this](const QString& text) {
        if (!text.isEmpty()) statusBar()->showMessage(text, 10000);
    });
    if (m_documents.poses) {
        m_posesPanel = new NamedPosesPanel(m_documents.poses, m_model);
        QDockWidget* posesDock = dock(this, m_posesPanel, tr("Poses"), QStringLiteral("posesDock"));
        addDockWidget(Qt::RightDockWidgetArea, posesDock);
        tabifyDockWidget(geometryDock, posesDock);
        directDock->raise();
    }
    if (m_documents.history) {
        // Each accepted geometry value is a step of its own, however quickly the next follows.
        connect(m_geometry, &GeometryPanel::edited, m_documents.history, &DocumentHistory::endGesture);
        if (m_documents.poses) m_documents.history->setNamedPoses(m_documents.poses);
        auto* historyDock = new QDockWidget(tr("History"), this);
        historyDock->setObjectName(QStringLiteral("historyDock"));
        auto* undoView = new QUndoView(m_documents.history->stack(), historyDock);
        undoView->setObjectName(QStringLiteral("historyView"));
        undoView->setEmptyLabel(tr("<opened>"));
        historyDock->setWidget(undoView);
        addDockWidget(Qt::LeftDockWidgetArea, historyDock);
        historyDock->hide();
    }
}

void MainWindow::buildCameraDock(QDockWidget* machineDock, QDockWidget* directDock) {
    // The camera: its dock beside the machine's, its measured platform over the robot.
    m_camera = m_documents.camera ? m_documents.camera : new CameraFeed(this);
    m_cameraPanel = new CameraPanel(m_camera, m_model, m_controller);
    QDockWidget* cameraDock = dock(this, m_cameraPanel, tr("Camera"), QStringLiteral("cameraDock"));
    addDockWidget(machineDock ? Qt::LeftDockWidgetArea : Qt::RightDockWidgetArea, cameraDock);
    tabifyDockWidget(machineDock ? machineDock : directDock, cameraDock);
    (machineDock ? machineDock : directDock)->raise();
    const auto measured = [this] {
        m_view->setMeasuredPose(m_camera->measuredPose());
        updateCameraStatus();
    };
    connect(m_camera, &CameraFeed::frameChanged, this, measured);
    connect(m_camera, &CameraFeed::freshnessChanged, this, &MainWindow::updateCameraStatus);
    connect(m_cameraPanel, &CameraPanel::calibrateRobotRequested, this, &MainWindow::showRobotCalibration);
    connect(m_model, &RobotModel::machineCranksChanged, this, &MainWindow::updateCameraStatus);
}

void MainWindow::buildStatusBar() {
    m_poseLabel = new QLabel(this);
    m_poseLabel->setTextFormat(Qt::RichText);  // θ<sub>pot</sub>: an underscore gets clipped
    m_modeLabel = new QLabel(this);
    m_singularLabel = new QLabel(this);
    statusBar()->addWidget(m_poseLabel, 1);
    statusBar()->addPermanentWidget(m_modeLabel);
    statusBar()->addPermanentWidget(m_singularLabel);
    m_cameraLabel = new QLabel(this);
    m_cameraLabel->setObjectName(QStringLiteral("cameraOffset"));
    m_cameraLabel->setVisible(false);
    statusBar()->addPermanentWidget(m_cameraLabel);
    // A new robot without the tool point worked at: the model is back at P; say so.
    connect(m_model, &RobotModel::toolFellBack, this, [this](const QString& name) {
        statusBar()->showMessage(tr("This robot has no tool point “%1”: the pose, the path and the ink are P's again.")
                                     .arg(name),
                                 8000);
    });

}

void MainWindow::buildActions(const QString& language) {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* open = file->addAction(icon("open"), tr("&Open robot…"), this, &MainWindow::openRobotFile);
    open->setShortcut(QKeySequence::Open);
    QMenu* presets = file->addMenu(tr("Robot &preset"));
    for (const std::string& name : presetNames()) {
        const QString n = QString::fromStdString(name);
        presets->addAction(n, this, [this, n] { openRobot(n); });
    }
    buildDocumentActions(file, nullptr);
    file->addSeparator();
    QAction* exportAction = file->addAction(icon("export"), tr("&Export image…"), this, &MainWindow::exportImage);
    exportAction->setObjectName(QStringLiteral("exportImageAction"));
    exportAction->setShortcut(QKeySequence(tr("Ctrl+E")));
    if (m_ink) {
        QAction* drawing = file->addAction(tr("Export &drawing…"), this, &MainWindow::exportDrawing);
        drawing->setObjectName(QStringLiteral("exportDrawing"));
    }
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    // Ctrl+Q on every platform (the standard key has none on some).
    quit->setShortcut(QKeySequence(tr("Ctrl+Q")));

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    buildDocumentActions(nullptr, edit);
    QAction* copy = edit->addAction(tr("&Copy image"), this, &MainWindow::copyImage);
    copy->setShortcut(QKeySequence(tr("Ctrl+Shift+C")));

    QMenu* robot = menuBar()->addMenu(tr("&Robot"));
    QAction* home = robot->addAction(icon("home"), tr("&Home pose"), m_inverse, &InversePanel::home);
    home->setShortcut(QKeySequence(tr("Ctrl+H")));
    QAction* homeCranks = robot->addAction(tr("Home &cranks"), m_direct, &DirectPanel::home);
    homeCranks->setShortcut(QKeySequence(tr("Ctrl+Shift+H")));

    QMenu* view = menuBar()->addMenu(tr("&View"));
    QAction* fit = view->addAction(icon("fit"), tr("&Fit to robot"), m_view, &RobotView::fitToRobot);
    fit->setShortcut(QKeySequence(tr("Ctrl+0")));
    QAction* zoomIn = view->addAction(tr("Zoom &in"), m_view, &RobotView::zoomIn);
    zoomIn->setShortcut(QKeySequence::ZoomIn);
    QAction* zoomOut = view->addAction(tr("Zoom &out"), m_view, &RobotView::zoomOut);
    zoomOut->setShortcut(QKeySequence::ZoomOut);
    view->addSeparator();
    const auto toggle = [&](const char* iconName, const QString& text, const QString& key, bool on,
                            void (RobotView::*slot)(bool), const QString& name) {
        QAction* a = view->addAction(text);
        if (iconName) a->setIcon(icon(iconName));
        a->setObjectName(name);
        a->setCheckable(true);
        a->setChecked(on);
        if (!key.isEmpty()) a->setShortcut(QKeySequence(key));
        connect(a, &QAction::toggled, m_view, slot);
        return a;
    };
    const SceneOptions& o = m_view->scene().options();
    QAction* ghosts = toggle("ghosts", tr("&Other assembly modes"), tr("Ctrl+G"), o.ghosts, &RobotView::setShowGhosts,
                             QStringLiteral("showGhosts"));
    QAction* trace = toggle("trace", tr("&Trace of P"), tr("Ctrl+T"), o.trace, &RobotView::setShowTrace,
                            QStringLiteral("showTrace"));
    QAction* workspace = toggle("workspace", tr("&Workspace at this φ"), tr("Ctrl+W"), o.workspace,
                                &RobotView::setShowWorkspace, QStringLiteral("showWorkspace"));
    toggle(nullptr, tr("&Grid"), QString(), o.grid, &RobotView::setShowGrid, QStringLiteral("showGrid"));
    toggle(nullptr, tr("&Legend"), QString(), o.legend, &RobotView::setShowLegend, QStringLiteral("showLegend"));
    if (m_ink) {
        toggle(nullptr, tr("&Ink (pen down)"), tr("Ctrl+I"), o.ink, &RobotView::setShowInk, QStringLiteral("showInk"));
    }
    if (m_pathPanel) {
        toggle(nullptr, tr("&Path"), tr("Ctrl+Shift+P"), o.path, &RobotView::setShowPath, QStringLiteral("showPath"));
    }
    toggle(nullptr, tr("&Camera: measured platform"), QString(), o.camera, &RobotView::setShowCamera,
           QStringLiteral("showCamera"));
    view->addAction(tr("&Clear trace"), m_model, &RobotModel::clearTrace);
    view->addSeparator();
    for (QDockWidget* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());

    QMenu* tools = menuBar()->addMenu(tr("&Tools"));
    tools->setObjectName(QStringLiteral("toolsMenu"));
    QAction* calibrateCamera = tools->addAction(tr("&Calibrate camera…"), m_cameraPanel, &CameraPanel::showCalibrationDialog);
    calibrateCamera->setObjectName(QStringLiteral("calibrateCamera"));
    QAction* sheets = tools->addAction(tr("&Print marker sheets…"), m_cameraPanel, &CameraPanel::showSheetDialog);
    sheets->setObjectName(QStringLiteral("printMarkerSheets"));
    QAction* calibrate = tools->addAction(tr("Calibrate &robot…"), this, &MainWindow::showRobotCalibration);
    calibrate->setObjectName(QStringLiteral("calibrateRobot"));

    QMenu* lang = menuBar()->addMenu(tr("&Language"));
    auto* langs = new QActionGroup(this);
    for (const auto& [code, label] : {std::pair{QStringLiteral("en"), QStringLiteral("English")},
                                      std::pair{QStringLiteral("es"), QStringLiteral("Español")}}) {
        QAction* a = lang->addAction(label);
        a->setCheckable(true);
        a->setChecked(code == language);
        langs->addAction(a);
        // An init-capture: clang before 16 cannot capture a structured binding itself.
        connect(a, &QAction::triggered, this, [this, chosen = code, language] {
            if (chosen == language) return;
            // The window is rebuilt in the new language: keep its layout for the new one.
            saveLayout();
            emit languageRequested(chosen);
        });
    }

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    QAction* manual = help->addAction(tr("User &manual"), this, &MainWindow::showManual);
    manual->setObjectName(QStringLiteral("showManual"));
    manual->setShortcut(QKeySequence::HelpContents);
    QAction* keys = help->addAction(tr("&Keyboard shortcuts"), this, &MainWindow::showShortcuts);
    keys->setObjectName(QStringLiteral("showShortcuts"));
    help->addSeparator();
    help->addAction(tr("&About RRR Studio"), this, &MainWindow::about);

    QToolBar* bar = addToolBar(tr("Main"));
    bar->setObjectName(QStringLiteral("mainToolBar"));
    bar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    buildEmergencyStop(bar);
    bar->addWidget(new QLabel(tr(" Robot: "), bar));
    m_robotChooser = new QComboBox(bar);
    m_robotChooser->setObjectName(QStringLiteral("robotChooser"));
    m_robotChooser->setToolTip(tr("Robot preset or file"));
    m_robotChooser->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    for (const std::string& name : presetNames()) m_robotChooser->addItem(QString::fromStdString(name));
    // Presets by their name; the robot file's entry (see updateRobotChooser) by its path.
    connect(m_robotChooser, &QComboBox::activated, this, [this](int index) {
        const QString path = m_robotChooser->itemData(index).toString();
        openRobot(path.isEmpty() ? m_robotChooser->itemText(index) : path);
    });
    bar->addWidget(m_robotChooser);
    bar->addAction(open);
    bar->addSeparator();
    bar->addAction(home);
    bar->addAction(fit);
    bar->addSeparator();
    bar->addAction(ghosts);
    bar->addAction(trace);
    bar->addAction(workspace);
    bar->addSeparator();
    bar->addAction(exportAction);
}

void MainWindow::buildEmergencyStop(QToolBar* bar) {
    if (!m_estop) return;
    // First in the toolbar: a toolbar too narrow for its items hides the last ones in its »
    // overflow, never the first, whatever the language and the window's width.
    m_estopButton = new QToolButton(bar);
    m_estopButton->setObjectName(QStringLiteral("toolbarEstop"));
    m_estopButton->setDefaultAction(m_estop->action());
    m_estopButton->setToolButtonStyle(Qt::ToolButtonTextOnly);
    bar->addWidget(m_estopButton);
    bar->addSeparator();
    m_estopLabel = new QLabel(tr("E-stop latched"), this);
    m_estopLabel->setObjectName(QStringLiteral("estopLatched"));
    m_estopLabel->setStyleSheet(QStringLiteral("QLabel { color: white; background: #c00000; font-weight: bold; padding: 1px 6px; }"));
    statusBar()->addPermanentWidget(m_estopLabel);
    connect(m_estop, &EmergencyStop::latchChanged, this, &MainWindow::updateEstopLook);
    updateEstopLook(m_estop->latched());
}

void MainWindow::updateEstopLook(bool latched) {
    m_estopButton->setStyleSheet(latched ? QStringLiteral("QToolButton { background: #ff0000; color: white; font-weight: bold;"
                                                          " border: 3px solid #ffd000; padding: 2px 10px; }")
                                         : QStringLiteral("QToolButton { background: #c00000; color: white; font-weight: bold; padding: 2px 10px; }"
                                                          "QToolButton:disabled { background: #e0a0a0; }"));
    m_estopLabel->setVisible(latched);
    m_estopLabel->setToolTip(tr("Every motion is refused until Clear E-stop in the Machine panel."));
}

std::optional<QString> MainWindow::loadRobot(const QString& nameOrPath) {
    const std::optional<RobotRefusal> refusal = m_model->loadRobot(nameOrPath);
    // Also after a refusal: the chooser may show the preset that was picked but refused.
    updateRobotChooser();
    if (!refusal) return std::nullopt;
    if (refusal->reason == RobotRefusal::Reason::Invalid) {
        return tr("Cannot open the robot “%1”:\n%2").arg(nameOrPath, refusal->text);
    }
    return refusal->text;
}

bool MainWindow::openRobot(const QString& nameOrPath) {
    const std::optional<QString> error = loadRobot(nameOrPath);
    if (error) QMessageBox::warning(this, tr("Open robot"), *error);
    return !error;
}

void MainWindow::showStartupError(const QString& text) {
    // The reason may come as a clause ("cannot use …"); as a message it starts a sentence.
    const QString sentence = text.left(1).toUpper() + text.mid(1);
    const QString shown = tr("%1\n\nThe robot “%2” is shown instead.")
                              .arg(sentence, QString::fromStdString(m_model->robot().name()));
    auto* box = new QMessageBox(QMessageBox::Warning, tr("Open robot"), shown, QMessageBox::Ok, this);
    box->setObjectName(QStringLiteral("startupError"));
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
    statusBar()->showMessage(tr("The robot asked for could not be opened; see the message."));
}

void MainWindow::showStartupRefusal(const QString& text) {
    const QString shown = tr("The command line asked for something the robot cannot do:\n%1\n\n"
                             "The robot is shown as it was instead.")
                              .arg(text);
    auto* box = new QMessageBox(QMessageBox::Warning, tr("Start-up"), shown, QMessageBox::Ok, this);
    box->setObjectName(QStringLiteral("startupRefusal"));
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
    statusBar()->showMessage(tr("A start-up request was refused; see the message."));
}

void MainWindow::openRobotFile() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open robot"), QString(),
                                                      tr("Robot files (*.json);;All files (*)"));
    if (!path.isEmpty()) openRobot(path);
}

void MainWindow::exportDrawing() {
    const QString title = tr("Export drawing");
    if (!m_ink || m_ink->strokes().empty()) {
        QMessageBox::information(this, title, tr("There is no ink yet: play or run a path with the pen down first."));
        return;
    }
    QString filter;
    const QString path = QFileDialog::getSaveFileName(this, title, QStringLiteral("drawing.svg"),
                                                      tr("SVG drawing (*.svg);;PNG image (*.png)"), &filter);
    if (path.isEmpty()) return;
    double dpi = InkExport::kDefaultDpi;
    if (!path.endsWith(QLatin1String(".svg"), Qt::CaseInsensitive)) {
        bool ok = false;
        dpi = QInputDialog::getInt(this, title, tr("Resolution (dots per inch):"), static_cast<int>(InkExport::kDefaultDpi),
                                   static_cast<int>(InkExport::kMinDpi), static_cast<int>(InkExport::kMaxDpi), 50, &ok);
        if (!ok) return;
    }
    if (const auto error = InkExport::write(path, m_ink->strokes(), dpi)) {
        QMessageBox::warning(this, title, *error);
    } else {
        statusBar()->showMessage(tr("Exported the drawing to %1").arg(QFileInfo(path).fileName()), 4000);
    }
}

void MainWindow::exportImage() {
    ExportOptions initial;
    initial.scene = m_view->scene().options();
    initial.size = m_view->size().expandedTo(QSize(800, 600));
    ExportDialog dialog(*m_model, initial, this);
    if (dialog.exec() != QDialog::Accepted) return;
    const QString path = QFileDialog::getSaveFileName(this, tr("Export image"),
                                                      QString::fromStdString(m_model->robot().name()) +
                                                          QStringLiteral(".png"),
                                                      tr("PNG image (*.png);;SVG drawing (*.svg)"));
    if (path.isEmpty()) return;
    if (const auto error = ImageExport::write(path, *m_model, dialog.options())) {
        QMessageBox::warning(this, tr("Export image"), *error);
    } else {
        statusBar()->showMessage(tr("Exported %1").arg(QFileInfo(path).fileName()), 4000);
    }
}

void MainWindow::copyImage() {
    ExportOptions o;
    o.scene = m_view->scene().options();
    o.size = m_view->size();
    o.pixelRatio = m_view->devicePixelRatioF();
    QApplication::clipboard()->setImage(ImageExport::renderImage(*m_model, o));
    statusBar()->showMessage(tr("Image copied to the clipboard"), 3000);
}

void MainWindow::about() {
    QMessageBox::about(this, tr("About RRR Studio"),
                       tr("<h3>RRR Studio</h3><p>Kinematics of the planar 3-RRR parallel robot: inverse and "
                          "direct position problems, working and assembly modes, singularities and "
                          "workspace.</p><p>After the 2004 UNAM thesis “Análisis cinemático de un robot "
                          "paralelo planar de tres grados de libertad tipo RRR”.</p>") +
                           tr("<p>Version %1</p>").arg(QApplication::applicationVersion().isEmpty()
                                                           ? QStringLiteral(RRR_VERSION)
                                                           : QApplication::applicationVersion()));
}

void MainWindow::updateStatus() {
    const Pose p = m_model->pose();
    const QString units = panel::unitsName(m_model->robot());
    m_poseLabel->setText(tr("P = (%1, %2) %3 &nbsp; θ<sub>pot</sub> = %4°")
                             .arg(QString::number(p.x, 'f', 2), QString::number(p.y, 'f', 2), units,
                                  QString::number(wrap360(radToDeg(p.phi)), 'f', 2)));
    if (m_model->tool() != "P") {
        const Pose t = m_model->toolPose();
        m_poseLabel->setText(m_poseLabel->text() + tr(" &nbsp; %1 = (%2, %3) %4")
                                                       .arg(QString::fromStdString(m_model->tool()).toHtmlEscaped(),
                                                            QString::number(t.x, 'f', 2), QString::number(t.y, 'f', 2), units));
    }
    m_modeLabel->setText(tr("Working mode %1   Assembly %2/%3")
                             .arg(QString::fromStdString(m_model->workingMode().toString()))
                             .arg(m_model->assemblyIndex() + 1)
                             .arg(m_model->assemblyModes().size()));
    const SingularityMeasure& m = m_model->measure();
    QString text = tr("Singularity closeness: type I %1, type II %2")
                       .arg(QString::number(m.typeI, 'f', 3), QString::number(m.typeII, 'f', 3));
    if (m_model->singularity() == SingularityKind::TypeI) text += tr(" — near a type-I singularity (chain %1)").arg(m.typeIChain + 1);
    if (m_model->singularity() == SingularityKind::TypeII) text += tr(" — near a type-II singularity");
    m_singularLabel->setText(text);
    m_singularLabel->setStyleSheet(m_model->singularity() == SingularityKind::None
                                       ? QString()
                                       : QStringLiteral("color: #b45309; font-weight: bold;"));
}

RobotCalibrationDialog* MainWindow::showRobotCalibration() {
    // One dialog for the window's life: its samples stay when it is closed and opened again.
    if (!m_calibration) {
        m_calibration = new RobotCalibrationDialog(m_model, m_controller, m_camera, nullptr, this);
    }
    m_calibration->show();
    m_calibration->raise();
    m_calibration->activateWindow();
    return m_calibration;
}

void MainWindow::updateCameraStatus() {
    const std::optional<Pose> measured = m_camera->measuredPose();
    m_cameraLabel->setVisible(measured.has_value());
    if (!measured) return;
    // The machine's pose when one reports its cranks, else the model's.
    const std::optional<Configuration> machine = m_model->machineConfiguration();
    const PoseOffset d = poseOffset(machine ? machine->pose : m_model->pose(), *measured);
    const QString units = panel::unitsName(m_model->robot());
    const QString text = machine ? tr("Machine − camera: Δx %1, Δy %2 %3, Δφ %4°")
                                 : tr("Model − camera: Δx %1, Δy %2 %3, Δφ %4°");
    m_cameraLabel->setText(text.arg(QString::number(d.dx, 'f', 2), QString::number(d.dy, 'f', 2), units,
                                    QString::number(radToDeg(d.dphi), 'f', 3)));
    m_cameraLabel->setStyleSheet(m_camera->freshPose() ? QString() : QStringLiteral("color: #6b7280;"));
    m_cameraLabel->setToolTip(m_camera->freshPose() ? QString() : tr("The measurement is not recent"));
}

void MainWindow::updateRobotChooser() {
    const QString name = QString::fromStdString(m_model->robot().name());
    // [*]: the modified mark, shown while the session has unsaved changes.
    setWindowTitle(tr("%1[*] — RRR Studio").arg(name));
    if (!m_robotChooser) return;
    // A preset by its name; a robot file is none of them, whatever name it gives its robot:
    // it has an entry of its own after the presets, "name (file)", that reopens the file.
    const RobotSource& source = m_model->source();
    const QSignalBlocker block(m_robotChooser);
    const int presets = static_cast<int>(presetNames().size());
    while (m_robotChooser->count() > presets) m_robotChooser->removeItem(presets);
    if (source.kind == RobotSource::Kind::Preset) {
        m_robotChooser->setCurrentIndex(m_robotChooser->findText(source.nameOrPath));
        return;
    }
    // An edited robot comes from no file until it is saved.
    m_robotChooser->addItem(source.nameOrPath.isEmpty() ? tr("%1 (edited)").arg(name)
                                                        : tr("%1 (%2)").arg(name, QFileInfo(source.nameOrPath).fileName()),
                            source.nameOrPath);
    m_robotChooser->setItemData(presets, source.nameOrPath, Qt::ToolTipRole);
    m_robotChooser->setCurrentIndex(presets);
}

void MainWindow::restoreLayout() {
    QSettings s;
    restoreGeometry(s.value(QStringLiteral("window/geometry")).toByteArray());
    // Saved on a larger screen, or with another screen arrangement: the status bar could be
    // off screen.
    keepOnScreen(*this);
    restoreState(s.value(QStringLiteral("window/state")).toByteArray());
    for (const char* name : {"showGhosts", "showTrace", "showInk", "showWorkspace", "showGrid", "showLegend", "showPath", "showCamera"}) {
        const QString key = QStringLiteral("view/%1").arg(QLatin1String(name));
        if (auto* a = findChild<QAction*>(QLatin1String(name)); a && s.contains(key)) a->setChecked(s.value(key).toBool());
    }
}

void MainWindow::saveLayout() {
    QSettings s;
    s.setValue(QStringLiteral("window/geometry"), saveGeometry());
    s.setValue(QStringLiteral("window/state"), saveState());
    for (const char* name : {"showGhosts", "showTrace", "showInk", "showWorkspace", "showGrid", "showLegend", "showPath", "showCamera"}) {
        if (auto* a = findChild<QAction*>(QLatin1String(name))) {
            s.setValue(QStringLiteral("view/%1").arg(QLatin1String(name)), a->isChecked());
        }
    }
    saveSession(s, *m_model);
}

bool MainWindow::event(QEvent* event) {
    // Tabbed docks keep their whole titles: with more tabs than a narrow dock has room for,
    // the tab bar scrolls instead of shortening them to "D…" (the main window makes a tab bar
    // whenever docks are tabbed together, also later by the user).
    if (event->type() == QEvent::ChildPolished) {
        if (auto* bar = qobject_cast<QTabBar*>(static_cast<QChildEvent*>(event)->child())) {
            bar->setElideMode(Qt::ElideNone);
            bar->setUsesScrollButtons(true);
        }
    }
    return QMainWindow::event(event);
}

void MainWindow::resizeEvent(QResizeEvent* event) {
    QMainWindow::resizeEvent(event);
    // Once the layout has placed the docks for the new size.
    QMetaObject::invokeMethod(this, [this] { keepViewWide(3); }, Qt::QueuedConnection);
}

void MainWindow::keepViewWide(int tries) {
    // The view keeps at least half the width. The side docks get the width their panels ask
    // for when that leaves the view its half (wider if the user made them so); in a small
    // window they share what is left and scroll sideways. A view under half the height lowers
    // the timeline to a third of it.
    struct Area {
        QList<QDockWidget*> docks;
        int now = 0, wanted = 0;
        int floor = 0;  // the narrowest any of its docks (tabbed ones too) can be
    };
    Area left, right;
    QList<QDockWidget*> bottom;
    for (QDockWidget* d : findChildren<QDockWidget*>()) {
        if (!d->isFloating() && !d->isHidden() && (dockWidgetArea(d) == Qt::LeftDockWidgetArea || dockWidgetArea(d) == Qt::RightDockWidgetArea)) {
            Area& a = dockWidgetArea(d) == Qt::LeftDockWidgetArea ? left : right;
            a.floor = std::max({a.floor, d->minimumSizeHint().width(), d->minimumWidth()});
        }
        // (A dock behind another's tab is not on screen: its width is stale.)
        if (d->isFloating() || !d->isVisible() || d->visibleRegion().isEmpty()) continue;
        const Qt::DockWidgetArea where = dockWidgetArea(d);
        if (where == Qt::BottomDockWidgetArea) bottom << d;
        if (where != Qt::LeftDockWidgetArea && where != Qt::RightDockWidgetArea) continue;
        Area& a = where == Qt::LeftDockWidgetArea ? left : right;
        a.docks << d;
        a.now = std::max(a.now, d->width());
        int wanted = d->minimumSizeHint().width();
        // The panel's scroll area (the dock's widget, or inside it under a bar of its own).
        auto* scroll = qobject_cast<QScrollArea*>(d->widget());
        if (!scroll) scroll = d->findChild<QScrollArea*>();
        if (scroll && scroll->widget()) {
            // (The panel's own preferred width: some panels stretch down to a small minimum.)
            wanted = std::max(scroll->widget()->minimumSizeHint().width(), scroll->widget()->sizeHint().width()) +
                     scroll->verticalScrollBar()->sizeHint().width() +
                     (d->width() - scroll->viewport()->width() - scroll->verticalScrollBar()->width() * scroll->verticalScrollBar()->isVisible());
        }
        a.wanted = std::max(a.wanted, wanted);
    }
    // What the docks may have: the other half, less the separators.
    const int room = width() - width() / 2 - 12;
    for (Area* a : {&left, &right}) {
        if (a->docks.isEmpty()) a->floor = 0;
        a->wanted = std::max(a->wanted, a->floor);
    }
    int l = left.docks.isEmpty() ? 0 : std::max(left.now, left.wanted);
    int r = right.docks.isEmpty() ? 0 : std::max(right.now, right.wanted);
    if (l + r > room) {
        l = left.docks.isEmpty() ? 0 : left.wanted;
        r = right.docks.isEmpty() ? 0 : right.wanted;
        // Too wide still: each gives up its share of what it has above its floor.
        const int slack = (l - left.floor) + (r - right.floor);
        const int excess = l + r - room;
        if (excess > 0 && slack > 0) {
            const double cut = std::min(1.0, static_cast<double>(excess) / slack);
            l -= static_cast<int>(std::ceil((l - left.floor) * cut));
            r -= static_cast<int>(std::ceil((r - right.floor) * cut));
        }
    }
    QList<QDockWidget*> side;
    QList<int> widths;
    for (QDockWidget* d : left.docks) side << d, widths << l;
    for (QDockWidget* d : right.docks) side << d, widths << r;
    if ((!left.docks.isEmpty() && std::abs(l - left.now) > 2) || (!right.docks.isEmpty() && std::abs(r - right.now) > 2)) {
        resizeDocks(side, widths, Qt::Horizontal);
        // Checked again once the layout has followed (docks at their minimum give no more).
        if (tries > 1) QMetaObject::invokeMethod(this, [this, tries] { keepViewWide(tries - 1); }, Qt::QueuedConnection);
    }
    if (bottom.isEmpty() || m_view->height() >= height() / 2) return;
    const int tallest = height() / 3;
    QList<int> heights;
    for (QDockWidget* d : bottom) heights << std::min(d->height(), tallest);
    resizeDocks(bottom, heights, Qt::Vertical);
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!confirmDiscard()) {
        event->ignore();
        return;
    }
    saveLayout();
    m_camera->stop();
    QMainWindow::closeEvent(event);
}

}  // namespace rrr::studio
