#include "legacy_vb6.h"

#include <cmath>

// Reading of the listings (thesis ch. 4, OCR text), and the choices where it is unclear:
// - Types. The listings declare the loop counters, Bpl and the direct form's temporaries
//   (tem, e36, LL36t, solucion) As Single. The complex arrays P, Q, …, e1, e11, … are
//   declared outside the printed code; they are taken as Single too, with Single
//   arithmetic (VB's type for Single × Single). With Double arrays the exact
//   `P(0)*P(0) + P(1)*P(1) = 1` test fails for every hit of chain 1 at the home pose, so the
//   program could not have shown its home screen; with Single arrays it passes for about
//   three angles in four. The pose, the vertices R3, R6, R9 and the ground vectors are
//   Double (Cos returns Double; the Int results are exact either way).
// - For loops. `For a = 0 To 360 Step 0.9` with a Single counter: the step is converted to
//   Single and added each pass, so the counter drifts as the program's did; the loop runs
//   while the counter is <= the limit (>= when stepping down).
// - GtoR is degrees × π/180 with π = 4·Atn(1) (its body is not printed).
// - Int is VB's Int: floor, not truncation toward zero.
// - The acceptance tests print "R3(0) rango <" with the minus sign lost; read as
//   "R3(0) - rango <", matching chain 3's test that keeps it.
// - `ropq(a, b)` is the complex product a·b (the thesis's ρ); `.x(o)` is `.x(0)`.
// - Chain 3's printed test repeats LL6t(1); see Chain3Test in the header for the reading.
// - A geometric hit whose exact norm test fails does not end the search: the angles are
//   stored, the loops go on, and the chain fails if no later hit passes. This is what the
//   printed nesting (If … Exit Sub End If inside the hit) does.

namespace rrr::legacy {

namespace {

// A Single complex array `K(1)`: unit complexes, bases and the products ropq gives.
struct S2 {
    float x0 = 0.0f, x1 = 0.0f;
};
// A Double vector: the pose, the vertices R3, R6, R9, ground vectors and Int results.
struct D2 {
    double x0 = 0.0, x1 = 0.0;
};

double gtoR(float deg) { return static_cast<double>(deg) * (4.0 * std::atan(1.0)) / 180.0; }

// `K(0) = Cos(GtoR(a))`: a Double result stored in a Single.
S2 unitOf(float deg) {
    return {static_cast<float>(std::cos(gtoR(deg))), static_cast<float>(std::sin(gtoR(deg)))};
}

S2 ropq(const S2& a, const S2& b) { return {a.x0 * b.x0 - a.x1 * b.x1, a.x0 * b.x1 + a.x1 * b.x0}; }

double vbInt(double v) { return std::floor(v); }

// `Int(L1 * e11(0))`: the length is an Integer Variant, so the product is a Single.
D2 scaledInt(double length, const S2& k) {
    const float l = static_cast<float>(length);
    return {std::floor(l * k.x0), std::floor(l * k.x1)};
}

bool unitNorm(const S2& k) { return k.x0 * k.x0 + k.x1 * k.x1 == 1.0f; }

// |target - value| < rango, written as the listings write it.
bool within(double target, double value, double rango) {
    return target + rango > value && target - rango < value;
}

constexpr float kStep = static_cast<float>(Geometry::stepDeg);
constexpr S2 kE1{1.0f, 0.0f};

struct ChainHit {
    bool found = false;
    float crank = 0.0f, link = 0.0f;
};

// cadenacc1 / cadenacc2 (ascending) and cadenacc3 (descending). `ground` is r_{1,0},
// L14 or L17; `tip` is R3, R6 or R9.
ChainHit searchChain(const D2& ground, const D2& tip, bool descending, Chain3Test test,
                     std::int64_t& evaluations) {
    const double rango = Geometry::tolerance;
    const double l = Geometry::link;
    ChainHit hit;
    const float start = descending ? 360.0f : 0.0f;
    const float step = descending ? -kStep : kStep;
    auto inRange = [descending](float a) { return descending ? a >= 0.0f : a <= 360.0f; };
    for (float a1 = start; inRange(a1); a1 += step) {
        const S2 p = unitOf(a1);
        for (float a2 = start; inRange(a2); a2 += step) {
            ++evaluations;
            const S2 q = unitOf(a2);
            const D2 ll1t = scaledInt(l, ropq(p, kE1));
            const D2 ll2t = scaledInt(l, ropq(q, kE1));
            const double sx = ground.x0 + ll1t.x0 + ll2t.x0;
            const double sy = ground.x1 + ll1t.x1 + ll2t.x1;
            bool accept = within(tip.x0, sx, rango) && tip.x1 + rango > sy;
            if (descending && test == Chain3Test::AsPrinted)
                accept = accept && tip.x1 - rango < ground.x1 + ll2t.x1 + ll2t.x1;
            else
                accept = accept && tip.x1 - rango < sy;
            if (accept) {
                hit.crank = a1;
                hit.link = a2;
                if (unitNorm(p) && unitNorm(q)) {
                    hit.found = true;
                    return hit;
                }
            }
        }
    }
    hit.found = false;
    return hit;
}

}  // namespace

InverseResult legacyInverse(double x, double y, double thetaDeg, Chain3Test chain3) {
    InverseResult result;
    // The form's arguments are Single.
    const float xs = static_cast<float>(x), ys = static_cast<float>(y);
    const float angulo = static_cast<float>(thetaDeg);
    if (!std::isfinite(xs) || !std::isfinite(ys) || !std::isfinite(angulo)) return result;

    const double tethapot = gtoR(angulo);
    const float bpl = static_cast<float>(gtoR(static_cast<float>(Geometry::betaDeg)));
    const double lpot = Geometry::lPot, l36 = Geometry::l36, l39 = Geometry::l39;
    const double bigL = 2.0 * Geometry::link;  // `L = 2 * L1`

    const D2 r3{vbInt(xs - lpot * std::cos(tethapot)), vbInt(ys - lpot * std::sin(tethapot))};
    const D2 r6{vbInt(r3.x0 + l36 * std::cos(tethapot - bpl)),
                vbInt(r3.x1 + l36 * std::sin(tethapot - bpl))};
    const D2 r9{vbInt(r3.x0 + l39 * std::cos(tethapot + bpl)),
                vbInt(r3.x1 + l39 * std::sin(tethapot + bpl))};
    result.vertex = {{{r3.x0, r3.x1}, {r6.x0, r6.x1}, {r9.x0, r9.x1}}};

    const D2 ground1{0.0, 0.0};
    const D2 ground2{bigL * std::cos(gtoR(60.0f)), bigL * std::sin(gtoR(60.0f))};
    const D2 ground3{-1.0 * bigL * std::cos(gtoR(60.0f)), bigL * std::sin(gtoR(60.0f))};

    const ChainHit c1 = searchChain(ground1, r3, false, chain3, result.evaluations);
    const ChainHit c2 = searchChain(ground2, r6, false, chain3, result.evaluations);
    const ChainHit c3 = searchChain(ground3, r9, true, chain3, result.evaluations);
    result.chainFound = {c1.found, c2.found, c3.found};
    result.angleDeg = {c1.crank, c1.link, c2.crank, c2.link, c3.crank, c3.link};
    result.found = c1.found && c2.found && c3.found;
    return result;
}

DirectResult legacyDirect(double t1Deg, double t3Deg, double t5Deg) {
    DirectResult result;
    const float angulo1 = static_cast<float>(t1Deg);
    const float angulo3 = static_cast<float>(t3Deg);
    const float angulo6 = static_cast<float>(t5Deg);  // the form's name for the third crank
    if (!std::isfinite(angulo1) || !std::isfinite(angulo3) || !std::isfinite(angulo6))
        return result;

    const float incremento = kStep;
    const double rango = Geometry::tolerance;
    const double lpot = Geometry::lPot, l36 = Geometry::l36, l39 = Geometry::l39;
    const double l1 = Geometry::link;
    const double bigL = 2.0 * l1;

    // X and W turn the platform complex V into the directions of edges 6→3 and 9→3.
    const S2 xx = unitOf(150.0f);
    const S2 w = unitOf(210.0f);

    const D2 l11 = scaledInt(l1, ropq(unitOf(angulo1), kE1));
    const D2 l14{bigL * std::cos(gtoR(60.0f)), bigL * std::sin(gtoR(60.0f))};
    const D2 l33 = scaledInt(l1, ropq(unitOf(angulo3), kE1));
    const D2 l55 = scaledInt(l1, ropq(unitOf(angulo6), kE1));
    const D2 l17{-1.0 * bigL * std::cos(gtoR(60.0f)), bigL * std::sin(gtoR(60.0f))};

    // `solucion` is Single; rango + Single is a Single comparison.
    auto closes = [rango](double sol0, double sol1) {
        const float s0 = static_cast<float>(sol0), s1 = static_cast<float>(sol1);
        return s0 + rango > 0 && s1 + rango > 0 && s0 - rango < 0 && s1 - rango < 0;
    };

    // L11 + L22 − (L14 + L33 + L44 + L36) = 0, then L11 + L22 − (L17 + L55 + L66 + L39) = 0.
    for (float t1 = 120.0f; t1 <= 360.0f; t1 += incremento) {
        const S2 q = unitOf(t1);
        const S2 e12 = ropq(q, kE1);
        const D2 ll2t = scaledInt(l1, e12);
        for (float t2 = 0.0f; t2 <= 360.0f; t2 += incremento) {
            const S2 s = unitOf(t2);
            const S2 e14 = ropq(s, kE1);
            const D2 ll4t = scaledInt(l1, e14);
            for (float t3 = 0.0f; t3 <= 360.0f; t3 += incremento) {
                ++result.evaluations;
                const S2 v = unitOf(t3);
                const S2 e36 = ropq(ropq(xx, v), kE1);
                const D2 ll36t = scaledInt(l36, e36);
                if (!closes(l11.x0 + ll2t.x0 - (l14.x0 + l33.x0 + ll4t.x0 + ll36t.x0),
                            l11.x1 + ll2t.x1 - (l14.x1 + l33.x1 + ll4t.x1 + ll36t.x1)))
                    continue;
                // The listing writes this loop's step as the literal 0.9, not incremento.
                for (float t4 = 0.0f; t4 <= 360.0f; t4 += kStep) {
                    ++result.evaluations;
                    const S2 u = unitOf(t4);
                    const S2 e16 = ropq(u, kE1);
                    const D2 ll6t = scaledInt(l1, e16);
                    const S2 e39 = ropq(ropq(w, v), kE1);
                    const D2 ll39t = scaledInt(l39, e39);
                    if (!closes(l11.x0 + ll2t.x0 - (l17.x0 + l55.x0 + ll6t.x0 + ll39t.x0),
                                l11.x1 + ll2t.x1 - (l17.x1 + l55.x1 + ll6t.x1 + ll39t.x1)))
                        continue;
                    // tetha2, tetha4, tethapot and (so named) tetha5.
                    result.angleDeg = {angulo1, t1, angulo3, t2, angulo6, t4};
                    result.thetaDeg = t3;
                    const D2 l22 = scaledInt(l1, e12);
                    const D2 llpot = scaledInt(lpot, ropq(v, kE1));
                    result.x = l11.x0 + l22.x0 + llpot.x0;
                    result.y = l11.x1 + l22.x1 + llpot.x1;
                    if (unitNorm(q) && unitNorm(s) && unitNorm(u) && unitNorm(v)) {
                        result.found = true;
                        return result;
                    }
                }
            }
        }
    }
    result.found = false;
    return result;
}

}  // namespace rrr::legacy
