#include "drive/crank_run.h"

#include "kinematics/types.h"

#include <cmath>

namespace rrr::drive {

CrankRun resampleRun(const std::vector<double>& t_s, const std::vector<CrankDegrees>& deg, const MotorSet& motors,
                     double segment_s, const std::vector<bool>& penDown) {
    CrankRun run;
    if (t_s.empty() || t_s.size() != deg.size() || !(segment_s > 0.0) || !std::isfinite(segment_s)) return run;
    if (!penDown.empty() && penDown.size() != t_s.size()) return run;
    for (std::size_t k = 0; k < t_s.size(); ++k) {
        if (!std::isfinite(t_s[k]) || !isFinite(deg[k]) || (k > 0 && !(t_s[k] > t_s[k - 1]))) return run;
    }
    run.pen = !penDown.empty();
    auto pen = [&](std::size_t k) { return penDown.empty() || penDown[k]; };
    const double t0 = t_s.front();
    auto knot = [&](std::size_t k) {
        return RunKnot{t_s[k] - t0, deg[k], stepsFor(motors, deg[k]), static_cast<int>(k), pen(k)};
    };
    run.knots.push_back(knot(0));
    double next = segment_s;
    for (std::size_t k = 1; k < t_s.size(); ++k) {
        const bool last = k + 1 == t_s.size();
        const bool boundary = !last && pen(k + 1) != pen(k);
        if (!last && !boundary && t_s[k] - t0 < next - 1e-9) continue;
        RunKnot n = knot(k);
        next = n.t_s + segment_s;
        RunKnot& back = run.knots.back();
        if (n.steps == back.steps) {
            // No step in this segment: it joins the next one. At the end the last knot takes
            // the exact final angles (its steps are the same); at a pen change the knot
            // before waits there (it is at rest), unless the stretch before moved no step.
            if (last) back.deg = n.deg;
            if ((last || boundary) && run.knots.size() > 1 && back.penDown == n.penDown) {
                back.t_s = n.t_s;
                back.sample = n.sample;
                back.deg = n.deg;
            }
            continue;
        }
        run.knots.push_back(n);
    }
    return run;
}

}  // namespace rrr::drive
