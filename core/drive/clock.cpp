#include "drive/clock.h"

#include <algorithm>
#include <cerrno>
#include <ctime>
#include <vector>

namespace rrr::drive {

namespace {
// Waits shorter than this are spun: the scheduler cannot wake a thread that precisely.
constexpr std::int64_t kSpin_ns = 60000;
// Longest single sleep, so that a skip is seen quickly.
constexpr std::int64_t kSlice_ns = 1000000;

std::int64_t wallNs() {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}
}  // namespace

int Clock::listenToJumps(std::function<void()> listener) const {
    std::lock_guard lock(m_listenersMutex);
    const int id = m_nextListener++;
    m_listeners.emplace(id, std::move(listener));
    return id;
}

void Clock::unlisten(int id) const {
    std::lock_guard lock(m_listenersMutex);
    m_listeners.erase(id);
}

void Clock::jumped() const {
    // Recursive: a listener (a timer's owner firing) may unlisten, listen or jump again.
    // Looked up by id on each call, so that one erased meanwhile is not called.
    std::lock_guard lock(m_listenersMutex);
    std::vector<int> ids;
    ids.reserve(m_listeners.size());
    for (const auto& [id, listener] : m_listeners) ids.push_back(id);
    for (const int id : ids) {
        const auto it = m_listeners.find(id);
        if (it == m_listeners.end()) continue;
        const std::function<void()> listener = it->second;
        listener();
    }
}

std::int64_t SteadyClock::now_ns() const { return wallNs() + m_skipped_ns.load(); }

void SteadyClock::sleepUntil(std::int64_t t_ns) {
    for (;;) {
        const std::int64_t wall = wallNs();
        const std::int64_t left = t_ns - (wall + m_skipped_ns.load());
        if (left <= 0) return;
        if (left < kSpin_ns) continue;
        const std::int64_t wake = wall + std::min(left - kSpin_ns / 2, kSlice_ns);
        timespec ts{static_cast<time_t>(wake / 1000000000LL), static_cast<long>(wake % 1000000000LL)};
        while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
        }
    }
}

std::shared_ptr<Clock> steadyClock() {
    static const auto clock = std::make_shared<SteadyClock>();
    return clock;
}

ManualClock::ManualClock(std::int64_t start_ns, Sleeps sleeps) : m_sleeps(sleeps), m_now_ns(start_ns) {}

void ManualClock::sleepUntil(std::int64_t t_ns) {
    if (m_sleeps == Sleeps::Jump) {
        std::int64_t now = m_now_ns.load();
        while (now < t_ns && !m_now_ns.compare_exchange_weak(now, t_ns)) {
        }
        return;
    }
    std::unique_lock lock(m_mutex);
    m_moved.wait(lock, [&] { return m_now_ns.load() >= t_ns; });
}

void ManualClock::advance(std::int64_t by_ns) {
    if (by_ns <= 0) return;
    {
        std::lock_guard lock(m_mutex);
        m_now_ns.fetch_add(by_ns);
    }
    m_moved.notify_all();
    jumped();
}

}  // namespace rrr::drive
