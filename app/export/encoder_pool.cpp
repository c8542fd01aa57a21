#include "export/encoder_pool.h"

#include <cassert>
#include <exception>
#include <string>
#include <utility>

namespace ps::exporting {

EncoderPool::EncoderPool(int threads, int maxQueued, Encode encode)
    : encode_(std::move(encode)), maxQueued_(maxQueued) {
  assert(threads >= 1 && maxQueued >= 1 && encode_);
  threads_.reserve(std::size_t(threads));
  for (int i = 0; i < threads; ++i) threads_.emplace_back([this] { work(); });
}

EncoderPool::~EncoderPool() {
  cancel();
  static_cast<void>(finish());
}

void EncoderPool::submit(std::int64_t index, ps::Image image) {
  std::unique_lock lock(mutex_);
  auto dropping = [this] { return stopping_ || cancelled_ || !error_.empty(); };
  space_.wait(lock, [&] { return dropping() || queue_.size() < std::size_t(maxQueued_); });
  if (dropping()) return;
  queue_.emplace_back(index, std::move(image));
  ready_.notify_one();
}

void EncoderPool::cancel() {
  std::lock_guard lock(mutex_);
  cancelled_ = true;
  queue_.clear();
  space_.notify_all();
}

Status EncoderPool::finish() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  ready_.notify_all();
  space_.notify_all();
  for (std::thread& t : threads_) {
    if (t.joinable()) t.join();
  }
  threads_.clear();
  std::lock_guard lock(mutex_);
  if (!error_.empty()) return fail(error_);
  return {};
}

bool EncoderPool::failed() const {
  std::lock_guard lock(mutex_);
  return !error_.empty();
}

void EncoderPool::work() {
  for (;;) {
    std::unique_lock lock(mutex_);
    // Stopping still drains the queue: finish() means "write what is there".
    ready_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
    if (queue_.empty()) return;
    auto [index, image] = std::move(queue_.front());
    queue_.pop_front();
    space_.notify_one();
    lock.unlock();

    Status status;
    try {
      status = encode_(index, image);
    } catch (const std::exception& e) {
      // An encoder that throws (out of memory, say) fails the export rather
      // than the whole program.
      status = fail("encoding frame " + std::to_string(index) + " failed: " + e.what());
    }

    lock.lock();
    if (status.ok()) {
      ++written_;
    } else {
      if (error_.empty()) error_ = status.error();
      // The export has failed: nothing queued behind it is worth writing.
      queue_.clear();
      space_.notify_all();
    }
  }
}

}  // namespace ps::exporting
