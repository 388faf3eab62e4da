#pragma once
//! Trapezoidal speed profiles along a path, and coordinated three-motor moves on them.
//! Pure C++: shared by the step generator thread and the simulated machine.

#include "drive/motor_settings.h"

#include <optional>
#include <vector>

namespace rrr::drive {

//! Piecewise constant-acceleration motion u(t) along a path, starting at u = 0, t = 0.
class MotionProfile {
public:
    //! Rest-to-rest (or from speed `v0`) motion over `distance` ≥ 0 with speed ≤ `vmax`
    //! and |acceleration| ≤ `accel`. Triangular when the distance is too short to cruise.
    static MotionProfile trapezoid(double distance, double vmax, double accel, double v0 = 0.0);

    double duration() const;
    double distance() const;
    double position(double t) const;
    double velocity(double t) const;
    //! Earliest time at which the path reaches `u`; nullopt when it never does.
    std::optional<double> timeAt(double u) const;
    //! The same motion up to `t`, then a stop at deceleration `accel`.
    MotionProfile stoppedAt(double t, double accel) const;

private:
    struct Segment {
        double t0, u0, v0, a, dt;
    };
    std::vector<Segment> m_segments;
};

//! A straight-line move in joint space: every motor reaches its target together.
//! Motor i fires its k-th step (k = 1..|Δi|) when the lead path passes (k − ½)·D/|Δi|,
//! D = max |Δi|, so each motor's step count follows exactly from the path position.
class CoordinatedMove {
public:
    //! `speed_steps_s` is the lead motor's requested speed; the per-motor limits of
    //! `motors` (speed, acceleration) cap it so that no motor exceeds its own.
    CoordinatedMove(const Steps& start, const Steps& target, double speed_steps_s,
                    const MotorSet& motors);

    const Steps& start() const { return m_start; }
    const Steps& target() const { return m_target; }
    const MotionProfile& profile() const { return m_profile; }
    double leadDistance() const { return m_lead; }
    //! Motor positions at time t [s] after the start.
    Steps positionAt(double t) const;
    //! Steps motor i has done (0..|Δi|) once the path is at u.
    std::int64_t stepsDoneAt(int motor, double u) const;
    //! Path position of motor i's k-th step (k ≥ 1).
    double pathOfStep(int motor, std::int64_t k) const;
    //! Decelerating stop from time t; the new target is where the motors end up.
    void stopAt(double t);

private:
    Steps m_start{};
    Steps m_target{};
    Steps m_delta{};
    double m_lead = 0.0;
    double m_accel = 1.0;
    MotionProfile m_profile;
};

}  // namespace rrr::drive
