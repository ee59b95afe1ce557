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

namespace {

// Jobs 0..n-1 handed out one at a time to whichever worker asks, and the first exception that
// any of them threw (the others still run).
class Jobs {
 public:
  explicit Jobs(int n) : n_(n) {}
  // Takes jobs until none is left: fn(i) for each (none when fn is empty: a worker whose set-up
  // failed still takes its share), then after_each().
  template <class AfterEach>
  void Work(const std::function<void(int)>& fn, AfterEach after_each) {
    for (int i = next_++; i < n_; i = next_++) {
      if (fn) {
        try {
          fn(i);
        } catch (...) {
          Keep(std::current_exception());
        }
      }
      after_each();
    }
  }
  void Keep(std::exception_ptr e) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!error_) error_ = std::move(e);
  }
  void Stop() { next_ = n_; }  // no job starts after this
  void RethrowFirst() {
    if (error_) std::rethrow_exception(error_);
  }

 private:
  const int n_;
  std::atomic<int> next_{0};
  std::mutex mutex_;
  std::exception_ptr error_;
};

}  // namespace

void ParallelFor(int n, int threads, const std::function<void(int)>& fn) {
  Jobs jobs(n);
  const auto work = [&] { jobs.Work(fn, [] {}); };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min(threads, n); ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  jobs.RethrowFirst();
}

void ParallelForWithPoll(int n, int threads,
                         const std::function<std::function<void(int)>()>& make_worker,
                         const std::function<void()>& poll, int poll_ms) {
  Jobs jobs(n);
  std::mutex mutex;
  std::condition_variable cv;
  int finished = 0;  // guarded by mutex
  const auto work = [&] {
    std::function<void(int)> fn;
    try {
      fn = make_worker();
    } catch (...) {
      jobs.Keep(std::current_exception());
    }
    jobs.Work(fn, [&] {
      {
        const std::lock_guard<std::mutex> lock(mutex);
        ++finished;
      }
      cv.notify_one();
    });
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
    jobs.Stop();  // no new jobs; the running ones finish
    join();
    throw;
  }
  join();
  poll();
  jobs.RethrowFirst();
}

int DefaultThreads(int requested) {
  return requested > 0 ? requested
                       : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

}  // namespace omniumi::core
