#include "workspace.h"

#include "geometry.h"

#include <algorithm>

namespace rrr {

namespace {

struct Circle {
    Vec2 center;
    double radius;
    int chain;
    bool outer;
};

// Signed area contribution ½∮(x dy − y dx) of an arc.
double arcArea(const Arc& a) {
    const double e = a.start + a.sweep;
    return 0.5 * (a.radius * a.radius * a.sweep +
                  a.radius * (a.center.x() * (std::sin(e) - std::sin(a.start)) -
                              a.center.y() * (std::cos(e) - std::cos(a.start))));
}

Vec2 arcPoint(const Arc& a, double angle) { return a.center + a.radius * Vec2(std::cos(angle), std::sin(angle)); }

}  // namespace

std::vector<std::vector<Arc>> boundaryLoops(const Workspace& workspace) {
    const std::vector<Arc>& arcs = workspace.boundary;
    const int n = int(arcs.size());
    // Ends of neighbouring arcs are the same intersection point computed on two circles: equal
    // to rounding, far below this tolerance, while distinct intersection points of circles of
    // this size are much further apart.
    double largest = 0.0;
    for (const Arc& a : arcs) largest = std::max(largest, a.radius + a.center.norm());
    const double tol = 1e-7 * largest;
    std::vector<bool> used(n, false);
    std::vector<std::vector<Arc>> loops;
    for (int first = 0; first < n; ++first) {
        if (used[first]) continue;
        std::vector<Arc> loop{arcs[first]};
        used[first] = true;
        const Vec2 loopStart = arcPoint(arcs[first], arcs[first].start);
        Vec2 end = arcPoint(arcs[first], arcs[first].start + arcs[first].sweep);
        while ((end - loopStart).norm() > tol) {
            int next = -1;
            double best = tol;
            for (int k = 0; k < n; ++k) {
                if (used[k]) continue;
                const double d = (arcPoint(arcs[k], arcs[k].start) - end).norm();
                if (d <= best) best = d, next = k;
            }
            if (next < 0) break;  // an open chain (degenerate tangencies): filled as it is
            used[next] = true;
            loop.push_back(arcs[next]);
            end = arcPoint(arcs[next], arcs[next].start + arcs[next].sweep);
        }
        loops.push_back(std::move(loop));
    }
    return loops;
}

bool inWorkspace(const Robot& robot, const Pose& pose) {
    for (int i = 0; i < 3; ++i)
        if (robot.reachExcess(i, robot.platformJoint(pose, i)) != 0.0) return false;
    return true;
}

Workspace constantOrientationWorkspace(const Robot& robot, double phi) {
    Workspace ws;
    ws.phi = phi;
    if (!isFinite(phi)) return ws;
    const double c = std::cos(phi), s = std::sin(phi);
    const double eps = 1e-12 * robot.size();

    // P is reachable by chain i iff it lies in the annulus around A_i − R(φ)·b_i. The circles
    // are taken relative to the first centre, from differences of the joints: the centres may
    // be far out (P far from the platform joints) while the workspace is small, and then the
    // area terms of arcs about far centres would cancel and the intersection angles lose
    // their digits. The area does not depend on the origin; arcs are reported in the world.
    const Vec2 origin = robot.base(0) - rotate(robot.platform(0), c, s);
    std::vector<Circle> circles;
    Vec2 centres[3];
    for (int i = 0; i < 3; ++i) {
        const Vec2 centre = (robot.base(i) - robot.base(0)) - rotate(robot.platform(i) - robot.platform(0), c, s);
        centres[i] = centre;
        circles.push_back({centre, robot.crank(i) + robot.link(i), i, true});
        const double inner = std::abs(robot.crank(i) - robot.link(i));
        if (inner > eps) circles.push_back({centre, inner, i, false});
    }
    // p relative to the origin: B_i − A_i = P + R(φ)·b_i − A_i is p minus circle i's centre.
    auto insideAll = [&](const Vec2& p, int ownChain) {
        for (int i = 0; i < 3; ++i) {
            if (i == ownChain) continue;
            if (robot.reachExcess(i, (p - centres[i]).norm()) != 0.0) return false;
        }
        return true;
    };

    const int n = int(circles.size());
    for (int k = 0; k < n; ++k) {
        const Circle& ck = circles[k];
        // Coincident boundaries of two chains: keep the first one only.
        bool duplicate = false;
        std::vector<double> angles;
        for (int m = 0; m < n; ++m) {
            if (m == k) continue;
            const CircleIntersection x = intersectCircles(ck.center, ck.radius, circles[m].center, circles[m].radius);
            if (x.count < 0) {
                if (m < k) duplicate = true;
                continue;
            }
            for (int q = 0; q < x.count; ++q) {
                const Vec2 d = x.points[q] - ck.center;
                angles.push_back(wrapTwoPi(std::atan2(d.y(), d.x())));
            }
        }
        if (duplicate) continue;
        std::sort(angles.begin(), angles.end());
        angles.erase(std::unique(angles.begin(), angles.end(),
                                 [](double a, double b) { return std::abs(a - b) < 1e-13; }),
                     angles.end());
        if (angles.empty()) angles.push_back(0.0);
        const int na = int(angles.size());
        for (int q = 0; q < na; ++q) {
            const double a0 = angles[q];
            const double a1 = q + 1 < na ? angles[q + 1] : angles[0] + 2.0 * kPi;
            const double mid = 0.5 * (a0 + a1);
            if (!insideAll(ck.center + ck.radius * unit(mid), ck.chain)) continue;
            Arc arc;
            arc.center = ck.center;
            arc.radius = ck.radius;
            arc.chain = ck.chain;
            arc.outer = ck.outer;
            // Interior on the left: counter-clockwise on an outer circle, clockwise on an inner.
            arc.start = ck.outer ? a0 : a1;
            arc.sweep = ck.outer ? a1 - a0 : a0 - a1;
            ws.boundary.push_back(arc);
        }
    }
    for (Arc& a : ws.boundary) {
        ws.area += arcArea(a);
        a.center += origin;
    }
    ws.area = std::max(0.0, ws.area);
    return ws;
}

}  // namespace rrr
