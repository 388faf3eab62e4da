#pragma once
//! QTimer and QElapsedTimer on an injected drive::Clock, for the drivers' and the
//! controller's timeouts. On a clock that passes by itself (SteadyClock, as in production)
//! the timer is a QTimer with the same interval and single-shot setting, and a skip of that
//! clock fires what fell due at once; on a ManualClock it fires only when the clock is
//! advanced past its deadline, so a test decides when "a second later" is.

#include "drive/clock.h"

#include <QObject>
#include <QTimer>

#include <cstdint>
#include <limits>
#include <memory>

namespace rrr::drive {

//! A timer on a Clock (steadyClock() unless given one); lives on one thread, like a QTimer.
class ClockTimer : public QObject {
    Q_OBJECT
public:
    explicit ClockTimer(QObject* parent = nullptr);
    ~ClockTimer() override;

    //! Runs on `clock` (nullptr: steadyClock()); an active timer keeps its deadline [ns].
    void setClock(std::shared_ptr<const Clock> clock);
    const std::shared_ptr<const Clock>& clock() const { return m_clock; }

    void setInterval(int interval_ms) { m_interval_ms = interval_ms; }
    int interval() const { return m_interval_ms; }
    void setSingleShot(bool singleShot) { m_singleShot = singleShot; }
    bool isSingleShot() const { return m_singleShot; }
    bool isActive() const { return m_active; }

    //! Starts (or restarts) the timer: it fires `interval()` from now, and every interval
    //! after that unless single-shot.
    void start();
    void start(int interval_ms);
    void stop();

signals:
    void timeout();

private:
    void listen();
    //! The clock jumped: fire if due (once per interval passed on a clock that moves only
    //! when told), then wait for the rest.
    void onJump();
    //! The system timer fired (a clock that passes by itself).
    void onSystemTimer();
    //! One timeout; false when the timer stopped (or was destroyed) meanwhile.
    bool fire();
    //! Arms the system timer for what is left to the deadline.
    void armRest();

    std::shared_ptr<const Clock> m_clock;
    int m_listener = -1;
    QTimer m_system;
    int m_interval_ms = 0;
    bool m_singleShot = false;
    bool m_active = false;
    std::int64_t m_deadline_ns = 0;
    //! Bumped by every start, stop and destruction: a timeout handler that restarted or
    //! stopped the timer ends the catch-up of the jump that called it.
    std::uint64_t m_generation = 0;
    std::shared_ptr<bool> m_alive = std::make_shared<bool>(true);
};

//! Time since a start, on a Clock (QElapsedTimer's use in the drive).
class ClockStopwatch {
public:
    explicit ClockStopwatch(std::shared_ptr<const Clock> clock = nullptr) { setClock(std::move(clock)); }
    void setClock(std::shared_ptr<const Clock> clock) { m_clock = clock ? std::move(clock) : steadyClock(); }
    void start() { m_start_ns = m_clock->now_ns(); }
    void invalidate() { m_start_ns = kNotStarted; }
    bool isValid() const { return m_start_ns != kNotStarted; }
    //! Whole milliseconds since start() [ms].
    std::int64_t elapsed() const { return (m_clock->now_ns() - m_start_ns) / 1000000; }

private:
    static constexpr std::int64_t kNotStarted = std::numeric_limits<std::int64_t>::min();
    std::shared_ptr<const Clock> m_clock;
    std::int64_t m_start_ns = kNotStarted;
};

}  // namespace rrr::drive
