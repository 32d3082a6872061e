#include "work_queue.hpp"

#include <new>
#include <system_error>

#include "output.hpp"

namespace v3c::cli {

WorkQueue::WorkQueue(unsigned workers) : capacity_(workers) {
  for (unsigned i = 0; i < workers; ++i) workers_.emplace_back([this] { work(); });
}

WorkQueue::~WorkQueue() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  for (std::thread& t : workers_) t.join();
}

bool WorkQueue::run(const Job& job) {
  // An exception may not leave a worker thread: it ends the job as a failure.
  try {
    return job();
  } catch (const std::bad_alloc&) {
    print_error("out of memory writing a file (see --max-memory)");
  } catch (const std::system_error& e) {
    print_error(std::string("writing a file failed: ") + e.what());
  }
  return false;
}

void WorkQueue::push(Job job) {
  if (workers_.empty()) {
    if (!run(job)) failed_ = true;
    return;
  }
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return jobs_.size() < capacity_; });
  jobs_.push_back(std::move(job));
  lock.unlock();
  changed_.notify_all();
}

bool WorkQueue::finish() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return jobs_.empty() && busy_ == 0; });
  return !failed_;
}

void WorkQueue::work() {
  for (;;) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return stopping_ || !jobs_.empty(); });
    if (jobs_.empty()) return;  // stopping, and nothing left
    Job job = std::move(jobs_.front());
    jobs_.pop_front();
    ++busy_;
    lock.unlock();
    changed_.notify_all();
    const bool ok = run(job);
    lock.lock();
    --busy_;
    if (!ok) failed_ = true;
    lock.unlock();
    changed_.notify_all();
  }
}

unsigned worker_threads(unsigned threads) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  return threads == 1 ? 0 : threads;
}

}  // namespace v3c::cli
