// The helper threads of run_on_pool (parallel.h): one pool per calling thread, so that swarms stepped on
// different threads (a test's, a sweep's) never share helpers or wait on each other's jobs.

#include "parallel.h"

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

namespace uav::detail {
namespace {

class WorkerPool {
 public:
  WorkerPool() = default;
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;
  ~WorkerPool() {
    {
      const std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    for (std::thread& helper : helpers_) helper.join();
  }

  // True while a job of this pool runs: a call made from inside one (a nested parallel loop) must not
  // replace it.
  [[nodiscard]] bool busy() const { return busy_; }

  void run(int threads, void (*call)(void*, int), void* context) {
    const int helpers = threads - 1;
    while (static_cast<int>(helpers_.size()) < helpers) helpers_.emplace_back([this] { serve(); });
    busy_ = true;
    {
      const std::lock_guard lock(mutex_);
      job_ = {call, context, helpers, 0};
      open_ = true;
      ++generation_;
    }
    wake_.notify_all();
    // Close the job: helpers that have not taken part yet will not; wait for those that have (also when
    // worker 0's call throws: theirs still read its context).
    const auto close = [this] {
      std::unique_lock lock(mutex_);
      open_ = false;
      done_.wait(lock, [this] { return running_ == 0; });
      busy_ = false;
      std::exception_ptr failed = std::exchange(helper_error_, nullptr);
      return failed;
    };
    try {
      call(context, 0);
    } catch (...) {
      (void)close();
      throw;
    }
    // A helper's exception reaches the caller, as worker 0's does.
    if (std::exception_ptr failed = close()) std::rethrow_exception(failed);
  }

 private:
  struct Job {
    void (*call)(void*, int) = nullptr;
    void* context = nullptr;
    int helpers = 0;  // helpers wanted
    int joined = 0;   // helpers that took part so far
  };

  void serve() {
    std::unique_lock lock(mutex_);
    std::uint64_t seen = generation_;
    for (;;) {
      wake_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
      if (!open_ || job_.joined >= job_.helpers) continue;
      const int worker = ++job_.joined;
      const Job job = job_;
      ++running_;
      lock.unlock();
      std::exception_ptr failed;
      try {
        job.call(job.context, worker);
      } catch (...) {
        failed = std::current_exception();
      }
      lock.lock();
      if (failed && !helper_error_) helper_error_ = failed;
      if (--running_ == 0) done_.notify_one();
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::vector<std::thread> helpers_;
  Job job_;
  std::uint64_t generation_ = 0;
  bool open_ = false;
  int running_ = 0;
  bool stopping_ = false;
  std::exception_ptr helper_error_;  // the first exception of a helper's call in the open job
  bool busy_ = false;  // only the owning thread reads and writes it
};

}  // namespace

void run_on_pool(int threads, void (*call)(void*, int), void* context) {
  thread_local std::unique_ptr<WorkerPool> pool;
  if (threads <= 1 || (pool && pool->busy())) {
    call(context, 0);
    return;
  }
  if (!pool) pool = std::make_unique<WorkerPool>();
  pool->run(threads, call, context);
}

}  // namespace uav::detail
