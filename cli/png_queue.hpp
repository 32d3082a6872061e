// PNG files written on worker threads while decoding goes on: zlib's compression is most of the
// cost of writing a texture. Each file is written under a temporary name and renamed into place
// once whole. At most two images per thread wait, so memory stays bounded.
#pragma once

#include <condition_variable>
#include <deque>
#include <filesystem>
#include <mutex>
#include <thread>
#include <vector>

#include "v3c/decoder/video/yuv_to_rgb.hpp"
#include "v3c/syntax/status.hpp"

namespace v3c::cli {

class PngQueue {
 public:
  // `threads` 0: one per core. `level`: zlib's compression level.
  PngQueue(unsigned threads, int level);
  PngQueue(const PngQueue&) = delete;
  PngQueue& operator=(const PngQueue&) = delete;
  ~PngQueue();

  // Queues `image` for `path`; waits while the queue is full.
  void push(std::filesystem::path path, video::RgbImage image);
  // Waits for every queued file; the first failure, if any.
  [[nodiscard]] Status finish();

 private:
  struct Job {
    std::filesystem::path path;
    video::RgbImage image;
  };
  void work();

  int level_;
  size_t capacity_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> jobs_;
  size_t busy_ = 0;
  bool stopping_ = false;
  Status failure_;
  std::vector<std::thread> workers_;
};

}  // namespace v3c::cli
