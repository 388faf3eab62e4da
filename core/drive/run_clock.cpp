#include "drive/run_clock.h"

#include <algorithm>
#include <cmath>

namespace rrr::drive {

RunClock::RunClock(double ramp_s) : m_ramp_s(std::isfinite(ramp_s) ? std::max(0.0, ramp_s) : 0.0) {}

double RunClock::rampEnd() const {
    if (m_rate == m_target) return m_t;
    // An instant ramp when no ramp time is given.
    if (m_ramp_s <= 0.0) return m_t;
    return m_t + std::abs(m_target - m_rate) * m_ramp_s;
}

double RunClock::rate(double t) const {
    if (t <= m_t) return t < m_t ? 0.0 : m_rate;
    const double end = rampEnd();
    if (t >= end) return m_target;
    const double slope = (m_target > m_rate ? 1.0 : -1.0) / m_ramp_s;
    return m_rate + slope * (t - m_t);
}

double RunClock::tau(double t) const {
    if (t <= m_t) return m_tau;
    const double end = rampEnd();
    const double u = std::min(t, end) - m_t;
    double tau = m_tau;
    if (u > 0.0) {
        const double slope = (m_target > m_rate ? 1.0 : -1.0) / m_ramp_s;
        tau += m_rate * u + 0.5 * slope * u * u;
    }
    if (t > end) tau += m_target * (t - end);
    return tau;
}

std::optional<double> RunClock::wallTime(double tau) const {
    if (tau <= m_tau) return m_t;
    const double end = rampEnd();
    double tauEnd = m_tau;
    if (end > m_t) {
        const double slope = (m_target > m_rate ? 1.0 : -1.0) / m_ramp_s;
        const double u = end - m_t;
        tauEnd += m_rate * u + 0.5 * slope * u * u;
        if (tau <= tauEnd) {
            // Smallest u ≥ 0 with r·u + ½·s·u² = Δτ; the form without cancellation.
            const double d = tau - m_tau;
            const double disc = std::max(0.0, m_rate * m_rate + 2.0 * slope * d);
            const double root = 2.0 * d / (m_rate + std::sqrt(disc));
            return m_t + std::clamp(root, 0.0, u);
        }
    }
    if (m_target <= 0.0) return std::nullopt;
    return end + (tau - tauEnd) / m_target;
}

void RunClock::anchor(double t) {
    if (t <= m_t) return;
    const double tauNow = tau(t);
    m_rate = rate(t);
    m_tau = tauNow;
    m_t = t;
}

void RunClock::rampTo(double t, double target) {
    anchor(t);
    m_target = std::clamp(target, 0.0, 1.0);
    if (m_ramp_s <= 0.0) m_rate = m_target;
}

void RunClock::pause(double t, double duration_s) {
    anchor(t);
    if (duration_s > 0.0) m_t += duration_s;
}

bool RunClock::stopped(double t) const { return m_target <= 0.0 && t >= rampEnd(); }

}  // namespace rrr::drive
