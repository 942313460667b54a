// The batch's worker threads (worker_pool.hpp).
#include "worker_pool.hpp"

#include <stdexcept>

namespace cpsdrive::sim::detail {
namespace {

// A hint to the core that this is a spin-wait (lets the other hyperthread run, saves power).
inline void spin_pause() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

}  // namespace

worker_pool::worker_pool(std::size_t tasks) : errors_(tasks) {
  if (tasks < 1) throw std::invalid_argument("cpsdrive::sim worker_pool: needs at least one task");
  threads_.reserve(tasks - 1);
  for (std::size_t t = 1; t < tasks; ++t) threads_.emplace_back([this, t] { work(t); });
}

worker_pool::~worker_pool() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void worker_pool::work(std::size_t task) {
  std::uint64_t seen = 0;
  for (;;) {
    for (unsigned i = 0; i < spin_limit && generation_.load(std::memory_order_acquire) == seen; ++i) {
      spin_pause();
    }
    task_fn fn = nullptr;
    void* context = nullptr;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, [&] { return stop_ || generation_.load(std::memory_order_relaxed) != seen; });
      if (stop_) return;
      seen = generation_.load(std::memory_order_relaxed);
      fn = fn_;
      context = context_;
    }
    try {
      fn(context, task);
    } catch (...) {
      errors_[task] = std::current_exception();
    }
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
      const std::lock_guard<std::mutex> lock(mutex_);  // so the notify cannot fall between check and wait
      done_.notify_one();
    }
  }
}

void worker_pool::run(task_fn fn, void* context) {
  for (std::exception_ptr& e : errors_) e = nullptr;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    fn_ = fn;
    context_ = context;
    pending_.store(threads_.size(), std::memory_order_relaxed);
    generation_.fetch_add(1, std::memory_order_release);
  }
  start_.notify_all();
  try {
    fn(context, 0);
  } catch (...) {
    errors_[0] = std::current_exception();
  }
  for (unsigned i = 0; i < spin_limit && pending_.load(std::memory_order_acquire) != 0; ++i) spin_pause();
  {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return pending_.load(std::memory_order_acquire) == 0; });
  }
  for (const std::exception_ptr& e : errors_) {
    if (e) std::rethrow_exception(e);
  }
}

}  // namespace cpsdrive::sim::detail
