#pragma once
//! C++ port of the thesis's VB6 brute-force position search (chapter 4 listings).
//!
//! Kept as the baseline the new solvers are measured against, so it reproduces the
//! program's arithmetic rather than improving it: 0.9° grid, ±10-unit tolerance, values
//! truncated with VB's Int (floor), the exact `= 1` norm tests, and exit on the first hit.
//! It knows only the program's own geometry (the `thesis` preset); angles are in degrees.

#include <array>
#include <cstdint>

namespace rrr::legacy {

//! The program's geometry, as its forms hard-code it [program units].
struct Geometry {
    static constexpr double lPot = 400.0;    //!< point 3 to P_ot
    static constexpr double l36 = 800.0;     //!< platform edge 3–6
    static constexpr double l39 = 800.0;     //!< platform edge 3–9
    static constexpr double link = 800.0;    //!< every crank and passive link
    static constexpr double ground = 1600.0; //!< distance of ground joints 4 and 7 from joint 1
    static constexpr double betaDeg = 30.0;  //!< platform angle at point 3
    static constexpr double tolerance = 10.0;  //!< the listings' `rango`
    static constexpr double stepDeg = 0.9;     //!< the listings' `Step 0.9` / `incremento`
};

//! How the inverse form's chain-3 acceptance test is read. The listing's last comparison is
//! printed as `R9(1) - rango < L17(1) + LL6t(1) + LL6t(1)` (LL6t twice), unlike the other
//! three comparisons of that test and unlike chains 1 and 2, which use the crank term.
//! Read literally, the home pose's chain 3 is accepted with its tip about 380 units below
//! point 9, which the program's home screen could not have shown; so the default takes the
//! line as a misprint of LL5t(1) + LL6t(1).
enum class Chain3Test {
    Symmetric,  //!< LL5t(1) + LL6t(1), as in every other comparison (default)
    AsPrinted,  //!< literally the printed text, with LL6t(1) twice
};

//! Result of the inverse form's `cinematicaInverza`.
struct InverseResult {
    bool found = false;                 //!< all three chains found an angle pair
    std::array<bool, 3> chainFound{};   //!< banderacc1..3
    //! θ1..θ6 [deg]: crank and link of chains 1, 2, 3, as the loop counters held them at the
    //! accepted hit (the form displays Int() of these). For a chain that failed: its last
    //! geometric hit whose norm test failed, or 0.
    std::array<double, 6> angleDeg{};
    //! Platform points 3, 6, 9 the program computes from the pose (already truncated).
    std::array<std::array<double, 2>, 3> vertex{};
    std::int64_t evaluations = 0;       //!< inner-loop iterations run, all chains
};

//! `cinematicaInverza(x, y, angulo)`: pose of P_ot [units, units, deg] → six angles.
InverseResult legacyInverse(double x, double y, double thetaDeg,
                            Chain3Test chain3 = Chain3Test::Symmetric);

//! Result of the direct form's `cinematicadirecta`.
struct DirectResult {
    bool found = false;  //!< false: the form says "no se encontró solución"
    double x = 0.0, y = 0.0;  //!< Rpot, as truncated vectors sum it [units]
    double thetaDeg = 0.0;    //!< tethapot: the platform loop counter [deg]
    //! θ1..θ6 [deg]: the given cranks and the passive link angles found (the listing stores
    //! the third link in a variable it calls tetha5). Pose and links are meaningful only
    //! when found (otherwise the last rejected hit, or 0).
    std::array<double, 6> angleDeg{};
    std::int64_t evaluations = 0;  //!< innermost-loop iterations run
};

//! `cinematicadirecta(angulo1, angulo3, angulo6)`: three crank angles [deg] → pose.
DirectResult legacyDirect(double t1Deg, double t3Deg, double t5Deg);

}  // namespace rrr::legacy
