#pragma once
//! What the CPU running the program can do, asked once: the solvers pick their vector
//! builds from it.

namespace rrr::detail {

//! AVX2 and FMA (the four-lane builds).
bool cpuHasAvx2();
//! AVX-512 F, DQ and VL, with AVX2 and FMA (the eight-lane build).
bool cpuHasAvx512();

}  // namespace rrr::detail
