#include "drive/clock_timer.h"

#include <QMetaObject>
#include <QPointer>
#include <QThread>

#include <algorithm>

namespace rrr::drive {

ClockTimer::ClockTimer(QObject* parent) : QObject(parent), m_clock(steadyClock()) {
    connect(&m_system, &QTimer::timeout, this, &ClockTimer::onSystemTimer);
    listen();
}

ClockTimer::~ClockTimer() {
    *m_alive = false;
    if (m_listener >= 0) m_clock->unlisten(m_listener);
}

void ClockTimer::setClock(std::shared_ptr<const Clock> clock) {
    if (!clock) clock = steadyClock();
    if (clock == m_clock) return;
    if (m_listener >= 0) m_clock->unlisten(m_listener);
    m_clock = std::move(clock);
    listen();
    m_system.stop();
    if (m_active) armRest();
}

void ClockTimer::listen() {
    // The listener runs on the thread that moved the clock: there it checks at once (a
    // skip fires what fell due before it returns), elsewhere it posts the check.
    const std::weak_ptr<bool> alive = m_alive;
    QPointer<ClockTimer> self(this);
    m_listener = m_clock->listenToJumps([this, alive, self] {
        if (alive.expired()) return;
        if (QThread::currentThread() == thread())
            onJump();
        else
            QMetaObject::invokeMethod(this, [self] { if (self) self->onJump(); }, Qt::QueuedConnection);
    });
}

void ClockTimer::start(int interval_ms) {
    m_interval_ms = interval_ms;
    start();
}

void ClockTimer::start() {
    ++m_generation;
    m_active = true;
    m_deadline_ns = m_clock->now_ns() + std::int64_t{std::max(0, m_interval_ms)} * 1000000;
    if (m_clock->passesByItself()) {
        // Production: exactly the QTimer this replaces.
        m_system.setSingleShot(m_singleShot);
        m_system.start(m_interval_ms);
    }
}

void ClockTimer::stop() {
    ++m_generation;
    m_active = false;
    m_system.stop();
}

bool ClockTimer::fire() {
    const std::uint64_t generation = m_generation;
    const std::weak_ptr<bool> alive = m_alive;
    if (m_singleShot) {
        m_active = false;
        m_system.stop();
    } else {
        m_deadline_ns += std::int64_t{std::max(1, m_interval_ms)} * 1000000;
    }
    emit timeout();
    return !alive.expired() && m_active && generation == m_generation;
}

void ClockTimer::onSystemTimer() {
    if (!m_active) return;
    // The system timer keeps wall time; a skip since may have put the deadline further
    // back than one interval, so the next one counts from now.
    if (!m_singleShot) m_deadline_ns = m_clock->now_ns();
    if (!fire()) return;
    if (!m_singleShot && m_system.isSingleShot()) {
        // Armed for a rest after a jump: back to the plain period.
        m_system.setSingleShot(false);
        m_system.start(m_interval_ms);
    }
}

void ClockTimer::onJump() {
    if (!m_active) return;
    const bool byItself = m_clock->passesByItself();
    while (m_active && m_clock->now_ns() >= m_deadline_ns) {
        if (!fire()) return;
        // Time that passes by itself keeps QTimer's way: a late timer fires once, not once
        // for every period it missed.
        if (byItself && !m_singleShot) {
            m_deadline_ns = std::max(m_deadline_ns, m_clock->now_ns() + std::int64_t{std::max(1, m_interval_ms)} * 1000000);
            break;
        }
    }
    // The deadline came nearer (or is the next one): the system timer waits for the rest.
    if (m_active && byItself) armRest();
}

void ClockTimer::armRest() {
    if (!m_clock->passesByItself()) return;
    const std::int64_t rest_ns = std::max<std::int64_t>(0, m_deadline_ns - m_clock->now_ns());
    m_system.setSingleShot(true);
    m_system.start(static_cast<int>((rest_ns + 999999) / 1000000));
}

}  // namespace rrr::drive
