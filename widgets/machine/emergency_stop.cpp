#include "emergency_stop.h"

#include "paused_run.h"

#include "control/machine_controller.h"
#include "control/machine_session.h"

#include <QAbstractItemView>
#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QKeyEvent>
#include <QPushButton>
#include <QStyle>

#include <algorithm>

namespace rrr {

namespace {

const char* const kDialogButton = "dialogEstop";
// The dialog's own top contents margin, kept while the button takes the room above it.
const char* const kOwnTopMargin = "rrrOwnTopMargin";

QString buttonStyle() {
    return QStringLiteral("QPushButton { background: #c00000; color: white; font-weight: bold; padding: 4px; }"
                          "QPushButton[latched=\"true\"] { background: #ff0000; border: 3px solid #ffd000; }");
}

//! An item view's editor (renaming a pose, say), which closes on Esc.
bool isItemEditor(const QWidget* w) {
    for (const QWidget* p = w->parentWidget(); p; p = p->parentWidget()) {
        if (const auto* view = qobject_cast<const QAbstractItemView*>(p)) return w != view->viewport();
    }
    return false;
}

}  // namespace

EmergencyStop::EmergencyStop(control::MachineController* controller, QObject* parent)
    : QObject(parent), m_controller(controller), m_action(new QAction(this)) {
    m_action->setObjectName(QStringLiteral("estopAction"));
    connect(m_action, &QAction::triggered, this, &EmergencyStop::trigger);
    connect(m_controller, &control::MachineController::estopChanged, this, [this](bool latched) {
        updateAction();
        updateDialogs();
        emit latchChanged(latched);
    });
    control::MachineSession* session = m_controller->session();
    connect(session, &control::MachineSession::stateChanged, this, [this] {
        updateAction();
        updateDialogs();
    });
    connect(session, &control::MachineSession::machineChanged, this, [this] {
        updateAction();
        updateDialogs();
    });
    retranslate();
    qApp->installEventFilter(this);
}

EmergencyStop::~EmergencyStop() {
    if (qApp) qApp->removeEventFilter(this);
}

bool EmergencyStop::latched() const { return m_controller->estopLatched(); }

bool EmergencyStop::connected() const {
    const drive::Machine* m = m_controller->machine();
    return m && m->state() != drive::MachineState::Disconnected;
}

void EmergencyStop::retranslate() {
    updateAction();
    updateDialogs();
}

void EmergencyStop::updateAction() {
    const bool on = latched();
    m_action->setText(on ? tr("E-STOP latched") : tr("E-STOP (Esc)"));
    m_action->setToolTip(on ? tr("The E-stop is latched: every motion is refused until Clear E-stop (Machine panel)")
                            : tr("Emergency stop (Esc, from anywhere): stop the machine and latch until cleared"));
    m_action->setEnabled(connected());
}

void EmergencyStop::trigger() {
    if (!connected()) return;
    m_controller->emergencyStop();
    emit triggered();
}

QPushButton* EmergencyStop::dialogButton(const QDialog* dialog) {
    return dialog ? dialog->findChild<QPushButton*>(QLatin1String(kDialogButton), Qt::FindDirectChildrenOnly) : nullptr;
}

bool EmergencyStop::isEscape(const QKeyEvent* key) {
    return key->key() == Qt::Key_Escape && (key->modifiers() & ~Qt::KeypadModifier) == Qt::NoModifier;
}

void EmergencyStop::watchRun(const PausedRun* run) { m_run = run; }

bool EmergencyStop::escapeStops(const QObject* target) const {
    if (!connected()) return false;
    if (m_controller->driving()) return true;
    if (m_run && m_run->phase() == PausedRun::Phase::Paused) return true;
    // Idle: Esc closes dialogs, menus and editors as usual; the window's own Esc is the E-stop.
    const auto* w = qobject_cast<const QWidget*>(target);
    if (!w) return false;  // the window's turn comes next, at its focus widget
    const QWidget* top = w->window();
    if (qobject_cast<const QDialog*>(top) || top->windowType() == Qt::Popup) return false;
    return !isItemEditor(w);
}

bool EmergencyStop::eventFilter(QObject* watched, QEvent* event) {
    switch (event->type()) {
    case QEvent::ShortcutOverride:
    case QEvent::KeyPress: {
        auto* key = static_cast<QKeyEvent*>(event);
        if (!isEscape(key)) break;
        // The key held after it latched: its repeats must not go on to close the dialog.
        const bool stops = (m_swallowRepeats && key->isAutoRepeat()) || escapeStops(watched);
        if (!stops) break;
        event->accept();  // a ShortcutOverride accepted: no shortcut, the key press follows
        if (event->type() == QEvent::KeyPress && !key->isAutoRepeat()) {
            m_swallowRepeats = true;
            trigger();
        }
        return true;
    }
    case QEvent::KeyRelease: {
        auto* key = static_cast<QKeyEvent*>(event);
        if (isEscape(key) && !key->isAutoRepeat()) m_swallowRepeats = false;
        break;
    }
    case QEvent::Show:
        if (auto* dialog = qobject_cast<QDialog*>(watched); dialog && dialog->isWindow()) equip(dialog);
        break;
    case QEvent::Resize:
        if (auto* dialog = qobject_cast<QDialog*>(watched); dialog && dialogButton(dialog)) placeButton(dialog);
        break;
    default: break;
    }
    return false;
}

void EmergencyStop::equip(QDialog* dialog) {
    if (dialogButton(dialog)) return;
    auto* button = new QPushButton(dialog);
    button->setObjectName(QLatin1String(kDialogButton));
    button->setStyleSheet(buttonStyle());
    button->setFocusPolicy(Qt::NoFocus);  // never the dialog's default button or focus
    button->setAutoDefault(false);
    connect(button, &QPushButton::clicked, this, &EmergencyStop::trigger);
    dialog->setProperty(kOwnTopMargin, dialog->contentsMargins().top());
    std::erase_if(m_dialogs, [](const QPointer<QDialog>& d) { return d.isNull(); });
    m_dialogs.emplace_back(dialog);
    const int before = dialog->contentsMargins().top();
    updateDialogs();
    // Grown by the room the button takes, so that the contents keep their size.
    const int grown = dialog->contentsMargins().top() - before;
    if (grown > 0) dialog->resize(dialog->width(), dialog->height() + grown);
}

void EmergencyStop::placeButton(QDialog* dialog) const {
    QPushButton* button = dialogButton(dialog);
    const int own = dialog->property(kOwnTopMargin).toInt();
    QMargins m = dialog->contentsMargins();
    if (!button->isVisibleTo(dialog)) {
        if (m.top() != own) {
            m.setTop(own);
            dialog->setContentsMargins(m);
        }
        return;
    }
    const int h = button->sizeHint().height();
    constexpr int kGap = 4;
    button->setGeometry(kGap, own + kGap, std::max(0, dialog->width() - 2 * kGap), h);
    button->raise();
    if (m.top() != own + h + 2 * kGap) {
        m.setTop(own + h + 2 * kGap);
        dialog->setContentsMargins(m);
    }
}

void EmergencyStop::updateDialogs() {
    const bool on = latched();
    const bool show = connected();
    for (const QPointer<QDialog>& dialog : m_dialogs) {
        if (!dialog) continue;
        QPushButton* button = dialogButton(dialog);
        button->setText(on ? tr("E-STOP latched") : tr("E-STOP (Esc)"));
        button->setToolTip(m_action->toolTip());
        button->setProperty("latched", on);
        button->style()->unpolish(button);
        button->style()->polish(button);
        button->setVisible(show);
        placeButton(dialog);
    }
}

}  // namespace rrr
