#pragma once
//! Rows of a map computed on all cores, with progress and cancel.

#include <atomic>
#include <functional>

namespace rrr::analysis {

//! How a long computation reports and stops.
struct RunControl {
    //! Fraction done, 0..1; called from the calling thread only (between its own rows).
    std::function<void(double)> progress;
    //! Checked between rows: set it (from any thread) to stop early.
    const std::atomic<bool>* cancel = nullptr;
    //! Worker threads, the calling one included; 0: one per core.
    int threads = 0;
};

//! Runs body(i) for every i in [0, n), rows handed out one at a time to `threads` threads.
//! Returns false when cancelled (some rows then never ran).
bool parallelFor(int n, const std::function<void(int)>& body, const RunControl& control = {});

}  // namespace rrr::analysis
