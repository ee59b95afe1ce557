#pragma once
// A parallel-for over a fixed list of jobs, for the tools that run independent episodes or
// simulations side by side (results must be written by index, so they do not depend on the
// thread count).

#include <functional>

namespace omniumi::core {

// Runs fn(0..n-1) on `threads` workers (the calling thread is one of them); every job runs even
// when one throws, and the first exception is rethrown after all have joined.
void ParallelFor(int n, int threads, const std::function<void(int)>& fn);

// ParallelFor for workers that keep state across their jobs (GL contexts, which must be made
// and destroyed on their own thread) while the calling thread does the I/O: on each of
// min(threads, n) background threads (at least one), make_worker() runs once and returns the
// function that runs that worker's jobs; what it captures is destroyed on that thread. The
// calling thread runs poll() whenever a job has finished, at least every poll_ms, and once after
// all workers have joined. A job (or make_worker) that throws: the first exception is rethrown
// after all have joined, the other jobs still run (a failed make_worker's jobs are skipped). A
// poll() that throws: no job starts after it, the running ones finish, and it is rethrown.
void ParallelForWithPoll(int n, int threads,
                         const std::function<std::function<void(int)>()>& make_worker,
                         const std::function<void()>& poll, int poll_ms = 20);

// The worker count every tool uses: `requested` when > 0, else one per hardware thread.
int DefaultThreads(int requested);

}  // namespace omniumi::core
