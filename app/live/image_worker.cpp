#include "live/image_worker.h"

namespace ps::live {

ImageWorker::ImageWorker(ImageLoader load, ImageChecker check, std::function<void()> wake)
    : state_(std::make_shared<State>()) {
  state_->load = std::move(load);
  state_->check = std::move(check);
  state_->wake = std::move(wake);
  thread_ = std::thread([state = state_] { run(state); });
}

ImageWorker::~ImageWorker() {
  bool busy = false;
  {
    std::lock_guard lock(state_->mutex);
    state_->stop = true;
    state_->jobs.clear();
    busy = state_->busy > 0;
    // The owner's wake-up may refer to what is being destroyed.
    state_->wake = nullptr;
  }
  state_->changed.notify_all();
  if (busy) {
    thread_.detach();
  } else {
    thread_.join();
  }
}

void ImageWorker::post(ImageJob job) {
  {
    std::lock_guard lock(state_->mutex);
    state_->jobs.push_back(std::move(job));
  }
  state_->changed.notify_all();
}

std::vector<ImageDone> ImageWorker::take() {
  std::lock_guard lock(state_->mutex);
  std::vector<ImageDone> out;
  out.swap(state_->done);
  return out;
}

void ImageWorker::drain() {
  std::unique_lock lock(state_->mutex);
  state_->changed.wait(lock, [this] { return state_->jobs.empty() && state_->busy == 0; });
}

void ImageWorker::run(const std::shared_ptr<State>& state) {
  State& s = *state;
  std::unique_lock lock(s.mutex);
  for (;;) {
    s.changed.wait(lock, [&] { return s.stop || !s.jobs.empty(); });
    if (s.stop) return;
    ImageJob job = std::move(s.jobs.front());
    s.jobs.pop_front();
    ++s.busy;
    lock.unlock();
    ImageDone done{std::move(job), ps::Image()};
    if (done.job.decode) {
      done.image = s.load(done.job.file);
    } else if (Status checked = s.check(done.job.file); !checked) {
      done.image = Error{checked.error()};
    }
    lock.lock();
    --s.busy;
    if (s.stop) return;
    s.done.push_back(std::move(done));
    s.changed.notify_all();
    // Called under the lock, so that the destructor's reset cannot race it;
    // the window's wake-up (glfwPostEmptyEvent) only posts an event.
    if (s.wake) s.wake();
  }
}

}  // namespace ps::live
