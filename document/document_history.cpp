#include "document_history.h"

#include <QCoreApplication>
#include <QEvent>
#include <QKeyEvent>

namespace rrr {

DocumentCommand::DocumentCommand(DocumentHistory* history, DocumentEdit kind, DocumentState before,
                                 DocumentState after, bool mergeable)
    : QUndoCommand(DocumentHistory::label(kind)), m_history(history), m_kind(kind), m_before(std::move(before)),
      m_after(std::move(after)), m_mergeable(mergeable) {}

void DocumentCommand::undo() { m_history->apply(m_before); }

void DocumentCommand::redo() {
    if (m_done) {
        m_done = false;
        return;
    }
    m_history->apply(m_after);
}

bool DocumentCommand::mergeWith(const QUndoCommand* other) {
    const auto* next = dynamic_cast<const DocumentCommand*>(other);
    if (!next || next->m_kind != m_kind || !next->m_mergeable) return false;
    m_after = next->m_after;
    return true;
}

DocumentHistory::DocumentHistory(RobotModel* model, PathModel* path, QObject* parent)
    : QObject(parent), m_model(model), m_path(path), m_last(captureState(*model, path)) {
    connect(m_model, &RobotModel::changed, this, &DocumentHistory::record);
    if (m_path) {
        connect(m_path, &PathModel::changed, this, &DocumentHistory::record);
        // A drag's inputs change at once, their path later (throttled): recorded as they
        // change, so the recomputation after the release is not a step of its own.
        connect(m_path, &PathModel::waypointMoved, this, &DocumentHistory::record);
        connect(m_path, &PathModel::placementMoved, this, &DocumentHistory::record);
    }
    // Undo and redo end a gesture: a drag after an undo must not merge into the step undone.
    connect(&m_stack, &QUndoStack::indexChanged, this, [this] {
        if (!m_applying && !m_pushing) m_gestureOpen = false;
    });
}

void DocumentHistory::setNamedPoses(NamedPoseList* poses) {
    if (m_poses) disconnect(m_poses, nullptr, this, nullptr);
    m_poses = poses;
    if (m_poses) connect(m_poses, &NamedPoseList::changed, this, &DocumentHistory::record);
    m_last = captureState(*m_model, m_path, m_poses);
}

void DocumentHistory::setRecording(bool on) {
    if (on == m_recording) return;
    m_recording = on;
    m_gestureOpen = false;
    if (on) m_last = captureState(*m_model, m_path, m_poses);
}

void DocumentHistory::endGesture() { m_gestureOpen = false; }

void DocumentHistory::retranslate() {
    for (int i = 0; i < m_stack.count(); ++i) {
        // The stack's own commands, all DocumentCommands; their text is only a label.
        auto* step = dynamic_cast<DocumentCommand*>(const_cast<QUndoCommand*>(m_stack.command(i)));
        if (step) step->setText(label(step->kind()));
    }
}

bool DocumentHistory::eventFilter(QObject* watched, QEvent* event) {
    switch (event->type()) {
        case QEvent::MouseButtonPress:
        case QEvent::MouseButtonRelease: endGesture(); break;
        // Focus moving to another field; not the focus a graphics scene or a window is given
        // when something is redrawn (a chart's scene takes focus as its plot is rebuilt in the
        // middle of a drag).
        case QEvent::FocusIn:
            if (watched->isWidgetType()) endGesture();
            break;
        case QEvent::KeyPress: {
            const int key = static_cast<QKeyEvent*>(event)->key();
            if (key == Qt::Key_Return || key == Qt::Key_Enter) endGesture();
            break;
        }
        case QEvent::LanguageChange:
            // A translator installed or removed: the steps already made follow the language.
            if (watched == QCoreApplication::instance()) retranslate();
            break;
        default: break;
    }
    return QObject::eventFilter(watched, event);
}

void DocumentHistory::clear() {
    m_stack.clear();
    m_gestureOpen = false;
    m_last = captureState(*m_model, m_path, m_poses);
}

void DocumentHistory::record() {
    if (m_applying || !m_recording) return;
    DocumentState now = captureState(*m_model, m_path, m_poses);
    const DocumentEdit kind = classifyEdit(m_last, now, m_model->lastEdit());
    if (kind == DocumentEdit::None) return;
    DocumentState before = std::move(m_last);
    m_last = now;
    const bool mergeable = m_gestureOpen;
    m_gestureOpen = true;
    m_pushing = true;
    m_stack.push(new DocumentCommand(this, kind, std::move(before), std::move(now), mergeable));
    m_pushing = false;
}

void DocumentHistory::apply(const DocumentState& state) {
    m_applying = true;
    restoreState(state, *m_model, m_path, m_poses);
    m_applying = false;
    m_gestureOpen = false;
    m_last = captureState(*m_model, m_path, m_poses);
}

QString DocumentHistory::label(DocumentEdit kind) {
    switch (kind) {
        case DocumentEdit::Geometry: return tr("Edit geometry");
        case DocumentEdit::Pose: return tr("Move platform");
        case DocumentEdit::WorkingMode: return tr("Change working mode");
        case DocumentEdit::Cranks: return tr("Turn cranks");
        case DocumentEdit::Assembly: return tr("Choose assembly mode");
        case DocumentEdit::Path: return tr("Edit path");
        case DocumentEdit::Placement: return tr("Place drawing");
        case DocumentEdit::Tool: return tr("Choose tool point");
        case DocumentEdit::NamedPoses: return tr("Edit named poses");
        case DocumentEdit::None: break;
    }
    return tr("Change");
}

}  // namespace rrr
