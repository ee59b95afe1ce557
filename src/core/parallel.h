#pragma once
// A parallel-for over a fixed list of jobs, for the tools that run independent episodes or
// simulations side by side (results must be written by index, so they do not depend on the
// thread count).

#include <functional>

namespace omniumi::core {

// Runs fn(0..n-1) on `threads` workers (the calling thread is one of them); every job runs even
// when one throws, and the first exception is rethrown after all have joined.
void ParallelFor(int n, int threads, const std::function<void(int)>& fn);

// The worker count every tool uses: `requested` when > 0, else one per hardware thread.
int DefaultThreads(int requested);

}  // namespace omniumi::core
