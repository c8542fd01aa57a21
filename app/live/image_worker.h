#pragma once
// A thread that reads image files for the window, so that the first frame
// never waits for a decode (issue 14). It only reads and decodes: no GL
// here. The render thread posts jobs and takes the results back through a
// queue, and uploads the pixels itself (live/texture_loader.h).
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "base/image.h"
#include "base/result.h"

namespace ps::live {

enum class TextureSlot { NormalMap, LightProbe };

// Decoding image files needs an image library, which this layer must not
// link; the caller passes the functions in (app/io's loadImage, checkImage).
using ImageLoader = std::function<Result<ps::Image>(const std::filesystem::path&)>;
using ImageChecker = std::function<Status(const std::filesystem::path&)>;

struct ImageJob {
  TextureSlot slot = TextureSlot::NormalMap;
  std::filesystem::path file;
  std::uint64_t ticket = 0;  // the slot's request number; a newer one makes this result stale
  bool decode = true;        // false: only check the file (ImageChecker), for a slot nothing samples
};

struct ImageDone {
  ImageJob job;
  Result<ps::Image> image = ps::Image();  // empty for a check that passed
};

class ImageWorker {
 public:
  // `wake` runs on the worker after each result is queued (the window
  // posts an empty event so that its loop takes it at once).
  ImageWorker(ImageLoader load, ImageChecker check, std::function<void()> wake);
  // Drops the queued jobs. A decode under way is not interrupted and not
  // waited for (a huge file, or a pipe that no one writes, must not hold up
  // quitting): the thread is let go and ends with its decode.
  ~ImageWorker();
  ImageWorker(const ImageWorker&) = delete;
  ImageWorker& operator=(const ImageWorker&) = delete;

  void post(ImageJob job);
  // What has finished since the last call, in order; never waits.
  std::vector<ImageDone> take();
  // Waits until every job posted so far has finished; take() then returns them.
  void drain();

 private:
  // Shared with the thread, which may outlive this object (see above).
  struct State {
    ImageLoader load;
    ImageChecker check;
    std::function<void()> wake;
    std::mutex mutex;
    std::condition_variable changed;
    std::deque<ImageJob> jobs;
    std::vector<ImageDone> done;
    int busy = 0;  // jobs taken off the queue and not yet done
    bool stop = false;
  };
  static void run(const std::shared_ptr<State>& state);

  std::shared_ptr<State> state_;
  std::thread thread_;
};

}  // namespace ps::live
