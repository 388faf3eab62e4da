#pragma once
//! The GRBL driver alone on an emulator's pty (no session, no controller): what it reports is
//! recorded, and the waits are bounded and woken by the signals themselves. Its timeouts run
//! on the clock given (a test that checks that nothing more happens moves it on). Header only.

#include "controller_bench.h"
#include "grbl_emulator.h"

#include "drive/clock.h"
#include "drive/grbl_machine.h"

#include <QEventLoop>
#include <QStringList>
#include <QTest>
#include <QTimer>

#include <memory>
#include <vector>

namespace rrr::test {

struct GrblRig {
    explicit GrblRig(GrblEmulator::Options eo, const drive::MotorSet& motors, const drive::GrblOptions& options = quickGrbl(),
                     std::shared_ptr<const drive::Clock> clock = nullptr)
        : emu(eo), grbl(QString::fromStdString(emu.slavePath()), options, motors, std::move(clock)) {
        QObject::connect(&grbl, &drive::Machine::error, [this](const QString& e) { errors << e; });
        QObject::connect(&grbl, &drive::Machine::motionFinished, [this](const drive::MotionOutcome& o) { outcomes.push_back(o); });
        QObject::connect(&grbl, &drive::Machine::runProgress, [this](int k) { progress.push_back(k); });
    }
    //! Connects; true once the driver reports Idle (at most 3 s).
    bool connect() {
        grbl.connectMachine();
        return QTest::qWaitFor([&] { return grbl.state() == drive::MachineState::Idle; }, 3000);
    }
    //! True once `count` motions have finished, woken by the signal itself (QTest::qWaitFor
    //! polls in 10 ms sleeps, too slow for thousands of jogs).
    bool waitFinished(int count, int timeout_ms = 5000) {
        if (finished() >= count) return true;
        QEventLoop loop;
        QTimer timer;
        timer.setSingleShot(true);
        QObject::connect(&timer, &QTimer::timeout, &loop, &QEventLoop::quit);
        auto c = QObject::connect(&grbl, &drive::Machine::motionFinished, &loop, [&] {
            if (finished() >= count) loop.quit();
        });
        timer.start(timeout_ms);
        loop.exec();
        QObject::disconnect(c);
        return finished() >= count;
    }
    //! The first motion has finished (at most `timeout_ms`).
    bool waitEnd(int timeout_ms) { return waitFinished(1, timeout_ms); }
    int finished() const { return static_cast<int>(outcomes.size()); }
    //! The last motion's outcome (one has finished).
    const drive::MotionOutcome& last() const { return outcomes.back(); }
    bool hasError(const QString& part) const {
        for (const QString& e : errors)
            if (e.contains(part, Qt::CaseInsensitive)) return true;
        return false;
    }

    GrblEmulator emu;
    drive::GrblMachine grbl;
    QStringList errors;
    std::vector<drive::MotionOutcome> outcomes;
    std::vector<int> progress;
};

}  // namespace rrr::test
