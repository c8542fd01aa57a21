#pragma once
// Compiles programs on a thread of its own, with a GL context of the render
// thread's share group (gl/thread_context.h), so that a save does not stop
// the window while the driver compiles (issue 15: no UI frame during a
// recompile costs more than twice the median).
//
// The render thread queues a build and goes on drawing its frames with the
// program it has. The worker compiles and links the text, and warms the
// program up (render/warm_up.h): one small draw with the window's state,
// which makes the driver generate what it otherwise generates at the
// window's first draw. All of it lands in the driver's shader cache. When
// the worker is done, the render thread builds the same text itself, which
// the cache turns into a lookup (0.6 ms for phong.frag on llvmpipe, against
// 4 ms, and no code generation at the first draw: bench/README.md), and
// swaps it in. So the worker is worth having only while the shader cache is
// on (shader/shader_cache.h).
//
// Why not hand the worker's program itself to the render thread, as the
// share group allows: Mesa 22.3's llvmpipe then crashes in a later draw
// once a program that was made on the worker and drawn on the render thread
// is deleted and the worker's context is destroyed, as a scene switch does
// (found while writing GL test BuildWorkerTest.TheWindowDrawsOnAfterTheWorkerGoes,
// which now checks that the window draws on). The worker's program is
// deleted on the worker, and no program crosses contexts. A failed
// build has no program, and its diagnostics are taken in as they are.
//
// The worker's thread makes its context current when it starts and gives it
// up before it ends; the worker is destroyed on the thread that made it.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <string_view>
#include <thread>
#include <vector>

#include "base/result.h"
#include "gl/thread_context.h"
#include "shader/program_builder.h"

namespace ps::live {

struct FinishedBuild {
  std::uint64_t ticket = 0;
  // Its diagnostics, dependencies and expanded text; never a program (it was
  // deleted on the worker), so outcome.ok() is false and `linked` says
  // whether it linked.
  BuildOutcome outcome;
  bool linked = false;
  ProgramSources sources;  // what was built
  double warmUpMs = 0.0;   // the warm-up on the worker, after compileLinkMs
  double cacheWaitMs = 0.0;  // the cache write grace waited after the warm-up
};

class BuildWorker {
 public:
  // Runs on the worker's thread after a successful link, with its context
  // current; it must read nothing the render thread may change meanwhile.
  using WarmUp = std::function<void(const gl::Program&)>;

  // How long a warmed-up build waits before it is reported done, on a
  // software renderer (cacheWriteGraceFor). Mesa's shader cache writes its
  // entries on a thread of its own, and a lookup that comes before the write
  // misses: without the wait, about 1 save in 50 still generated its code on
  // the render thread in `bench reload` (a stall of 116 ms against 45), and
  // with it none of 300 did (llvmpipe, 2026-12-24; 20 ms did as well). It is
  // on the worker's thread, so it costs latency and not a frame, and
  // `bench reload` reports it as its own column. A GPU's first draw
  // generates little (3.4 against 2.4 ms on an H200) and no miss showed
  // there, so it waits not.
  static constexpr std::chrono::milliseconds kCacheWriteGrace{6};
  static std::chrono::milliseconds cacheWriteGraceFor(std::string_view glRenderer);

  // Fails, with the window system's reason, when the context cannot be
  // made current on the new thread. wake() is called on the worker's
  // thread after each build (GlfwWindow::postEmptyEvent wakes a window that
  // sleeps until an event).
  static Result<std::unique_ptr<BuildWorker>> start(std::unique_ptr<gl::ThreadContext> context,
                                                    std::function<void()> wake,
                                                    std::chrono::milliseconds cacheWriteGrace = {});
  BuildWorker(const BuildWorker&) = delete;
  BuildWorker& operator=(const BuildWorker&) = delete;
  // Waits for the build in progress; queued builds are dropped.
  ~BuildWorker();

  // Queues a build for owner (each reloader is one). A build of the same
  // owner that has not begun is replaced: a newer save holds the newer text.
  // The sources' reader and driver-log memory are used on the worker's
  // thread. Returns the build's ticket.
  std::uint64_t submit(const void* owner, ProgramSources sources, WarmUp warmUp = {});
  // owner's newest finished build, once; an older one not taken is dropped.
  std::optional<FinishedBuild> take(const void* owner);
  // A build of owner is queued or running.
  bool pending(const void* owner) const;
  // Some build is running now: the destructor will wait for its end.
  bool building() const;
  // Drops owner's queued and finished builds, and the result of its running
  // one: for a reloader that goes away or changes its files.
  void forget(const void* owner);

 private:
  struct Job {
    const void* owner = nullptr;
    std::uint64_t ticket = 0;
    ProgramSources sources;
    WarmUp warmUp;
  };
  struct Done {
    const void* owner = nullptr;
    FinishedBuild build;
  };

  BuildWorker(std::unique_ptr<gl::ThreadContext> context, std::function<void()> wake,
              std::chrono::milliseconds cacheWriteGrace);
  void run(std::promise<Status>& started);
  void finish(const Job& job, FinishedBuild build);

  std::unique_ptr<gl::ThreadContext> context_;
  std::function<void()> wake_;
  std::chrono::milliseconds cacheWriteGrace_;
  mutable std::mutex mutex_;
  std::condition_variable wakeWorker_;
  std::deque<Job> queue_;
  std::vector<Done> done_;
  const void* runningOwner_ = nullptr;
  std::uint64_t runningTicket_ = 0;
  std::uint64_t forgottenTicket_ = 0;  // the running build's result is dropped
  std::uint64_t nextTicket_ = 1;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace ps::live
