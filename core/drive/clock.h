#pragma once
//! Monotonic time for the drive, injectable: the step generator times its edges on it and the
//! simulated machine moves on it, so a test can run either on time it moves itself ("a second
//! later nothing has moved") instead of sleeping on the wall clock. No Qt.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>

namespace rrr::drive {

//! A monotonic clock in nanoseconds (any origin) that a thread can sleep on.
class Clock {
public:
    virtual ~Clock() = default;
    //! Time now [ns]; never decreases.
    virtual std::int64_t now_ns() const = 0;
    //! Returns once now_ns() ≥ t_ns (at once when it is already).
    virtual void sleepUntil(std::int64_t t_ns) = 0;
    //! Time now [s].
    double now_s() const { return static_cast<double>(now_ns()) * 1e-9; }
    //! True when time goes by on its own (the wall clock): a timer on it may wait on the
    //! system's timers and only needs telling about jumps. False for time that moves only
    //! when told, on which a timer waits for jumps alone.
    virtual bool passesByItself() const = 0;

    //! Calls `listener` after every jump of the time (a skip, an advance), on the thread
    //! that made it; returns the id that unlistens. A listener may unlisten itself or any
    //! other one while it is called.
    int listenToJumps(std::function<void()> listener) const;
    void unlisten(int id) const;

protected:
    //! Tells the listeners that the time jumped.
    void jumped() const;

private:
    mutable std::recursive_mutex m_listenersMutex;
    mutable std::map<int, std::function<void()>> m_listeners;
    mutable int m_nextListener = 0;
};

//! CLOCK_MONOTONIC, plus whatever skip() added. Sleeps use clock_nanosleep(TIMER_ABSTIME) in
//! slices of at most 1 ms (so a skip is seen at once) and spin the last 60 µs, which the
//! scheduler cannot wake a thread precisely enough for.
class SteadyClock : public Clock {
public:
    std::int64_t now_ns() const override;
    void sleepUntil(std::int64_t t_ns) override;
    bool passesByItself() const override { return true; }
    //! Moves this clock `by_ns` ahead of the wall clock for good: what it drives finds that
    //! much more time gone by on its next look, without anyone waiting for it, and the
    //! timers on it that fell due fire now.
    void skip(std::int64_t by_ns) {
        m_skipped_ns.fetch_add(by_ns);
        jumped();
    }

private:
    std::atomic<std::int64_t> m_skipped_ns{0};
};

//! A shared SteadyClock for owners given none (nothing skips it).
std::shared_ptr<Clock> steadyClock();

//! Time that moves only when told. A sleep on it ends when advance() reaches its deadline
//! (Sleeps::Wait) or at once, the clock set to its deadline (Sleeps::Jump): a thread on a
//! jumping clock runs as fast as it computes, each edge exactly at its scheduled time.
class ManualClock : public Clock {
public:
    enum class Sleeps { Wait, Jump };
    explicit ManualClock(std::int64_t start_ns = 0, Sleeps sleeps = Sleeps::Wait);
    std::int64_t now_ns() const override { return m_now_ns.load(); }
    void sleepUntil(std::int64_t t_ns) override;
    bool passesByItself() const override { return false; }
    //! Moves the time on by `by_ns` (≥ 0), wakes the sleepers it passes and fires the
    //! timers that fell due.
    void advance(std::int64_t by_ns);
    //! Moves the time on by `by_s` seconds.
    void advance_s(double by_s) { advance(static_cast<std::int64_t>(by_s * 1e9)); }

private:
    const Sleeps m_sleeps;
    std::atomic<std::int64_t> m_now_ns;
    std::mutex m_mutex;
    std::condition_variable m_moved;
};

}  // namespace rrr::drive
