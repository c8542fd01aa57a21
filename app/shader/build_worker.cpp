#include "shader/build_worker.h"

#include <algorithm>
#include <chrono>

#include "gl/gl.h"
#include "gl/loader.h"

namespace ps::live {

BuildWorker::BuildWorker(std::unique_ptr<gl::ThreadContext> context, std::function<void()> wake,
                         std::chrono::milliseconds cacheWriteGrace)
    : context_(std::move(context)), wake_(std::move(wake)), cacheWriteGrace_(cacheWriteGrace) {}

std::chrono::milliseconds BuildWorker::cacheWriteGraceFor(std::string_view glRenderer) {
  return gl::isSoftwareRenderer(glRenderer) ? kCacheWriteGrace : std::chrono::milliseconds{0};
}

Result<std::unique_ptr<BuildWorker>> BuildWorker::start(std::unique_ptr<gl::ThreadContext> context,
                                                        std::function<void()> wake,
                                                        std::chrono::milliseconds cacheWriteGrace) {
  std::unique_ptr<BuildWorker> worker(new BuildWorker(std::move(context), std::move(wake), cacheWriteGrace));
  std::promise<Status> started;
  std::future<Status> ready = started.get_future();
  worker->thread_ = std::thread([w = worker.get(), &started] { w->run(started); });
  if (Status status = ready.get(); !status) {
    worker->thread_.join();
    return Error{status.error()};
  }
  return worker;
}

BuildWorker::~BuildWorker() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wakeWorker_.notify_all();
  if (thread_.joinable()) thread_.join();
}

std::uint64_t BuildWorker::submit(const void* owner, ProgramSources sources, WarmUp warmUp) {
  std::uint64_t ticket = 0;
  {
    std::lock_guard lock(mutex_);
    ticket = nextTicket_++;
    std::erase_if(queue_, [owner](const Job& j) { return j.owner == owner; });
    queue_.push_back({owner, ticket, std::move(sources), std::move(warmUp)});
  }
  wakeWorker_.notify_all();
  return ticket;
}

std::optional<FinishedBuild> BuildWorker::take(const void* owner) {
  std::lock_guard lock(mutex_);
  auto it = std::find_if(done_.begin(), done_.end(), [owner](const Done& d) { return d.owner == owner; });
  if (it == done_.end()) return std::nullopt;
  FinishedBuild build = std::move(it->build);
  done_.erase(it);
  return build;
}

bool BuildWorker::pending(const void* owner) const {
  std::lock_guard lock(mutex_);
  return runningOwner_ == owner ||
         std::any_of(queue_.begin(), queue_.end(), [owner](const Job& j) { return j.owner == owner; });
}

void BuildWorker::forget(const void* owner) {
  std::lock_guard lock(mutex_);
  std::erase_if(queue_, [owner](const Job& j) { return j.owner == owner; });
  if (runningOwner_ == owner) forgottenTicket_ = runningTicket_;
  std::erase_if(done_, [owner](const Done& d) { return d.owner == owner; });
}

void BuildWorker::run(std::promise<Status>& started) {
  if (!context_->makeCurrent()) {
    started.set_value(fail("the window system would not make a second OpenGL context current on the build thread"));
    return;
  }
  started.set_value(Status{});
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      wakeWorker_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (stopping_) break;
      job = std::move(queue_.front());
      queue_.pop_front();
      runningOwner_ = job.owner;
      runningTicket_ = job.ticket;
    }
    FinishedBuild build;
    build.ticket = job.ticket;
    build.outcome = buildProgram(job.sources);
    if (build.outcome.ok() && job.warmUp) {
      const auto before = std::chrono::steady_clock::now();
      job.warmUp(*build.outcome.program);
      build.warmUpMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - before).count();
    }
    build.linked = build.outcome.ok();
    build.outcome.program.reset();
    glFinish();
    if (build.linked && job.warmUp && cacheWriteGrace_.count() > 0) {
      const auto before = std::chrono::steady_clock::now();
      std::this_thread::sleep_for(cacheWriteGrace_);
      build.cacheWaitMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - before).count();
    }
    build.sources = std::move(job.sources);
    finish(job, std::move(build));
    if (wake_) wake_();
  }
  context_->release();
}

bool BuildWorker::building() const {
  std::lock_guard lock(mutex_);
  return runningOwner_ != nullptr;
}

void BuildWorker::finish(const Job& job, FinishedBuild build) {
  std::lock_guard lock(mutex_);
  runningOwner_ = nullptr;
  if (forgottenTicket_ == job.ticket) return;
  std::erase_if(done_, [&job](const Done& d) { return d.owner == job.owner; });
  done_.push_back({job.owner, std::move(build)});
}

}  // namespace ps::live
