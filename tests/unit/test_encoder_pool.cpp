// The encoder pool (export/encoder_pool.h): a bounded queue in front of
// worker threads. Encoders here record what they see instead of writing.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "export/encoder_pool.h"

namespace {

using namespace ps;
using exporting::EncoderPool;
using namespace std::chrono_literals;

ps::Image tinyImage(std::int64_t index) {
  ps::Image image(1, 1, 4);
  image.pixels[0] = float(index);
  return image;
}

// Holds encoders inside their callback until released, so that a test can
// look at the pool while the workers are busy.
class Gate {
 public:
  void wait() {
    std::unique_lock lock(mutex_);
    ++waiting_;
    changed_.notify_all();
    changed_.wait(lock, [this] { return open_; });
  }
  void open() {
    std::lock_guard lock(mutex_);
    open_ = true;
    changed_.notify_all();
  }
  // True once n callers are held (or were, before open()).
  bool waitForWaiting(int n) {
    std::unique_lock lock(mutex_);
    return changed_.wait_for(lock, 10s, [&] { return waiting_ >= n; });
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  int waiting_ = 0;
  bool open_ = false;
};

TEST(EncoderPool, OneThreadEncodesInSubmissionOrder) {
  std::vector<std::int64_t> seen;  // one worker: only it touches this
  EncoderPool pool(1, 3, [&](std::int64_t index, const ps::Image& image) -> Status {
    if (image.pixels[0] != float(index)) return fail("frame " + std::to_string(index) + " got another's image");
    seen.push_back(index);
    // Uneven work, so that a pool that let frames overtake would show it.
    if (index % 3 == 0) std::this_thread::sleep_for(1ms);
    return {};
  });
  const std::vector<std::int64_t> order = {5, 2, 9, 0, 7, 1, 3, 8, 4, 6, 11, 10};
  for (std::int64_t i : order) pool.submit(i, tinyImage(i));
  Status s = pool.finish();
  ASSERT_TRUE(s.ok()) << s.error();
  EXPECT_EQ(seen, order);
  EXPECT_EQ(pool.written(), int(order.size()));
  EXPECT_FALSE(pool.failed());
}

TEST(EncoderPool, ManyThreadsEncodeEveryFrameOnce) {
  std::mutex mutex;
  std::vector<std::int64_t> seen;
  EncoderPool pool(4, 2, [&](std::int64_t index, const ps::Image&) -> Status {
    std::lock_guard lock(mutex);
    seen.push_back(index);
    return {};
  });
  for (std::int64_t i = 0; i < 50; ++i) pool.submit(i, tinyImage(i));
  ASSERT_TRUE(pool.finish().ok());
  std::sort(seen.begin(), seen.end());
  std::vector<std::int64_t> expected(50);
  for (std::int64_t i = 0; i < 50; ++i) expected[std::size_t(i)] = i;
  EXPECT_EQ(seen, expected);
  EXPECT_EQ(pool.written(), 50);
}

TEST(EncoderPool, QueueNeverExceedsTheBound) {
  constexpr int kMaxQueued = 2;
  constexpr int kFrames = 20;
  // With one worker, a frame that has come back from submit() and has not
  // reached the encoder is in the queue: counting both sides from inside
  // the encoder sees the queue at its fullest just after a frame leaves it.
  std::atomic<int> accepted{0};
  std::atomic<int> started{0};
  std::atomic<int> deepest{0};
  EncoderPool pool(1, kMaxQueued, [&](std::int64_t, const ps::Image&) -> Status {
    const int queued = accepted.load() - (started.fetch_add(1) + 1);
    int d = deepest.load();
    while (queued > d && !deepest.compare_exchange_weak(d, queued)) {
    }
    // Slow enough that an unbounded queue would fill far past the bound.
    std::this_thread::sleep_for(3ms);
    return {};
  });
  for (int i = 0; i < kFrames; ++i) {
    pool.submit(i, tinyImage(i));
    ++accepted;
  }
  ASSERT_TRUE(pool.finish().ok());
  EXPECT_EQ(pool.written(), kFrames);
  EXPECT_LE(deepest.load(), kMaxQueued);
  EXPECT_GE(deepest.load(), 1) << "the queue never filled, so the bound was not tested";
}

TEST(EncoderPool, SubmitBlocksWhileTheQueueIsFull) {
  constexpr int kMaxQueued = 3;
  Gate gate;
  EncoderPool pool(1, kMaxQueued, [&](std::int64_t, const ps::Image&) -> Status {
    gate.wait();
    return {};
  });
  std::atomic<int> accepted{0};
  std::thread submitter([&] {
    for (int i = 0; i < 10; ++i) {
      pool.submit(i, tinyImage(i));
      ++accepted;
    }
  });
  ASSERT_TRUE(gate.waitForWaiting(1));
  // One frame in the encoder, kMaxQueued behind it, the next submit held.
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (accepted.load() < kMaxQueued + 1 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(1ms);
  }
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(accepted.load(), kMaxQueued + 1);
  gate.open();
  submitter.join();
  ASSERT_TRUE(pool.finish().ok());
  EXPECT_EQ(pool.written(), 10);
}

TEST(EncoderPool, CancelDropsQueuedFrames) {
  constexpr int kMaxQueued = 4;
  Gate gate;
  EncoderPool pool(1, kMaxQueued, [&](std::int64_t, const ps::Image&) -> Status {
    gate.wait();
    return {};
  });
  int submitted = 0;
  for (; submitted < 1 + kMaxQueued; ++submitted) pool.submit(submitted, tinyImage(submitted));
  ASSERT_TRUE(gate.waitForWaiting(1));
  pool.cancel();
  // Dropped, and without blocking although the encoder is still held.
  pool.submit(submitted, tinyImage(submitted));
  ++submitted;
  gate.open();
  Status s = pool.finish();
  EXPECT_TRUE(s.ok());
  // The frame being encoded when cancel() came finishes; the rest do not.
  EXPECT_EQ(pool.written(), 1);
  EXPECT_LT(pool.written(), submitted);
}

TEST(EncoderPool, FirstErrorIsReturnedAndLaterFramesDropped) {
  std::vector<std::int64_t> seen;
  EncoderPool pool(1, 2, [&](std::int64_t index, const ps::Image&) -> Status {
    seen.push_back(index);
    if (index == 3) return fail("disk full writing frame 3");
    if (index == 4) return fail("a later failure that must not win");
    return {};
  });
  for (std::int64_t i = 0; i < 20; ++i) pool.submit(i, tinyImage(i));
  Status s = pool.finish();
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error(), "disk full writing frame 3");
  EXPECT_TRUE(pool.failed());
  EXPECT_EQ(pool.written(), 3);
  // Whatever was queued when frame 3 failed is dropped, and so is every
  // frame submitted after: 20 frames submitted, few encoded.
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.back(), 3);
  EXPECT_LT(seen.size(), 20u);
}

TEST(EncoderPool, ThrowingEncoderFailsTheExport) {
  EncoderPool pool(2, 2, [](std::int64_t, const ps::Image&) -> Status { throw std::runtime_error("boom"); });
  pool.submit(0, tinyImage(0));
  Status s = pool.finish();
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("boom"), std::string::npos) << s.error();
  EXPECT_EQ(pool.written(), 0);
}

TEST(EncoderPool, FinishWithNothingSubmittedIsOk) {
  std::atomic<int> calls{0};
  EncoderPool pool(3, 1, [&](std::int64_t, const ps::Image&) -> Status {
    ++calls;
    return {};
  });
  EXPECT_TRUE(pool.finish().ok());
  EXPECT_EQ(pool.written(), 0);
  EXPECT_EQ(calls.load(), 0);
  // A second finish has nothing to join and says the same.
  EXPECT_TRUE(pool.finish().ok());
}

TEST(EncoderPool, DestructorCancelsAndJoins) {
  std::atomic<int> calls{0};
  {
    EncoderPool pool(1, 8, [&](std::int64_t, const ps::Image&) -> Status {
      ++calls;
      std::this_thread::sleep_for(20ms);
      return {};
    });
    for (int i = 0; i < 8; ++i) pool.submit(i, tinyImage(i));
  }
  // Joined: no encoder runs after the pool is gone, and not all 8 ran.
  const int afterDestruction = calls.load();
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(calls.load(), afterDestruction);
  EXPECT_LT(afterDestruction, 8);
}

}  // namespace
