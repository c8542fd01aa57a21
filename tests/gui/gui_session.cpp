#include "gui_session.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <thread>
#include <utility>

#include <gtest/gtest.h>

namespace ps::test {

namespace {

// Every outside command runs under timeout(1): xdotool's --sync waits and
// ImageMagick's import can wait for ever (import, given a window that has
// gone, waits for a click that picks another), and one command that never
// returns would hang the whole tier until ctest kills it, with no word of
// which test or why (the CI run of 751fdc4 did so after a program died).
std::string run(const std::string& command, int timeoutSeconds = 20) {
  std::string out;
  const std::string bounded = "timeout -k 2 " + std::to_string(timeoutSeconds) + " " + command;
  if (FILE* p = popen(bounded.c_str(), "r")) {
    char buffer[256];
    while (std::fgets(buffer, sizeof buffer, p)) out += buffer;
    pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

// The programs' XDG_CACHE_HOME: one folder for this run of the tests, made
// at the first launch and removed at the end. Within a run the programs
// share Mesa's shader cache, as one user's programs do; across runs
// nothing carries over, so a test meets the cache a fresh machine has (cold,
// then warmed by the tests before it) and never a user's, and writes
// nothing under HOME.
class CacheFolder : public ::testing::Environment {
 public:
  static const std::filesystem::path& path() {
    static const std::filesystem::path dir = [] {
      auto d = std::filesystem::temp_directory_path() / ("ps-gui-cache-" + std::to_string(::getpid()));
      std::error_code ec;
      std::filesystem::remove_all(d, ec);
      std::filesystem::create_directories(d, ec);
      return d;
    }();
    return dir;
  }
  void TearDown() override {
    std::error_code ec;
    std::filesystem::remove_all(path(), ec);
  }
};
[[maybe_unused]] ::testing::Environment* const cacheFolder = ::testing::AddGlobalTestEnvironment(new CacheFolder);

}  // namespace

std::optional<std::string> GuiSession::unavailableReason() {
  if (std::getenv("DISPLAY") == nullptr) return "no X display (run under xvfb-run, as ctest does)";
  if (std::system("command -v xdotool >/dev/null 2>&1") != 0) return "xdotool is not installed (./setup.sh)";
  if (std::system("command -v import >/dev/null 2>&1") != 0) return "ImageMagick's import is not installed (./setup.sh)";
  return std::nullopt;
}

GuiSession::GuiSession(const std::filesystem::path& workDir, const std::vector<std::string>& args,
                       const Environment& env)
    : dir_(workDir), log_(workDir / "program.log") {
  // Xvfb resets itself when its last client disconnects, and a program that
  // connects during the reset is refused ("Failed to open display"): a test
  // that starts a session right after ending one can meet it. That is the
  // test's doing, not the program's, so such a start is tried again; so is
  // a fork that failed (EAGAIN is the system's state, not the program's).
  for (int attempt = 0; attempt < 3; ++attempt) {
    launch(args, env);
    const bool refused = log().find("Failed to open display") != std::string::npos;
    const bool unforked = ended_.rfind("was never started", 0) == 0;
    if (!window_.empty() || pid_ > 0 || !(refused || unforked)) break;
    ended_.clear();
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
}

void GuiSession::launch(const std::vector<std::string>& args, const Environment& env) {
  // Made before the fork, so that every program of the run finds it.
  const std::string cacheFolder = CacheFolder::path().string();
  pid_ = fork();
  if (pid_ < 0) {
    // Not waited on below: waitpid(-1) would reap any child at all.
    ended_ = std::string("was never started: fork failed (") + std::strerror(errno) + ")";
    return;
  }
  if (pid_ == 0) {
    if (chdir(dir_.c_str()) != 0) _exit(127);
    if (setenv("XDG_CONFIG_HOME", configDir().c_str(), 1) != 0) _exit(127);
    if (setenv("PS_UI_MAP", itemMapFile().c_str(), 1) != 0) _exit(127);
    if (setenv("PS_FONT", "builtin", 1) != 0) _exit(127);
    if (setenv("XDG_CACHE_HOME", cacheFolder.c_str(), 1) != 0) _exit(127);
    for (const auto& [name, value] : env) {
      if (setenv(name.c_str(), value.c_str(), 1) != 0) _exit(127);
    }
    const int fd = open(log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
    }
    std::vector<char*> argv;
    std::string binary = PS_BINARY;
    argv.push_back(binary.data());
    std::vector<std::string> copies = args;
    for (auto& a : copies) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(binary.c_str(), argv.data());
    _exit(127);
  }
  // Until the window is mapped (--onlyvisible), for 20 s at most; a program
  // that ends before it opens one is seen at once, not after the 20 s.
  const auto giveUp = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (window_.empty() && std::chrono::steady_clock::now() < giveUp) {
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      noteEnd(status);
      break;
    }
    window_ = run("xdotool search --onlyvisible --pid " + std::to_string(pid_) +
                  " --name ProgrammableShading 2>/dev/null | head -n 1");
    if (window_.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  if (!window_.empty()) {
    xdotool("windowfocus --sync " + window_);
    xdotool("mousemove --window " + window_ + " 512 384");
  }
}

GuiSession::~GuiSession() {
  if (pid_ <= 0) return;
  kill(pid_, SIGTERM);
  // A program stuck in the driver may not end on SIGTERM; the next test
  // must not wait on it for ever.
  if (!waitForExit(std::chrono::seconds(10))) {
    kill(pid_, SIGKILL);
    int status = 0;
    waitpid(pid_, &status, 0);
  }
}

bool GuiSession::running() {
  if (pid_ <= 0) return false;
  return !waitForExit(std::chrono::seconds(0));
}

void GuiSession::noteEnd(int status) {
  pid_ = -1;
  if (WIFEXITED(status)) {
    ended_ = "ended with exit code " + std::to_string(WEXITSTATUS(status));
  } else if (WIFSIGNALED(status)) {
    ended_ = std::string("was killed by signal ") + std::to_string(WTERMSIG(status)) + " (" +
             strsignal(WTERMSIG(status)) + ")";
  }
}

std::string GuiSession::log() const {
  std::ifstream in(log_);
  // Not `stream << in.rdbuf()`: from an empty file that sets failbit, and
  // the end line after it would be dropped.
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (!ended_.empty()) text += "\n[GuiSession: the program " + ended_ + "]\n";
  return text;
}

void GuiSession::xdotool(const std::string& args, int timeoutSeconds) {
  run("xdotool " + args + " 2>&1", timeoutSeconds);
}

// xdotool picks, for each event, XTEST if the window has the focus and a
// synthetic event sent to the window otherwise (xdo.c, _xdo_send_key). A key
// that takes the window away (Escape hides it at once during a long build)
// loses the focus between its press and its release: the press went through
// XTEST, the release went to the window, and the server held the key down,
// repeating it into the next test's window, which quit at once (IdeIdle and
// UniformsPanel after IdeReload's quit test, on CI). A release through XTEST
// afterwards undoes that; the server drops a release of a key that is up.
void GuiSession::releaseThroughXtest(const std::string& keys) { xdotool("keyup " + keys); }

void GuiSession::key(const std::string& keysym) {
  xdotool("key --window " + window_ + " " + keysym);
  releaseThroughXtest(keysym);
  // Give the event loop a moment to draw before the next synthetic event.
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
}

void GuiSession::chord(const std::string& modifier, const std::string& keysym) {
  xdotool("keydown --window " + window_ + " " + modifier);
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  xdotool("key --window " + window_ + " " + keysym);
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  xdotool("keyup --window " + window_ + " " + modifier);
  releaseThroughXtest(modifier + " " + keysym);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
}

void GuiSession::typeBurst(const std::vector<std::string>& parts, int delayMs) {
  // xdotool's type and key each take the rest of the command line, so every
  // part is a run of its own, straight after the one before.
  const std::string delay = " --delay " + std::to_string(delayMs) + " ";
  std::string keys;  // the keys and chords, to release through XTEST
  for (const std::string& part : parts) {
    // Long enough for every keystroke of the part at its delay.
    const int timeout = 20 + int(part.size()) * delayMs / 1000;
    if (!part.empty() && part.front() == '@') {
      xdotool("key --window " + window_ + delay + part.substr(1), timeout);
      keys += " " + part.substr(1);
    } else {
      xdotool("type --window " + window_ + delay + "-- '" + part + "'", timeout);
    }
  }
  // After the burst, which has no pause between its parts.
  if (!keys.empty()) releaseThroughXtest(keys);
}

bool GuiSession::windowVisible() const {
  if (pid_ <= 0) return false;
  return !run("xdotool search --onlyvisible --pid " + std::to_string(pid_) + " 2>/dev/null").empty();
}

bool GuiSession::waitForExit(std::chrono::seconds timeout) {
  if (pid_ <= 0) return true;  // it ended already (seen while looking for its window)
  // Looks once at least, so a timeout of 0 asks whether it has ended now.
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      noteEnd(status);
      return true;
    }
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

void GuiSession::moveMouse(int x, int y) {
  xdotool("mousemove --window " + window_ + " " + std::to_string(x) + " " + std::to_string(y));
}

void GuiSession::drag(int button, int fromX, int fromY, int toX, int toY) {
  const std::string b = std::to_string(button);
  xdotool("mousemove --window " + window_ + " " + std::to_string(fromX) + " " + std::to_string(fromY));
  xdotool("mousedown " + b);
  constexpr int kSteps = 10;
  for (int i = 1; i <= kSteps; ++i) {
    const int x = fromX + (toX - fromX) * i / kSteps;
    const int y = fromY + (toY - fromY) * i / kSteps;
    xdotool("mousemove --window " + window_ + " " + std::to_string(x) + " " + std::to_string(y));
  }
  xdotool("mouseup " + b);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
}

void GuiSession::dragAtOnce(int button, int fromX, int fromY, int toX, int toY) {
  const std::string b = std::to_string(button);
  const auto at = [&](int x, int y) {
    return "mousemove --window " + window_ + " " + std::to_string(x) + " " + std::to_string(y) + " ";
  };
  const int midX = (fromX + toX) / 2, midY = (fromY + toY) / 2;
  xdotool(at(fromX, fromY) + "mousedown " + b + " " + at(midX, midY) + at(toX, toY) + "mouseup " + b);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
}

namespace {

struct MapLine {
  std::string kind, name, window;
  ScreenRect rect;
};

std::vector<MapLine> readItemMap(const std::filesystem::path& file) {
  std::vector<MapLine> lines;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    MapLine m;
    std::string numbers;
    if (!std::getline(fields, m.kind, '\t') || !std::getline(fields, m.name, '\t') ||
        !std::getline(fields, numbers, '\t'))
      continue;
    std::getline(fields, m.window);
    std::stringstream n(numbers);
    n >> m.rect.x0 >> m.rect.y0 >> m.rect.x1 >> m.rect.y1;
    lines.push_back(m);
  }
  return lines;
}

bool labelMatches(const std::string& name, const std::string& label) {
  return name == label || name.rfind(label + "##", 0) == 0;
}

}  // namespace

std::optional<ScreenRect> GuiSession::findItem(const std::string& label, const std::string& window) const {
  for (const MapLine& m : readItemMap(itemMapFile())) {
    if (m.kind == "item" && labelMatches(m.name, label) && m.window.rfind(window, 0) == 0 && m.rect.x1 > m.rect.x0)
      return m.rect;
  }
  return std::nullopt;
}

std::optional<ScreenRect> GuiSession::findWindow(const std::string& name) const {
  for (const MapLine& m : readItemMap(itemMapFile())) {
    if (m.kind == "window" && m.name.rfind(name, 0) == 0) return m.rect;
  }
  return std::nullopt;
}

std::optional<std::string> GuiSession::state(const std::string& key) const {
  std::ifstream in(itemMapFile());
  std::string line;
  const std::string prefix = "state\t" + key + "\t";
  while (std::getline(in, line)) {
    if (line.rfind(prefix, 0) == 0) return line.substr(prefix.size());
  }
  return std::nullopt;
}

bool GuiSession::clickItem(const std::string& label, const std::string& window, std::chrono::seconds timeout) {
  // A window that has just appeared is laid out over its first frames (its
  // size is measured, then it moves into place): click only once the item
  // has stayed put for two looks at the map.
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::optional<ScreenRect> last;
  for (;;) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
    const auto r = findItem(label, window);
    if (r && last && r->x0 == last->x0 && r->y0 == last->y0 && r->x1 == last->x1 && r->y1 == last->y1) break;
    last = r;
  }
  moveMouse(last->centreX(), last->centreY());
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // ImGui finds the hovered item a frame later
  drag(1, last->centreX(), last->centreY(), last->centreX(), last->centreY());
  return true;
}
void GuiSession::mouseDown(int button) { xdotool("mousedown " + std::to_string(button)); }

void GuiSession::mouseUp(int button) { xdotool("mouseup " + std::to_string(button)); }

bool GuiSession::capture(const std::filesystem::path& png) {
  // A window whose program has ended is gone, and import would wait for a
  // click instead; say why the capture fails where the test's output shows it.
  if (!running()) {
    if (std::exchange(toldEnd_, true)) return false;
    std::fprintf(stderr, "[GuiSession: no capture, the program %s; its log:]\n%s\n",
                 ended_.empty() ? "was never started" : ended_.c_str(), log().c_str());
    return false;
  }
  const std::string cmd = "timeout -k 2 20 import -window " + window_ + " '" + png.string() + "' 2>/dev/null";
  return std::system(cmd.c_str()) == 0;
}

bool GuiSession::screenshot(const std::filesystem::path& saveAs, std::chrono::seconds timeout) {
  const auto shot = dir_ / "screenshot.jpg";
  std::error_code ec;
  std::filesystem::remove(shot, ec);
  key("s");
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  // The program writes through a temporary file and a rename, so once the
  // name exists the file is complete.
  while (!std::filesystem::exists(shot, ec)) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::filesystem::rename(shot, saveAs, ec);
  return !ec;
}

}  // namespace ps::test
