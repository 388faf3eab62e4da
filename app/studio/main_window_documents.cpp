// The main window's documents: sessions, saving the robot, recent files, undo and redo, help.
// Kept apart from main_window.cpp, which lays out the window.

#include "main_window.h"

#include "recent_files.h"

#include "document_history.h"
#include "help_window.h"
#include "named_poses.h"
#include "path_model.h"
#include "robot_model.h"
#include "robot_text.h"
#include "robot_view.h"
#include "session_document.h"
#include "undo_shortcut_router.h"

#include "io/robot_file.h"
#include "io/session_file.h"
#include "io/text_file.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>

namespace rrr::studio {

namespace {

// The view's layers as a session names them, and the window's actions that switch them.
constexpr std::pair<const char*, const char*> kLayers[] = {
    {"ghosts", "showGhosts"}, {"trace", "showTrace"},   {"workspace", "showWorkspace"},
    {"grid", "showGrid"},     {"legend", "showLegend"}, {"path", "showPath"}, {"ink", "showInk"},
    {"camera", "showCamera"}};

}  // namespace

void MainWindow::buildDocumentActions(QMenu* file, QMenu* edit) {
    if (file) {
        m_recentMenu = file->addMenu(tr("Open &recent"));
        m_recentMenu->setObjectName(QStringLiteral("recentMenu"));
        rebuildRecentMenu();
        QAction* saveRobot = file->addAction(tr("Save robot &as…"), this, &MainWindow::saveRobotDialog);
        saveRobot->setObjectName(QStringLiteral("saveRobotAs"));
        file->addSeparator();
        QAction* openSession = file->addAction(tr("Open &session…"), this, &MainWindow::openSessionDialog);
        openSession->setObjectName(QStringLiteral("openSession"));
        openSession->setShortcut(QKeySequence(tr("Ctrl+Shift+O")));
        QAction* save = file->addAction(tr("&Save session"), this, [this] { saveSessionDialog(false); });
        save->setObjectName(QStringLiteral("saveSession"));
        save->setShortcut(QKeySequence::Save);
        QAction* saveAs = file->addAction(tr("Save session as…"), this, [this] { saveSessionDialog(true); });
        saveAs->setObjectName(QStringLiteral("saveSessionAs"));
        saveAs->setShortcut(QKeySequence(tr("Ctrl+Shift+S")));
    }
    if (edit && m_documents.history) {
        QUndoStack* stack = m_documents.history->stack();
        QAction* undo = stack->createUndoAction(this, tr("&Undo"));
        undo->setObjectName(QStringLiteral("undo"));
        undo->setShortcut(QKeySequence(tr("Ctrl+Z")));
        QAction* redo = stack->createRedoAction(this, tr("&Redo"));
        redo->setObjectName(QStringLiteral("redo"));
        redo->setShortcuts({QKeySequence(tr("Ctrl+Shift+Z")), QKeySequence(tr("Ctrl+Y"))});
        edit->addAction(undo);
        edit->addAction(redo);
        // The keys reach them from a focused field too, once it has no typing to undo.
        qApp->installEventFilter(new UndoShortcutRouter(this));
        // The title's [*] while the session has changes not saved.
        setWindowModified(m_documents.history->modified());
        connect(stack, &QUndoStack::cleanChanged, this, [this](bool clean) { setWindowModified(!clean); });
        if (auto* historyDock = findChild<QDockWidget*>(QStringLiteral("historyDock"))) {
            QAction* show = historyDock->toggleViewAction();
            show->setText(tr("&History"));
            edit->addAction(show);
        }
        edit->addSeparator();
    }
}

void MainWindow::rebuildRecentMenu() {
    if (!m_recentMenu) return;
    m_recentMenu->clear();
    QSettings settings;
    const auto add = [this](RecentKind kind, const QStringList& files) {
        for (const QString& f : files) {
            QAction* a = m_recentMenu->addAction(QFileInfo(f).fileName(), this, [this, kind, f] {
                const bool ok = kind == RecentKind::Session ? !openSessionFile(f).has_value() : openRobot(f);
                if (!ok) {
                    QSettings s;
                    removeRecentFile(s, kind, f);
                    rebuildRecentMenu();
                }
            });
            a->setToolTip(f);
            a->setStatusTip(f);
        }
    };
    const QStringList robots = recentFiles(settings, RecentKind::Robot);
    const QStringList sessions = recentFiles(settings, RecentKind::Session);
    add(RecentKind::Session, sessions);
    if (!sessions.isEmpty() && !robots.isEmpty()) m_recentMenu->addSeparator();
    add(RecentKind::Robot, robots);
    m_recentMenu->setEnabled(!robots.isEmpty() || !sessions.isEmpty());
}

Session MainWindow::currentSession() const {
    Session s = captureSession(*m_model, m_pathModel, m_documents.poses);
    for (const auto& [layer, action] : kLayers) {
        if (const auto* a = findChild<QAction*>(QLatin1String(action))) s.overlays.emplace_back(layer, a->isChecked());
    }
    s.view = SessionView{m_view->transform().center(), m_view->transform().scale()};
    return s;
}

void MainWindow::applySessionView(const Session& session) {
    for (const auto& [layer, on] : session.overlays) {
        for (const auto& [name, action] : kLayers) {
            if (layer != name) continue;
            if (auto* a = findChild<QAction*>(QLatin1String(action))) a->setChecked(on);
        }
    }
    if (session.view) m_view->setView(session.view->centre, session.view->scale_px_per_unit);
}

std::optional<QString> MainWindow::openSessionFile(const QString& path) {
    Session session;
    try {
        session = loadSessionFile(path.toStdString());
    } catch (const std::exception& e) {
        return tr("Cannot open the session “%1”:\n%2").arg(QFileInfo(path).fileName(), robotErrorText(e));
    }
    if (const std::optional<QString> refusal =
            applySession(session, *m_model, m_pathModel, m_documents.poses)) {
        return tr("Cannot open the session “%1”:\n%2").arg(QFileInfo(path).fileName(), *refusal);
    }
    applySessionView(session);
    // The opened session is where undo starts.
    if (m_documents.history) m_documents.history->clear();
    m_sessionPath = QFileInfo(path).absoluteFilePath();
    QSettings settings;
    addRecentFile(settings, RecentKind::Session, m_sessionPath);
    rebuildRecentMenu();
    statusBar()->showMessage(tr("Opened the session %1").arg(QFileInfo(path).fileName()), 6000);
    return std::nullopt;
}

std::optional<QString> MainWindow::saveSessionFile(const QString& path) {
    try {
        rrr::saveSessionFile(path.toStdString(), currentSession());
    } catch (const std::exception& e) {
        return tr("Cannot save the session:\n%1").arg(robotErrorText(e));
    }
    m_sessionPath = QFileInfo(path).absoluteFilePath();
    if (m_documents.history) m_documents.history->markSaved();
    QSettings settings;
    addRecentFile(settings, RecentKind::Session, m_sessionPath);
    rebuildRecentMenu();
    statusBar()->showMessage(tr("Saved the session to %1 (read back)").arg(QFileInfo(path).fileName()), 6000);
    return std::nullopt;
}

std::optional<QString> MainWindow::saveRobotFile(const QString& path) {
    const Robot robot = m_model->robot();
    try {
        const std::string text = robotToJson(robot);
        writeTextFileVerified(path.toStdString(), text);
        // Read back through the robot-file reader: the file is a robot file, and the same robot.
        const Robot back = loadRobotFile(path.toStdString());
        if (robotToJson(back) != text) throw RobotError("file", RRR_TRANSLATE_NOOP("rrr::RobotError", "'%1' does not read back as written"), {path.toStdString()});
    } catch (const std::exception& e) {
        return tr("Cannot save the robot:\n%1").arg(robotErrorText(e));
    }
    // The robot now comes from that file; the pose stays. Saving is no edit: no undo step.
    if (m_documents.history) m_documents.history->setRecording(false);
    const bool taken = m_model->setRobotAt(robot, RobotSource::file(path), m_model->configuration());
    if (m_documents.history) m_documents.history->setRecording(true);
    if (!taken) return tr("The robot was saved, but the model refused it.");
    QSettings settings;
    addRecentFile(settings, RecentKind::Robot, path);
    rebuildRecentMenu();
    statusBar()->showMessage(tr("Saved the robot to %1 (read back)").arg(QFileInfo(path).fileName()), 6000);
    return std::nullopt;
}

void MainWindow::openSessionDialog() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open session"), QFileInfo(m_sessionPath).path(),
                                                      tr("RRR Studio sessions (*.rrr);;All files (*)"));
    if (path.isEmpty()) return;
    if (const auto error = openSessionFile(path)) QMessageBox::warning(this, tr("Open session"), *error);
}

bool MainWindow::saveSessionDialog(bool askPath) {
    QString path = m_sessionPath;
    if (askPath || path.isEmpty()) {
        path = QFileDialog::getSaveFileName(this, tr("Save session"),
                                            path.isEmpty() ? QString::fromStdString(m_model->robot().name()) + QStringLiteral(".rrr") : path,
                                            tr("RRR Studio sessions (*.rrr)"));
        if (path.isEmpty()) return false;
        if (!path.endsWith(QLatin1String(".rrr"), Qt::CaseInsensitive)) path += QStringLiteral(".rrr");
    }
    if (const auto error = saveSessionFile(path)) {
        QMessageBox::warning(this, tr("Save session"), *error);
        return false;
    }
    return true;
}

bool MainWindow::confirmDiscard() {
    if (!m_documents.history || !m_documents.history->modified()) return true;
    QMessageBox box(QMessageBox::Warning, tr("Unsaved changes"),
                    tr("The session has changes that are not saved."), QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel,
                    this);
    box.setObjectName(QStringLiteral("unsavedChanges"));
    box.setInformativeText(tr("Save them before closing?"));
    box.setDefaultButton(QMessageBox::Save);
    box.setEscapeButton(QMessageBox::Cancel);
    switch (box.exec()) {
        case QMessageBox::Save: return saveSessionDialog(false);
        case QMessageBox::Discard: return true;
        default: return false;
    }
}

void MainWindow::saveRobotDialog() {
    const RobotSource& source = m_model->source();
    const QString suggested = source.kind == RobotSource::Kind::File && !source.nameOrPath.isEmpty()
                                  ? source.nameOrPath
                                  : QString::fromStdString(m_model->robot().name()) + QStringLiteral(".json");
    QString path = QFileDialog::getSaveFileName(this, tr("Save robot as"), suggested, tr("Robot files (*.json)"));
    if (path.isEmpty()) return;
    if (!path.endsWith(QLatin1String(".json"), Qt::CaseInsensitive)) path += QStringLiteral(".json");
    if (const auto error = saveRobotFile(path)) QMessageBox::warning(this, tr("Save robot as"), *error);
}

void MainWindow::showManual() {
    auto* manual = new ManualWindow(m_language, this);
    manual->setAttribute(Qt::WA_DeleteOnClose);
    manual->show();
}

void MainWindow::showShortcuts() {
    // Keys that act without a menu entry.
    const QList<QPair<QString, QString>> extra{
        {tr("Esc"), tr("E-stop, from any window, dialog or menu (while the machine moves, before anything else)")},
        {tr("Q / A, W / S, E / D"), tr("Jog motor M1, M2, M3 while held (Machine panel)")},
        {tr("Shift+wheel"), tr("Turn the platform (robot view)")},
        {tr("Wheel"), tr("Zoom (robot view)")}};
    auto* keys = new ShortcutsWindow(this, extra, this);
    keys->setAttribute(Qt::WA_DeleteOnClose);
    keys->show();
}

}  // namespace rrr::studio
