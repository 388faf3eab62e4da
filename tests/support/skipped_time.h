#pragma once
//! Simulated time for tests of the simulated machine (and the parallel port's steps): the
//! session runs them on a clock the test moves on at once, so "a second later nothing has
//! moved" is checked without sleeping a second. Header only.

#include "drive/clock.h"
#include "control/machine_session.h"
#include "drive/simulated_machine.h"

#include <QCoreApplication>

#include <memory>

namespace rrr::test {

//! A session's clock that the test can move on: real time plus every skip.
class SkippedTime {
public:
    //! From now on `session`'s simulation (and parallel port) run on this time.
    explicit SkippedTime(control::MachineSession& session) : m_session(session) { session.setClock(m_clock); }
    //! `s` seconds go by at once: the simulated machine catches up with them now (a move in
    //! progress gets that much further, a hold stays where it is), and the events it posted
    //! are delivered.
    void pass(double s) {
        m_clock->skip(static_cast<std::int64_t>(s * 1e9));
        if (auto* sim = qobject_cast<drive::SimulatedMachine*>(m_session.machine())) sim->advance();
        QCoreApplication::processEvents();
    }
    const std::shared_ptr<drive::SteadyClock>& clock() const { return m_clock; }

private:
    control::MachineSession& m_session;
    std::shared_ptr<drive::SteadyClock> m_clock = std::make_shared<drive::SteadyClock>();
};

}  // namespace rrr::test
