#include "core/parallel.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace omniumi::core {

void ParallelFor(int n, int threads, const std::function<void(int)>& fn) {
  std::atomic<int> next{0};
  std::exception_ptr error;
  std::mutex mutex;
  const auto work = [&] {
    for (int i = next++; i < n; i = next++) {
      try {
        fn(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min(threads, n); ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

void ParallelForWithPoll(int n, int threads,
                         const std::function<std::function<void(int)>()>& make_worker,
                         const std::function<void()>& poll, int poll_ms) {
  std::atomic<int> next{0};
  std::exception_ptr error;
  std::mutex mutex;
  std::condition_variable cv;
  int finished = 0;  // guarded by mutex
  const auto keep = [&](std::exception_ptr e) {
    const std::lock_guard<std::mutex> lock(mutex);
    if (!error) error = std::move(e);
  };
  const auto work = [&] {
    std::function<void(int)> fn;
    try {
      fn = make_worker();
    } catch (...) {
      keep(std::current_exception());
    }
    for (int i = next++; i < n; i = next++) {
      if (fn) {
        try {
          fn(i);
        } catch (...) {
          keep(std::current_exception());
        }
      }
      {
        const std::lock_guard<std::mutex> lock(mutex);
        ++finished;
      }
      cv.notify_one();
    }
    fn = nullptr;  // the worker's state goes on its own thread
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, std::min(threads, n)) && n > 0; ++t) pool.emplace_back(work);
  const auto join = [&] {
    for (auto& t : pool) t.join();
  };
  try {
    int seen = 0;
    std::unique_lock<std::mutex> lock(mutex);
    while (finished < n) {
      cv.wait_for(lock, std::chrono::milliseconds(poll_ms), [&] { return finished > seen; });
      seen = finished;
      lock.unlock();
      poll();
      lock.lock();
    }
  } catch (...) {
    next = n;  // no new jobs; the running ones finish
    join();
    throw;
  }
  join();
  poll();
  if (error) std::rethrow_exception(error);
}

int DefaultThreads(int requested) {
  return requested > 0 ? requested
                       : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

}  // namespace omniumi::core
