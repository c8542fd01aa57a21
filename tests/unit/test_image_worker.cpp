// The window's image reader (live/image_worker.h) with fake decoders: jobs go
// in on one thread, are decoded on the worker's, and come back through its
// queue in order, with the failures in words; a check job only checks;
// nothing waits unless asked (drain), and the owner's end does not wait for a
// decode that never ends.
#include <gtest/gtest.h>

#include <atomic>
#include <future>
#include <mutex>
#include <thread>
#include <vector>

#include "live/image_worker.h"

namespace {

using namespace ps;
using live::ImageDone;
using live::ImageJob;
using live::ImageWorker;
using live::TextureSlot;

Result<ps::Image> fakeDecode(const std::filesystem::path& file) {
  if (file == "broken.png") return fail("cannot read broken.png: not a readable PNG file");
  return ps::Image(int(file.string().size()), 1, 1);  // a width the test can tell apart
}

TEST(ImageWorker, DecodesOffTheCallersThreadAndHandsTheResultsBackInOrder) {
  std::mutex mutex;
  std::vector<std::thread::id> decodedOn;
  std::atomic<int> wakes{0};
  ImageWorker worker(
      [&](const std::filesystem::path& f) {
        std::lock_guard lock(mutex);
        decodedOn.push_back(std::this_thread::get_id());
        return fakeDecode(f);
      },
      [](const std::filesystem::path&) -> Status { return {}; }, [&] { ++wakes; });
  worker.post({TextureSlot::NormalMap, "a.png", 1, true});
  worker.post({TextureSlot::LightProbe, "broken.png", 1, true});
  worker.post({TextureSlot::NormalMap, "longer.png", 2, true});
  worker.drain();
  const std::vector<ImageDone> done = worker.take();
  ASSERT_EQ(done.size(), 3u);
  EXPECT_EQ(done[0].job.file, "a.png");
  ASSERT_TRUE(done[0].image);
  EXPECT_EQ(done[0].image->width, 5);
  EXPECT_EQ(done[1].job.slot, TextureSlot::LightProbe);
  ASSERT_FALSE(done[1].image);
  EXPECT_EQ(done[1].image.error(), "cannot read broken.png: not a readable PNG file");
  EXPECT_EQ(done[2].job.ticket, 2u);
  EXPECT_EQ(done[2].image->width, 10);
  for (const auto& id : decodedOn) EXPECT_NE(id, std::this_thread::get_id());
  EXPECT_EQ(wakes.load(), 3) << "one wake-up per result";
  EXPECT_TRUE(worker.take().empty()) << "a result is handed back once";
}

TEST(ImageWorker, ACheckJobChecksAndDecodesNothing) {
  std::atomic<int> decodes{0}, checks{0};
  ImageWorker worker([&](const std::filesystem::path& f) { ++decodes; return fakeDecode(f); },
                     [&](const std::filesystem::path& f) -> Status {
                       ++checks;
                       if (f == "bad_header.png") return fail("cannot read bad_header.png: not a readable PNG file");
                       return {};
                     },
                     {});
  worker.post({TextureSlot::LightProbe, "probe.png", 1, false});
  worker.post({TextureSlot::LightProbe, "bad_header.png", 2, false});
  worker.drain();
  const auto done = worker.take();
  ASSERT_EQ(done.size(), 2u);
  EXPECT_TRUE(done[0].image);
  EXPECT_TRUE(done[0].image->empty());
  ASSERT_FALSE(done[1].image);
  EXPECT_NE(done[1].image.error().find("bad_header.png"), std::string::npos);
  EXPECT_EQ(decodes.load(), 0);
  EXPECT_EQ(checks.load(), 2);
}

TEST(ImageWorker, TakeNeverWaitsForADecodeUnderWay) {
  std::promise<void> go;
  std::shared_future<void> release = go.get_future().share();
  auto worker = std::make_unique<ImageWorker>(
      [release](const std::filesystem::path& f) {
        release.wait();
        return fakeDecode(f);
      },
      [](const std::filesystem::path&) -> Status { return {}; }, std::function<void()>{});
  worker->post({TextureSlot::NormalMap, "slow.png", 1, true});
  EXPECT_TRUE(worker->take().empty());
  go.set_value();
  worker->drain();
  EXPECT_EQ(worker->take().size(), 1u);
}

TEST(ImageWorker, ItsEndDoesNotWaitForADecodeThatHasNotFinished) {
  // A decode stuck on a pipe nobody writes: the worker is let go, and the
  // test releases the decode afterwards so that the thread can end.
  auto go = std::make_shared<std::promise<void>>();
  std::shared_future<void> release = go->get_future().share();
  std::atomic<bool> started{false};
  {
    ImageWorker worker(
        [release, &started](const std::filesystem::path& f) {
          started = true;
          release.wait();
          return fakeDecode(f);
        },
        [](const std::filesystem::path&) -> Status { return {}; }, std::function<void()>{});
    worker.post({TextureSlot::NormalMap, "stuck.png", 1, true});
    while (!started) std::this_thread::yield();
  }  // returns although the decode has not finished
  go->set_value();
}

}  // namespace
