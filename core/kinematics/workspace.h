#pragma once
//! Constant-orientation workspace: the set of P reachable at a fixed φ.
//!
//! Chain i reaches P iff |P + R(φ)b_i − A_i| ∈ [|crank_i − link_i|, crank_i + link_i], so P
//! lies in an annulus centred at A_i − R(φ)b_i; the workspace is the intersection of three
//! annuli, bounded by circular arcs.

#include "robot.h"

#include <vector>

namespace rrr {

//! A boundary arc, traversed with the workspace on its left.
struct Arc {
    Vec2 center;
    double radius = 0.0;
    double start = 0.0;  //!< start angle [rad]
    double sweep = 0.0;  //!< signed sweep [rad]: > 0 counter-clockwise (outer circle), < 0 inner
    int chain = 0;       //!< which chain's annulus
    bool outer = true;   //!< outer (reach limit) or inner (fold limit) circle
};

struct Workspace {
    double phi = 0.0;        //!< [rad]
    double area = 0.0;       //!< [units²]
    std::vector<Arc> boundary;
};

Workspace constantOrientationWorkspace(const Robot& robot, double phi);

//! The boundary's arcs chained into closed loops, each arc starting where the one before it
//! ends (the boundary lists them circle by circle). With the workspace on the left of every
//! arc, outer loops run counter-clockwise and holes clockwise, so a non-zero winding fill of
//! the loops is the workspace.
std::vector<std::vector<Arc>> boundaryLoops(const Workspace& workspace);

//! True when every chain can reach its joint at this pose (boundary included).
bool inWorkspace(const Robot& robot, const Pose& pose);

}  // namespace rrr
