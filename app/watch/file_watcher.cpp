#include "watch/file_watcher.h"

#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <mutex>
#include <system_error>
#include <thread>

#include "watch/watcher_core.h"

namespace ps::live {
namespace fs = std::filesystem;
namespace {

// Without an eventfd (descriptor limit) the thread still stops, just not at
// once: it never sleeps longer than this.
constexpr int kNoSignalMaxSleepMs = 50;

// The path as given, and made absolute; nothing for an empty path or when the
// current directory is gone.
std::optional<WatcherCore::Request> request(const fs::path& file) {
  if (file.empty()) return std::nullopt;
  std::error_code ec;
  const fs::path absolute = fs::absolute(file, ec);
  if (ec) return std::nullopt;
  return WatcherCore::Request{file, absolute};
}

}  // namespace

struct FileWatcher::Impl {
  explicit Impl(WatcherOptions options)
      : wake(std::move(options.wake)), core(options.debounce, options.pollInterval, options.coalesceBursts) {
    signalFd = ::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
  }

  ~Impl() {
    if (signalFd >= 0) ::close(signalFd);
  }

  // Wakes the thread so it looks at the state again (or stops).
  void signal() const {
    if (signalFd < 0) return;
    const std::uint64_t one = 1;
    [[maybe_unused]] const ssize_t n = ::write(signalFd, &one, sizeof one);
  }

  void drainSignal() const {
    if (signalFd < 0) return;
    std::uint64_t count = 0;
    [[maybe_unused]] const ssize_t n = ::read(signalFd, &count, sizeof count);
  }

  void run();

  std::function<void()> wake;
  mutable std::mutex mutex;
  WatcherCore core;  // guarded by mutex
  bool stopping = false;  // guarded by mutex
  int signalFd = -1;
  std::thread thread;
};

void FileWatcher::Impl::run() {
  for (;;) {
    pollfd fds[2] = {{signalFd, POLLIN, 0}, {-1, POLLIN, 0}};
    int timeout = -1;
    {
      const std::lock_guard lock(mutex);
      if (stopping) return;
      fds[1].fd = core.inotifyFd();
      timeout = core.timeoutMs(WatcherCore::Clock::now());
    }
    if (signalFd < 0) timeout = timeout < 0 ? kNoSignalMaxSleepMs : std::min(timeout, kNoSignalMaxSleepMs);
    ::poll(fds, 2, timeout);
    bool queued = false;
    {
      const std::lock_guard lock(mutex);
      if (stopping) return;
      drainSignal();
      queued = core.step(WatcherCore::Clock::now());
    }
    if (queued && wake) wake();
  }
}

FileWatcher::FileWatcher(WatcherOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {
  impl_->thread = std::thread([impl = impl_.get()] { impl->run(); });
}

FileWatcher::~FileWatcher() {
  {
    const std::lock_guard lock(impl_->mutex);
    impl_->stopping = true;
  }
  impl_->signal();
  if (impl_->thread.joinable()) impl_->thread.join();
}

void FileWatcher::watch(const fs::path& file) {
  const auto r = request(file);
  if (!r) return;
  {
    const std::lock_guard lock(impl_->mutex);
    impl_->core.add({*r});
  }
  impl_->signal();
}

void FileWatcher::unwatch(const fs::path& file) {
  const auto r = request(file);
  if (!r) return;
  {
    const std::lock_guard lock(impl_->mutex);
    impl_->core.remove(r->second);
  }
  impl_->signal();
}

void FileWatcher::setWatched(const std::vector<fs::path>& files) {
  std::vector<WatcherCore::Request> requests;
  for (const auto& file : files)
    if (auto r = request(file)) requests.push_back(std::move(*r));
  {
    const std::lock_guard lock(impl_->mutex);
    impl_->core.replace(requests);
  }
  impl_->signal();
}

std::vector<WatchEvent> FileWatcher::takeEvents() {
  const std::lock_guard lock(impl_->mutex);
  return impl_->core.takeEvents();
}

WatchMode FileWatcher::mode() const {
  const std::lock_guard lock(impl_->mutex);
  return impl_->core.mode();
}

std::string FileWatcher::modeDescription() const {
  const std::lock_guard lock(impl_->mutex);
  return impl_->core.description();
}

}  // namespace ps::live
