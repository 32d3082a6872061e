#include "png_queue.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include "v3c/decoder/video/png_writer.hpp"

namespace v3c::cli {

namespace fs = std::filesystem;

PngQueue::PngQueue(unsigned threads, int level) : level_(level) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  capacity_ = 2 * size_t{threads};
  for (unsigned i = 0; i < threads; ++i) workers_.emplace_back([this] { work(); });
}

PngQueue::~PngQueue() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void PngQueue::push(fs::path path, video::RgbImage image) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return jobs_.size() < capacity_; });
  jobs_.push_back({std::move(path), std::move(image)});
  lock.unlock();
  changed_.notify_all();
}

Status PngQueue::finish() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return jobs_.empty() && busy_ == 0; });
  return failure_;
}

void PngQueue::work() {
  for (;;) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return stopping_ || !jobs_.empty(); });
    if (jobs_.empty()) return;  // stopping, and nothing left
    Job job = std::move(jobs_.front());
    jobs_.pop_front();
    ++busy_;
    lock.unlock();
    changed_.notify_all();

    // The temporary name ends in .png: the writer picks the format by it.
    const fs::path temporary =
        job.path.parent_path() /
        fmt::format(".{}.v3c-{}.png", job.path.filename().string(), ::getpid());
    Status st = video::write_png(temporary.string(), job.image, level_);
    std::error_code ec;
    if (st.ok()) fs::rename(temporary, job.path, ec);
    if (!st.ok() || ec) {
      fs::remove(temporary, ec);
      if (st.ok()) st = Status(Error{"cannot write " + job.path.string(), {}, 0});
    }

    lock.lock();
    --busy_;
    if (!st.ok() && failure_.ok()) failure_ = st;
    lock.unlock();
    changed_.notify_all();
  }
}

}  // namespace v3c::cli
