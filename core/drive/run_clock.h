#pragma once
//! The trajectory clock of a run on the step generator: trajectory time τ against wall time
//! t (both in seconds from the run's start). It runs at rate 1; a hold ramps the rate
//! linearly to 0 and a resume back to 1, each ramp over `ramp_s`, so the machine slows to
//! a stop along its path and starts again from there; a pause (the pen settling) freezes
//! τ for a while. Pure C++, no Qt: the pulse thread asks it when each step is due.
//!
//! Along a ramp the cranks move at θ′(τ)·r and accelerate by θ″·r² + θ′·ṙ: with
//! ramp_s = max vᵢ/aᵢ the added term θ′·ṙ stays within each motor's acceleration limit.

#include <optional>

namespace rrr::drive {

class RunClock {
public:
    explicit RunClock(double ramp_s = 0.0);

    //! τ at wall time `t` (t at or after the last change).
    double tau(double t) const;
    //! Rate dτ/dt at `t`.
    double rate(double t) const;
    //! Earliest wall time at which τ reaches `tau`; nullopt when the clock stops before.
    std::optional<double> wallTime(double tau) const;
    //! From `t` on, ramp the rate towards `target` (0 or 1).
    void rampTo(double t, double target);
    //! Freezes τ from `t` for `duration_s`; the rate and any ramp carry on after it.
    void pause(double t, double duration_s);
    //! The rate has reached 0 (a hold or stop is complete) at `t`.
    bool stopped(double t) const;

private:
    // From m_t on (after any pause until m_t): τ = m_tau + r·u + ½·ṙ·u², u = t − m_t,
    // while the ramp lasts; the rate then stays at m_target.
    double rampEnd() const;
    void anchor(double t);

    double m_ramp_s;
    double m_t = 0.0;
    double m_tau = 0.0;
    double m_rate = 1.0;
    double m_target = 1.0;
};

}  // namespace rrr::drive
