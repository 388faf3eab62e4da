#pragma once
//! The studio's one E-stop: an action (the toolbar's, the Machine panel's, every dialog's) and
//! Esc, whatever window, dock, dialog, menu or editor has the focus.
//!
//! Why an application event filter and not a shortcut: a QShortcut (or an action's shortcut)
//! only fires for its own window and never while a modal dialog, a menu or an item editor
//! takes the key first; and an application-wide Esc shortcut would take Esc from every
//! dialog and editor even when nothing moves. The filter sees each key before any widget:
//! - while the machine is driving() (a jog, go-to, follow, run, collection, homing, hold),
//!   or a path run is paused at a program pause (watchRun()), Esc is the E-stop and nothing
//!   else: the first press latches it, the dialog, menu or editor stays as it was, and the
//!   key's auto-repeat is swallowed until it is released;
//! - while it is idle, Esc keeps its ordinary meaning in dialogs, menus and item editors;
//!   elsewhere (the main window, a floating dock) it is the E-stop, as it always was.
//!
//! Dialogs: a modal dialog blocks clicks on the main window's toolbar, so while a machine is
//! connected every dialog of the studio carries its own E-STOP button above its contents
//! (added when the dialog is shown; the dialog's own layout is not touched).
//!
//! It lives beside the MachineController, not in a window: it survives a language switch.

#include <QObject>
#include <QPointer>

#include <vector>

class QAction;
class QDialog;
class QKeyEvent;
class QPushButton;
class QWidget;

namespace rrr {

namespace control {
class MachineController;
}
class PausedRun;

class EmergencyStop : public QObject {
    Q_OBJECT
public:
    //! Installs itself as the application's event filter (removed again when destroyed).
    explicit EmergencyStop(control::MachineController* controller, QObject* parent = nullptr);
    ~EmergencyStop() override;

    control::MachineController* controller() const { return m_controller; }
    //! "E-STOP (Esc)", or "E-STOP latched" while it is; enabled while a machine is connected.
    QAction* action() const { return m_action; }
    bool latched() const;
    //! Sets the texts again in the present language (after a language switch).
    void retranslate();
    //! A path run whose pauses count as motion under way for Esc (nothing moves while it is
    //! paused, but the run is not over); not owned, may be null.
    void watchRun(const PausedRun* run);
    //! The E-STOP button it added to `dialog`, or null.
    static QPushButton* dialogButton(const QDialog* dialog);

public slots:
    //! Stops everything now and latches (MachineController::emergencyStop).
    void trigger();

signals:
    //! The latch changed (also the action's text and look).
    void latchChanged(bool latched);
    //! Esc or a click latched the E-stop.
    void triggered();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    bool connected() const;
    //! Esc with no modifier but keypad.
    static bool isEscape(const QKeyEvent* key);
    //! Esc to `target` is the E-stop now (see the header's rules).
    bool escapeStops(const QObject* target) const;
    void equip(QDialog* dialog);
    void placeButton(QDialog* dialog) const;
    void updateDialogs();
    void updateAction();

    control::MachineController* m_controller;
    QPointer<const PausedRun> m_run;
    QAction* m_action;
    std::vector<QPointer<QDialog>> m_dialogs;
    bool m_swallowRepeats = false;  //!< Esc latched; its auto-repeats are eaten until released
};

}  // namespace rrr
