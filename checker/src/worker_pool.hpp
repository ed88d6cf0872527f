#pragma once
// Internal to the checker: the search's threads, started once per search
// and handed one job per phase (expand a level, insert its successors).
// Starting threads per phase threw away what each thread had warmed: the
// model's memos are per thread (model/src/organism_facts.hpp), so a thread
// started for every level met every level with empty memos and its own
// malloc arena to refill, and two threads did the work of about 1.4.

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

namespace morphcheck::checker::detail {

class WorkerPool {
 public:
  /// `threads` - 1 workers; the caller is thread 0 of every job.
  explicit WorkerPool(int threads) {
    for (int t = 1; t < threads; ++t) workers_.emplace_back([this, t] { serve(t); });
  }
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;
  ~WorkerPool() {
    {
      std::lock_guard lock(mutex_);
      closing_ = true;
    }
    wake_.notify_all();
    for (auto& w : workers_) w.join();
  }

  /// Runs work(t) for every thread t and returns once all have returned;
  /// an exception escaping a job is rethrown here (the first one).
  void run(const std::function<void(int)>& work) {
    if (workers_.empty()) { work(0); return; }
    {
      std::lock_guard lock(mutex_);
      job_ = &work;
      busy_ = static_cast<int>(workers_.size());
      ++generation_;
    }
    wake_.notify_all();
    try {
      work(0);
    } catch (...) {
      keep(std::current_exception());
    }
    std::unique_lock lock(mutex_);
    done_.wait(lock, [&] { return busy_ == 0; });
    job_ = nullptr;
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  }

 private:
  void serve(int t) {
    unsigned long seen = 0;
    for (;;) {
      const std::function<void(int)>* job = nullptr;
      {
        std::unique_lock lock(mutex_);
        wake_.wait(lock, [&] { return closing_ || generation_ != seen; });
        if (closing_) return;
        seen = generation_;
        job = job_;
      }
      try {
        (*job)(t);
      } catch (...) {
        keep(std::current_exception());
      }
      std::lock_guard lock(mutex_);
      if (--busy_ == 0) done_.notify_one();
    }
  }
  void keep(std::exception_ptr e) {
    std::lock_guard lock(mutex_);
    if (!error_) error_ = e;
  }

  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  const std::function<void(int)>* job_ = nullptr;
  unsigned long generation_ = 0;
  int busy_ = 0;
  bool closing_ = false;
  std::exception_ptr error_;
  std::vector<std::thread> workers_;
};

}  // namespace morphcheck::checker::detail
