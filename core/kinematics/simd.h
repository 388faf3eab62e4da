#pragma once
//! Lanes for arithmetic done on the three chains at once.
//!
//! Solver code written as a template over T runs either on `double` (one chain per call) or on
//! `simd::D4` (the three chains in lanes 0..2, lane 3 padding). D4 is a GCC/Clang vector type
//! meant for functions compiled for AVX2 (see inverse.cpp); the helpers below have the same
//! names for both types, so one template body serves both.

#include <cmath>

namespace rrr::simd {

#define RRR_SIMD_INLINE [[gnu::always_inline]] inline

using D4 = double __attribute__((vector_size(32)));
//! Lane mask from a comparison of two D4: all bits set where true.
using M4 = decltype(D4{} < D4{});
//! Eight lanes, for code where the lanes are independent problems (inverse_batch.cpp): in a
//! function compiled for AVX2 the compiler runs it as two interleaved D4, whose independent
//! instruction streams hide each other's latencies.
using D8 = double __attribute__((vector_size(64)));
using M8 = decltype(D8{} < D8{});

//! Number of chains one value holds.
//! `inline`: a variable template specialisation is not implicitly inline, so without it every
//! file including this header would define kLanes<double> (clang reports it at link time).
template <typename T>
inline constexpr int kLanes = 3;
template <>
inline constexpr int kLanes<double> = 1;

//! Lane-wise `m ? a : b`, written with bit operations.
RRR_SIMD_INLINE D4 select(M4 m, D4 a, D4 b) {
    return reinterpret_cast<D4>((reinterpret_cast<M4>(a) & m) | (reinterpret_cast<M4>(b) & ~m));
}
RRR_SIMD_INLINE D8 select(M8 m, D8 a, D8 b) {
    return reinterpret_cast<D8>((reinterpret_cast<M8>(a) & m) | (reinterpret_cast<M8>(b) & ~m));
}
RRR_SIMD_INLINE double select(bool m, double a, double b) { return m ? a : b; }

RRR_SIMD_INLINE D4 abs(D4 v) {
    constexpr long long kNoSign = 0x7fffffffffffffffLL;
    return reinterpret_cast<D4>(reinterpret_cast<M4>(v) & kNoSign);
}
RRR_SIMD_INLINE D8 abs(D8 v) {
    constexpr long long kNoSign = 0x7fffffffffffffffLL;
    return reinterpret_cast<D8>(reinterpret_cast<M8>(v) & kNoSign);
}
RRR_SIMD_INLINE double abs(double v) { return std::abs(v); }

RRR_SIMD_INLINE D4 sqrt(D4 v) {
    return D4{std::sqrt(v[0]), std::sqrt(v[1]), std::sqrt(v[2]), std::sqrt(v[3])};
}
RRR_SIMD_INLINE D8 sqrt(D8 v) {
    return D8{std::sqrt(v[0]), std::sqrt(v[1]), std::sqrt(v[2]), std::sqrt(v[3]),
              std::sqrt(v[4]), std::sqrt(v[5]), std::sqrt(v[6]), std::sqrt(v[7])};
}
RRR_SIMD_INLINE double sqrt(double v) { return std::sqrt(v); }

//! Lane k (0 for a double).
RRR_SIMD_INLINE double& lane(D4& v, int k) { return reinterpret_cast<double*>(&v)[k]; }
RRR_SIMD_INLINE double lane(const D4& v, int k) { return v[k]; }
RRR_SIMD_INLINE double& lane(D8& v, int k) { return reinterpret_cast<double*>(&v)[k]; }
RRR_SIMD_INLINE double lane(const D8& v, int k) { return v[k]; }
RRR_SIMD_INLINE double& lane(double& v, int) { return v; }
RRR_SIMD_INLINE double lane(const double& v, int) { return v; }

//! Whether lane k of a mask is set.
RRR_SIMD_INLINE bool isSet(M4 m, int k) { return m[k] != 0; }
RRR_SIMD_INLINE bool isSet(M8 m, int k) { return m[k] != 0; }
RRR_SIMD_INLINE bool isSet(bool m, int) { return m; }

//! True when every lane of m is set.
RRR_SIMD_INLINE bool allLanes(M4 m) { return (m[0] & m[1] & m[2] & m[3]) != 0; }
RRR_SIMD_INLINE bool allLanes(M8 m) { return (m[0] & m[1] & m[2] & m[3] & m[4] & m[5] & m[6] & m[7]) != 0; }
RRR_SIMD_INLINE bool allLanes(bool m) { return m; }

//! True when every chain lane of m is set.
RRR_SIMD_INLINE bool allChains(M4 m) { return m[0] && m[1] && m[2]; }
RRR_SIMD_INLINE bool allChains(bool m) { return m; }

//! Per-chain values from an array laid out as Robot::ChainTable's (4 entries): chain `first`
//! alone for a double, chains 0..2 and the padding lane for a D4.
template <typename T>
RRR_SIMD_INLINE T load(const double (&v)[4], int first);
template <>
RRR_SIMD_INLINE double load<double>(const double (&v)[4], int first) { return v[first]; }
template <>
RRR_SIMD_INLINE D4 load<D4>(const double (&v)[4], int) {
    D4 r;
    __builtin_memcpy(&r, v, sizeof r);
    return r;
}

//! Per-chain values as T: chain `first` alone for a double, chains 0..2 for a D4.
template <typename T>
RRR_SIMD_INLINE T chains(double c0, double c1, double c2, int first);
template <>
RRR_SIMD_INLINE double chains<double>(double c0, double c1, double c2, int first) {
    return first == 0 ? c0 : first == 1 ? c1 : c2;
}
template <>
RRR_SIMD_INLINE D4 chains<D4>(double c0, double c1, double c2, int) { return D4{c0, c1, c2, c0}; }

}  // namespace rrr::simd
