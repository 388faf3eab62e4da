// Timers and stopwatches on an injected clock: on a ManualClock they fire only when the test
// moves the time; on a SteadyClock they are QTimers that a skip makes fire at once.
#include "drive/clock_timer.h"

#include <QSignalSpy>
#include <QTest>

#include <gtest/gtest.h>

#include <memory>

using namespace rrr::drive;

namespace {
constexpr std::int64_t kMs = 1000000;
}

TEST(ClockTimer, SingleShotOnAManualClockFiresOnceWhenTheDeadlineIsPassed) {
    auto clock = std::make_shared<ManualClock>();
    ClockTimer timer;
    timer.setClock(clock);
    timer.setSingleShot(true);
    int fired = 0;
    QObject::connect(&timer, &ClockTimer::timeout, [&] { ++fired; });
    timer.start(100);
    EXPECT_TRUE(timer.isActive());
    clock->advance(99 * kMs);
    EXPECT_EQ(fired, 0);
    clock->advance(1 * kMs);
    EXPECT_EQ(fired, 1);
    EXPECT_FALSE(timer.isActive());
    clock->advance(10000 * kMs);
    EXPECT_EQ(fired, 1);
}

TEST(ClockTimer, NothingFiresOnAManualClockThatDoesNotMove) {
    auto clock = std::make_shared<ManualClock>();
    ClockTimer timer;
    timer.setClock(clock);
    QSignalSpy fired(&timer, &ClockTimer::timeout);
    timer.start(1);
    // Real time goes by (the event loop turns); the manual clock's time does not.
    EXPECT_FALSE(fired.wait(30));
    clock->advance(1 * kMs);
    EXPECT_EQ(fired.size(), 1);
}

TEST(ClockTimer, RepeatingTimerOnAManualClockFiresOncePerIntervalPassed) {
    auto clock = std::make_shared<ManualClock>();
    ClockTimer timer;
    timer.setClock(clock);
    int fired = 0;
    QObject::connect(&timer, &ClockTimer::timeout, [&] { ++fired; });
    timer.start(200);
    clock->advance_s(1.0);
    EXPECT_EQ(fired, 5);
    clock->advance(199 * kMs);
    EXPECT_EQ(fired, 5);
    clock->advance(1 * kMs);
    EXPECT_EQ(fired, 6);
    timer.stop();
    clock->advance_s(5.0);
    EXPECT_EQ(fired, 6);
}

TEST(ClockTimer, AHandlerThatStopsOrRestartsEndsTheCatchUp) {
    auto clock = std::make_shared<ManualClock>();
    ClockTimer stopper;
    stopper.setClock(clock);
    int stops = 0;
    QObject::connect(&stopper, &ClockTimer::timeout, [&] {
        if (++stops == 2) stopper.stop();
    });
    stopper.start(100);
    clock->advance_s(1.0);
    EXPECT_EQ(stops, 2);

    ClockTimer restarter;
    restarter.setClock(clock);
    restarter.setSingleShot(true);
    int restarts = 0;
    QObject::connect(&restarter, &ClockTimer::timeout, [&] {
        ++restarts;
        restarter.start(300);  // counts from the time of the jump: now
    });
    restarter.start(100);
    clock->advance_s(1.0);
    EXPECT_EQ(restarts, 1);
    clock->advance(300 * kMs);
    EXPECT_EQ(restarts, 2);
}

TEST(ClockTimer, ATimerDestroyedByAnotherTimersTimeoutIsNotCalled) {
    auto clock = std::make_shared<ManualClock>();
    ClockTimer first;
    first.setClock(clock);
    first.setSingleShot(true);
    auto second = std::make_unique<ClockTimer>();
    second->setClock(clock);
    second->setSingleShot(true);
    int secondFired = 0;
    QObject::connect(second.get(), &ClockTimer::timeout, [&] { ++secondFired; });
    QObject::connect(&first, &ClockTimer::timeout, [&] { second.reset(); });
    first.start(100);
    second->start(100);
    clock->advance(100 * kMs);
    EXPECT_EQ(second, nullptr);
    EXPECT_EQ(secondFired, 0);
}

TEST(ClockTimer, OnASteadyClockItFiresOnWallTimeLikeAQTimer) {
    auto clock = std::make_shared<SteadyClock>();
    ClockTimer timer;
    timer.setClock(clock);
    timer.setSingleShot(true);
    QSignalSpy fired(&timer, &ClockTimer::timeout);
    const std::int64_t t0 = clock->now_ns();
    timer.start(20);
    ASSERT_TRUE(fired.wait(5000));
    EXPECT_GE(clock->now_ns() - t0, 15 * kMs);  // a coarse QTimer may be up to 5 % early
    EXPECT_EQ(fired.size(), 1);
}

TEST(ClockTimer, ASkipOfTheSteadyClockFiresWhatFellDueAtOnce) {
    auto clock = std::make_shared<SteadyClock>();
    ClockTimer single;
    single.setClock(clock);
    single.setSingleShot(true);
    ClockTimer poll;
    poll.setClock(clock);
    int singles = 0;
    int polls = 0;
    QObject::connect(&single, &ClockTimer::timeout, [&] { ++singles; });
    QObject::connect(&poll, &ClockTimer::timeout, [&] { ++polls; });
    single.start(60000);
    poll.start(60000);
    clock->skip(30000 * kMs);
    EXPECT_EQ(singles, 0);
    clock->skip(30000 * kMs);
    // Fired inside skip(), before it returned; a late repeating timer fires once, as a
    // QTimer does, and goes on from now.
    EXPECT_EQ(singles, 1);
    EXPECT_EQ(polls, 1);
    EXPECT_FALSE(single.isActive());
    EXPECT_TRUE(poll.isActive());
    clock->skip(59000 * kMs);
    EXPECT_EQ(polls, 1);
    clock->skip(1000 * kMs);
    EXPECT_EQ(polls, 2);
}

TEST(ClockTimer, ASkipShortOfTheDeadlineLeavesTheRestToWallTime) {
    auto clock = std::make_shared<SteadyClock>();
    ClockTimer timer;
    timer.setClock(clock);
    timer.setSingleShot(true);
    QSignalSpy fired(&timer, &ClockTimer::timeout);
    timer.start(60000);
    clock->skip(59980 * kMs);
    EXPECT_TRUE(fired.isEmpty());
    ASSERT_TRUE(fired.wait(5000));  // the 20 ms left pass on the wall clock
    EXPECT_EQ(fired.size(), 1);
}

TEST(ClockStopwatch, CountsTheClocksTimeInWholeMilliseconds) {
    auto clock = std::make_shared<ManualClock>(5 * kMs);
    ClockStopwatch watch(clock);
    EXPECT_FALSE(watch.isValid());
    watch.start();
    EXPECT_TRUE(watch.isValid());
    EXPECT_EQ(watch.elapsed(), 0);
    clock->advance(1999999);
    EXPECT_EQ(watch.elapsed(), 1);
    clock->advance_s(2.0);
    EXPECT_EQ(watch.elapsed(), 2001);
    watch.invalidate();
    EXPECT_FALSE(watch.isValid());
}
