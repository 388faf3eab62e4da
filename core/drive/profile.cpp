#include "drive/profile.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace rrr::drive {

MotionProfile MotionProfile::trapezoid(double distance, double vmax, double accel, double v0) {
    MotionProfile p;
    if (!(distance > 0.0) || !(vmax > 0.0) || !(accel > 0.0)) return p;
    v0 = std::clamp(v0, 0.0, vmax);
    // Peak speed reachable when accelerating from v0 and braking to 0 within the distance.
    const double vPeak = std::sqrt((2.0 * accel * distance + v0 * v0) / 2.0);
    double t = 0.0;
    double u = 0.0;
    auto add = [&](double v, double a, double dt) {
        if (dt <= 0.0) return;
        p.m_segments.push_back({t, u, v, a, dt});
        u += v * dt + 0.5 * a * dt * dt;
        t += dt;
    };
    if (v0 * v0 / (2.0 * accel) >= distance) {
        // Already too fast to stop in time: brake at the rate that ends exactly there.
        const double a = v0 * v0 / (2.0 * distance);
        add(v0, -a, v0 / a);
    } else if (vPeak <= vmax) {
        add(v0, accel, (vPeak - v0) / accel);
        add(vPeak, -accel, vPeak / accel);
    } else {
        const double dAcc = (vmax * vmax - v0 * v0) / (2.0 * accel);
        const double dDec = vmax * vmax / (2.0 * accel);
        add(v0, accel, (vmax - v0) / accel);
        add(vmax, 0.0, (distance - dAcc - dDec) / vmax);
        add(vmax, -accel, vmax / accel);
    }
    return p;
}

double MotionProfile::duration() const {
    return m_segments.empty() ? 0.0 : m_segments.back().t0 + m_segments.back().dt;
}

double MotionProfile::distance() const { return position(duration()); }

double MotionProfile::position(double t) const {
    if (m_segments.empty()) return 0.0;
    for (const Segment& s : m_segments) {
        if (t <= s.t0 + s.dt) {
            const double tau = std::max(0.0, t - s.t0);
            return s.u0 + s.v0 * tau + 0.5 * s.a * tau * tau;
        }
    }
    const Segment& s = m_segments.back();
    return s.u0 + s.v0 * s.dt + 0.5 * s.a * s.dt * s.dt;
}

double MotionProfile::velocity(double t) const {
    for (const Segment& s : m_segments) {
        if (t <= s.t0 + s.dt) return s.v0 + s.a * std::max(0.0, t - s.t0);
    }
    return 0.0;
}

std::optional<double> MotionProfile::timeAt(double u) const {
    if (u <= 0.0) return 0.0;
    for (const Segment& s : m_segments) {
        const double uEnd = s.u0 + s.v0 * s.dt + 0.5 * s.a * s.dt * s.dt;
        if (u > uEnd + 1e-12) continue;
        const double d = u - s.u0;
        double tau;
        if (std::abs(s.a) < 1e-15) {
            tau = d / s.v0;
        } else {
            // Smaller positive root of ½a·τ² + v0·τ − d = 0, in a form without cancellation.
            const double disc = std::max(0.0, s.v0 * s.v0 + 2.0 * s.a * d);
            tau = 2.0 * d / (s.v0 + std::sqrt(disc));
        }
        return s.t0 + std::clamp(tau, 0.0, s.dt);
    }
    return std::nullopt;
}

MotionProfile MotionProfile::stoppedAt(double t, double accel) const {
    MotionProfile p;
    for (const Segment& s : m_segments) {
        if (s.t0 >= t) break;
        Segment c = s;
        c.dt = std::min(s.dt, t - s.t0);
        p.m_segments.push_back(c);
    }
    const double v = velocity(t);
    if (v > 0.0 && accel > 0.0) p.m_segments.push_back({t, position(t), v, -accel, v / accel});
    return p;
}

CoordinatedMove::CoordinatedMove(const Steps& start, const Steps& target, double speed_steps_s,
                                 const MotorSet& motors)
    : m_start(start), m_target(target) {
    double vLead = speed_steps_s > 0.0 ? speed_steps_s : 1.0;
    double aLead = 1e300;
    for (int i = 0; i < 3; ++i) {
        m_delta[i] = target[i] - start[i];
        m_lead = std::max(m_lead, static_cast<double>(std::llabs(m_delta[i])));
    }
    for (int i = 0; i < 3; ++i) {
        if (m_delta[i] == 0) continue;
        // Motor i runs at |Δi|/D of the lead speed, so the lead may go D/|Δi| times faster.
        const double scale = m_lead / static_cast<double>(std::llabs(m_delta[i]));
        vLead = std::min(vLead, motors[i].maxSpeed_steps_s() * scale);
        aLead = std::min(aLead, motors[i].accel_steps_s2() * scale);
    }
    m_accel = m_lead > 0.0 ? aLead : 1.0;
    m_profile = MotionProfile::trapezoid(m_lead, vLead, m_accel);
}

std::int64_t CoordinatedMove::stepsDoneAt(int motor, double u) const {
    const std::int64_t n = std::llabs(m_delta[motor]);
    if (n == 0 || m_lead <= 0.0) return 0;
    // A small allowance absorbs rounding of the profile's end point.
    const auto k = static_cast<std::int64_t>(std::floor(u * static_cast<double>(n) / m_lead + 0.5 + 1e-9));
    return std::clamp<std::int64_t>(k, 0, n);
}

double CoordinatedMove::pathOfStep(int motor, std::int64_t k) const {
    const double n = static_cast<double>(std::llabs(m_delta[motor]));
    return (static_cast<double>(k) - 0.5) * m_lead / n;
}

Steps CoordinatedMove::positionAt(double t) const {
    const double u = m_profile.position(t);
    Steps p = m_start;
    for (int i = 0; i < 3; ++i) {
        const std::int64_t done = stepsDoneAt(i, u);
        p[i] += m_delta[i] >= 0 ? done : -done;
    }
    return p;
}

void CoordinatedMove::stopAt(double t) {
    m_profile = m_profile.stoppedAt(t, m_accel);
    const double uEnd = m_profile.distance();
    for (int i = 0; i < 3; ++i) {
        const std::int64_t done = stepsDoneAt(i, uEnd);
        m_target[i] = m_start[i] + (m_delta[i] >= 0 ? done : -done);
    }
}

}  // namespace rrr::drive
