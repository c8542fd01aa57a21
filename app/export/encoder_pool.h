#pragma once
// Encoding and writing frames on worker threads, so that the render thread
// only draws and starts readbacks. Frames queue up to a bound; submit()
// blocks beyond it, which keeps memory flat when encoding is the slow part.
//
// With one thread, frames are encoded in the order they were submitted,
// which is what a byte stream (stdout into ffmpeg) needs.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "base/result.h"
#include "base/image.h"

namespace ps::exporting {

class EncoderPool {
 public:
  using Encode = std::function<Status(std::int64_t index, const ps::Image& image)>;

  // threads >= 1, maxQueued >= 1.
  EncoderPool(int threads, int maxQueued, Encode encode);
  ~EncoderPool();  // cancels and joins
  EncoderPool(const EncoderPool&) = delete;
  EncoderPool& operator=(const EncoderPool&) = delete;

  // Queues a frame; blocks while maxQueued frames wait. Does nothing after
  // cancel() or after an encode failed.
  void submit(std::int64_t index, ps::Image image);
  // Drops the frames not yet started; the ones being encoded finish.
  void cancel();
  // Waits until every queued frame is done (or dropped) and joins the
  // threads. The first failure, if any, in words.
  Status finish();

  int written() const { return written_.load(); }
  bool failed() const;

 private:
  void work();
  Encode encode_;
  int maxQueued_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;   // a frame queued, or stop
  std::condition_variable space_;   // room in the queue, or stop
  std::deque<std::pair<std::int64_t, ps::Image>> queue_;
  bool stopping_ = false;
  bool cancelled_ = false;
  std::string error_;
  std::atomic<int> written_{0};
  std::vector<std::thread> threads_;
};

}  // namespace ps::exporting
