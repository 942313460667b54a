// Private to sim/src: a fixed set of threads that run one function on task indices 0..n-1 per call
// (task 0 on the calling thread), for platoon_env_batch. Persistent threads, because a batch step is
// a few hundred microseconds and starting threads per call would cost a good part of that. No heap
// allocation per call (a function pointer and a context pointer, not std::function).
//
// Hand-over: a batch step of 64 envs takes about 140 us, and a futex wake-up plus the wait for the
// other thread's end cost tens of microseconds each on a VM, which halved the gain of the second
// thread. So both sides first spin on atomics for a bounded time (spin_limit) and only then block on
// the condition variables; a machine whose second core is busy pays at most that spin per call.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace cpsdrive::sim::detail {

class worker_pool {
 public:
  using task_fn = void (*)(void* context, std::size_t task);

  // tasks >= 1: run() calls fn for tasks 0..tasks-1, so tasks - 1 threads are started.
  explicit worker_pool(std::size_t tasks);
  ~worker_pool();
  worker_pool(const worker_pool&) = delete;
  worker_pool& operator=(const worker_pool&) = delete;

  std::size_t tasks() const { return threads_.size() + 1; }
  // Runs fn(context, t) for every task t, in parallel, and returns when all are done. If some threw,
  // rethrows the exception of the lowest task index (after all have finished).
  void run(task_fn fn, void* context);

 private:
  void work(std::size_t task);

  std::vector<std::thread> threads_;
  std::vector<std::exception_ptr> errors_;  // one per task
  std::mutex mutex_;
  std::condition_variable start_;
  std::condition_variable done_;
  // Spin iterations (pause instructions: tens to about a hundred microseconds) before a side blocks.
  static constexpr unsigned spin_limit = 4096;

  std::atomic<std::uint64_t> generation_{0};  // bumped by run(); a worker runs once per generation
  std::atomic<std::size_t> pending_{0};       // workers still running the current generation
  bool stop_ = false;
  task_fn fn_ = nullptr;
  void* context_ = nullptr;
};

}  // namespace cpsdrive::sim::detail
