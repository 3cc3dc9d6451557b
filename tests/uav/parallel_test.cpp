// The deterministic data parallelism of the stages (parallel.h): every chunk and task runs exactly once
// whatever the thread count, the pool's helpers join a job only while it is open, a nested loop and an
// exception leave the pool usable, and threads that each step a swarm keep pools of their own.

#include "parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <numeric>
#include <stdexcept>
#include <thread>
#include <vector>

namespace uav::detail {
namespace {

TEST(ForEachChunk, RunsEveryChunkExactlyOnceWithItsFixedBoundsForEveryThreadCount) {
  for (const int n : {0, 1, user_chunk - 1, user_chunk, 5 * user_chunk + 17}) {
    for (const int threads : {1, 2, 3, 8}) {
      // Many jobs in a row on the same pool: a helper that wakes late must find its job closed, not run
      // a chunk of the next one twice.
      for (int repeat = 0; repeat < 200; ++repeat) {
        std::vector<std::atomic<int>> runs(static_cast<std::size_t>(chunk_count(n)));
        std::vector<int> begin_of(runs.size(), -1), end_of(runs.size(), -1);
        for_each_chunk(n, threads, [&](int chunk, int begin, int end) {
          ++runs[static_cast<std::size_t>(chunk)];
          begin_of[static_cast<std::size_t>(chunk)] = begin;
          end_of[static_cast<std::size_t>(chunk)] = end;
        });
        for (std::size_t c = 0; c < runs.size(); ++c) {
          ASSERT_EQ(runs[c].load(), 1) << "n " << n << ", threads " << threads << ", chunk " << c;
          EXPECT_EQ(begin_of[c], static_cast<int>(c) * user_chunk);
          EXPECT_EQ(end_of[c], std::min(n, static_cast<int>(c + 1) * user_chunk));
        }
      }
    }
  }
}

TEST(ForEachTask, RunsEveryTaskOnceOnDistinctWorkersBelowTaskWorkers) {
  for (const int threads : {1, 2, 4}) {
    for (int repeat = 0; repeat < 200; ++repeat) {
      const int tasks = 37;
      std::vector<std::atomic<int>> runs(static_cast<std::size_t>(tasks));
      std::vector<std::atomic<int>> on_worker(static_cast<std::size_t>(task_workers(tasks, threads)));
      std::atomic<int> bad_worker{0};
      for_each_task(tasks, threads, [&](int worker, int task) {
        if (worker < 0 || worker >= task_workers(tasks, threads)) {
          ++bad_worker;
          return;
        }
        ++runs[static_cast<std::size_t>(task)];
        ++on_worker[static_cast<std::size_t>(worker)];
      });
      EXPECT_EQ(bad_worker.load(), 0);
      for (int t = 0; t < tasks; ++t) ASSERT_EQ(runs[static_cast<std::size_t>(t)].load(), 1) << "task " << t;
      int total = 0;
      for (auto& w : on_worker) total += w.load();
      EXPECT_EQ(total, tasks);
    }
  }
}

TEST(RunOnPool, WorkerZeroAlwaysRunsEachHelperAtMostOnceAndAllHaveReturned) {
  // Whether a helper joins depends on the scheduler; what holds every time: worker 0 runs, each helper
  // number at most once, and the call returns after every worker that started.
  for (int repeat = 0; repeat < 500; ++repeat) {
    std::vector<std::atomic<int>> ran(3);
    std::atomic<int> finished{0};
    auto run = [&](int worker) {
      ++ran[static_cast<std::size_t>(worker)];
      ++finished;
    };
    run_workers(3, run);
    EXPECT_EQ(ran[0].load(), 1);
    EXPECT_LE(ran[1].load(), 1);
    EXPECT_LE(ran[2].load(), 1);
    // Every worker that started has returned.
    EXPECT_EQ(finished.load(), ran[0].load() + ran[1].load() + ran[2].load());
  }
}

TEST(RunOnPool, ANestedLoopRunsOnItsCallerAndTheOuterJobCompletes) {
  std::vector<std::atomic<int>> inner(static_cast<std::size_t>(chunk_count(3 * user_chunk)));
  std::atomic<int> outer{0};
  for_each_chunk(4 * user_chunk, 2, [&](int, int, int) {
    ++outer;
    for_each_chunk(3 * user_chunk, 2, [&](int chunk, int, int) { ++inner[static_cast<std::size_t>(chunk)]; });
  });
  EXPECT_EQ(outer.load(), 4);
  for (auto& c : inner) EXPECT_EQ(c.load(), 4);
}

TEST(RunOnPool, AnExceptionOfAnyWorkerReachesTheCallerAndThePoolStaysUsable) {
  // Whichever worker runs the chunk that throws (the caller or a helper).
  for (const int throwing : {0, 7}) {
    for (int repeat = 0; repeat < 50; ++repeat) {
      EXPECT_THROW(for_each_chunk(8 * user_chunk, 2,
                                  [&](int chunk, int, int) {
                                    if (chunk == throwing) throw std::runtime_error("chunk");
                                  }),
                   std::runtime_error);
    }
  }
  std::atomic<int> runs{0};
  for_each_chunk(8 * user_chunk, 2, [&](int, int, int) { ++runs; });
  EXPECT_EQ(runs.load(), 8);
}

TEST(RunOnPool, ThreadsThatEachRunLoopsAtOnceGetEveryChunkOnce) {
  constexpr int callers = 3, n = 6 * user_chunk;
  std::vector<long> sums(callers, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < callers; ++t)
    threads.emplace_back([&, t] {
      for (int repeat = 0; repeat < 100; ++repeat) {
        std::vector<long> partial(static_cast<std::size_t>(chunk_count(n)), 0);
        for_each_chunk(n, 2, [&](int chunk, int begin, int end) {
          for (int k = begin; k < end; ++k) partial[static_cast<std::size_t>(chunk)] += k;
        });
        sums[static_cast<std::size_t>(t)] += std::accumulate(partial.begin(), partial.end(), 0L);
      }
    });
  for (std::thread& t : threads) t.join();
  const long expected = 100L * (static_cast<long>(n) * (n - 1) / 2);
  for (int t = 0; t < callers; ++t) EXPECT_EQ(sums[static_cast<std::size_t>(t)], expected) << "caller " << t;
}

}  // namespace
}  // namespace uav::detail
