// Jobs run on worker threads while the caller goes on decoding: a texture's conversion and PNG
// compression, a mesh's text, each file written as Output writes it. At most one job per worker
// waits, so memory stays bounded by what they hold.
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace v3c::cli {

class WorkQueue {
 public:
  // A job returns false when it failed, its error printed.
  using Job = std::function<bool()>;
  // `workers` threads; 0: every job runs in push(), on the caller's thread.
  explicit WorkQueue(unsigned workers);
  WorkQueue(const WorkQueue&) = delete;
  WorkQueue& operator=(const WorkQueue&) = delete;
  ~WorkQueue();  // runs what is queued

  // Queues `job`; waits while the queue is full.
  void push(Job job);
  // Whether jobs run on worker threads (not in push()).
  bool parallel() const { return !workers_.empty(); }
  // Whether a job has failed so far.
  bool failed() const { return failed_; }
  // Waits for every queued job; false when one failed.
  [[nodiscard]] bool finish();

 private:
  void work();
  bool run(const Job& job);

  size_t capacity_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> jobs_;
  size_t busy_ = 0;
  bool stopping_ = false;
  std::atomic<bool> failed_ = false;
  std::vector<std::thread> workers_;
};

// The workers of a --threads N option: none for 1 (all work on the caller's thread), else N
// beside the caller's (which mostly decodes video while they write); N = 0: one per core.
unsigned worker_threads(unsigned threads);

}  // namespace v3c::cli
