#pragma once
// Deterministic data parallelism for the O(users × UAVs) stages.
//
// The user range is cut into fixed-size chunks that do not depend on the number of threads, and
// each chunk's partial results are combined in chunk order by the caller. So a result is the same
// bit for bit whatever the thread count: outputs of a seed never depend on the machine's cores.

#include <algorithm>
#include <atomic>
#include <thread>

namespace uav::detail {

inline constexpr int user_chunk = 2048;

inline int chunk_count(int n) { return (n + user_chunk - 1) / user_chunk; }

/// The thread count for a stage's smaller loops (over bins, lists or UAVs, for_each_task) in a step of
/// `users` users: `threads` from two chunks of users on, 1 below. Why: there, waking a helper costs more
/// than the loop (at the paper's 600 users and 15 UAVs such loops on two threads doubled the 0.1 ms step).
inline int threads_for_users(int users, int threads) { return users >= 2 * user_chunk ? threads : 1; }

/// Runs call(context, worker) on the calling thread as worker 0 and on up to `threads` − 1 helper threads
/// of the calling thread's pool (started on first use and kept, asleep between calls), each helper with a
/// worker number of its own in [1, threads); returns once every call that started has returned, and
/// rethrows the exception of worker 0's call, else the first of a helper's.
/// A helper starts a call only while worker 0's has not returned and the job is still open: one that
/// wakes late (its core busy with SUMO's thread, say) finds it closed and does nothing, and the caller
/// does not wait for it. So callers must hand out work dynamically (as for_each_chunk and for_each_task
/// do), never assume that every worker runs. Why a pool: a thread started for each call, and joined, held
/// the caller until the new thread was scheduled, up to a scheduler slice when both cores were busy
/// (association's queries took 1.2–1.5 ms on two threads in the co-simulation, 0.4 ms on one).
void run_on_pool(int threads, void (*call)(void*, int), void* context);

/// run(worker) as run_on_pool's call: worker 0 on the calling thread, helpers as they come.
template <class Run>
void run_workers(int threads, Run& run) {
  if (threads <= 1) {
    run(0);
    return;
  }
  run_on_pool(threads, [](void* context, int worker) { (*static_cast<Run*>(context))(worker); }, &run);
}

/// The worker count for `tasks` units of work (for_each_task's tasks, for_each_chunk's chunks) on
/// `threads` threads (0: one per core): never more workers than units, at least one.
inline int task_workers(int tasks, int threads) {
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, std::min(threads, tasks));
}

/// Calls fn(chunk, begin, end) for every chunk of [0, n), on up to `threads` threads (0: one per core).
/// Chunks are handed out in increasing order as threads free up, not dealt round-robin: in a
/// co-simulation SUMO's thread shares a core with one of the workers, and a worker it delays would
/// otherwise hold back the whole stage with its fixed share. Which thread runs a chunk never changes
/// what the chunk computes.
template <class Fn>
void for_each_chunk(int n, int threads, Fn&& fn) {
  const int chunks = chunk_count(n);
  threads = task_workers(chunks, threads);
  std::atomic<int> next{0};
  auto run = [&](int) {
    for (int c = next.fetch_add(1); c < chunks; c = next.fetch_add(1))
      fn(c, c * user_chunk, std::min(n, (c + 1) * user_chunk));
  };
  run_workers(threads, run);
}

/// Calls fn(worker, task) once for every task in [0, tasks), on up to `threads` threads (0: one per
/// core); worker ∈ [0, min(threads, tasks)) names the calling thread, for scratch buffers. Tasks are
/// handed out in increasing order as threads free up (unequal tasks balance), so a task must not depend
/// on which worker runs it or on what ran before: its result then does not depend on the thread count.
/// Not every worker number need run (run_on_pool): scratch indexed by worker is sized task_workers().
template <class Fn>
void for_each_task(int tasks, int threads, Fn&& fn) {
  threads = task_workers(tasks, threads);
  std::atomic<int> next{0};
  auto run = [&](int worker) {
    for (int task = next.fetch_add(1); task < tasks; task = next.fetch_add(1)) fn(worker, task);
  };
  run_workers(threads, run);
}

}  // namespace uav::detail
