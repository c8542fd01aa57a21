#pragma once
// Runs ProgrammableShading in a real window and drives it with xdotool, which
// sends XTEST events: to the program they are indistinguishable from a user.
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ps::test {

// A rectangle in the window's pixels, as the program's item map gives it.
struct ScreenRect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int centreX() const { return int((x0 + x1) / 2); }
  int centreY() const { return int((y0 + y1) / 2); }
};

class GuiSession {
 public:
  // Why GUI tests cannot run here (no display, no xdotool), or nullopt.
  static std::optional<std::string> unavailableReason();

  using Environment = std::vector<std::pair<std::string, std::string>>;
  // Starts the program in workDir with args and waits for its window. Its
  // XDG_CONFIG_HOME is workDir/config (configDir()), so a user's saved
  // window layout never reaches a test, and what it saves stays there; its
  // XDG_CACHE_HOME is one folder for the whole run (gui_session.cpp).
  // PS_FONT=builtin, unless env says otherwise: most tests click by pixel
  // coordinates measured with ImGui's built-in 13-pixel font. env's
  // variables are set for the program on top of that.
  GuiSession(const std::filesystem::path& workDir, const std::vector<std::string>& args, const Environment& env = {});
  ~GuiSession();
  GuiSession(const GuiSession&) = delete;
  GuiSession& operator=(const GuiSession&) = delete;

  bool hasWindow() const { return !window_.empty(); }
  pid_t pid() const { return pid_; }
  void moveMouse(int x, int y);
  const std::filesystem::path& logFile() const { return log_; }
  std::filesystem::path configDir() const { return dir_ / "config"; }
  // What the program printed, then, once it has ended, one line saying how
  // (exit code or signal), so every failure message that shows the log also
  // tells a crash from a clean refusal.
  std::string log() const;

  void key(const std::string& keysym);
  // A chord as a person types it: the modifier held across a few frames
  // around the key. (xdotool's "key ctrl+o" is so quick that ImGui's input
  // queue can apply the key after the modifier's release.)
  void chord(const std::string& modifier, const std::string& keysym);
  // One burst of keystrokes, delayMs apart, with no pause between parts: each
  // part is text to type (a newline types Return; no single quotes) or, after
  // a leading '@', one key or chord such as @BackSpace or @ctrl+s.
  void typeBurst(const std::vector<std::string>& parts, int delayMs);
  // Waits for the program to end by itself; false if it is still running.
  bool waitForExit(std::chrono::seconds timeout);
  // Whether the program is still running now (one that ended is noted, and
  // log() then says how).
  bool running();
  // Whether the program has a window on screen (mapped) now.
  bool windowVisible() const;
  // Presses button (1 left, 3 right) at from, moves to `to` in steps, releases.
  void drag(int button, int fromX, int fromY, int toX, int toY);
  // The same drag from one xdotool command: every event comes within a
  // millisecond, so the program reads them all in one frame, as from a user
  // who flicks a tab across while a slow frame is drawn.
  void dragAtOnce(int button, int fromX, int fromY, int toX, int toY);
  // A drag in parts, for looking at the window while the button is held.
  void mouseDown(int button);
  void mouseUp(int button);

  // From the program's item map (PS_UI_MAP, app/ui/item_map.h), as of its
  // last frame: the item whose label is `label` (or starts with label + "##"
  // or "###") in a window whose name starts with `window`, or a window whose
  // name starts with `name`.
  std::optional<ScreenRect> findItem(const std::string& label, const std::string& window = "") const;
  std::optional<ScreenRect> findWindow(const std::string& name) const;
  // A "state" line of the map (ItemMap::state), e.g. "tab phong.frag".
  std::optional<std::string> state(const std::string& key) const;
  // Waits up to timeout for the item to appear, then left-clicks its centre.
  bool clickItem(const std::string& label, const std::string& window = "",
                 std::chrono::seconds timeout = std::chrono::seconds(20));
  std::filesystem::path itemMapFile() const { return dir_ / "ui_map.txt"; }

  // Grabs what the window shows right now (UI included) as PNG; false, with
  // the program's log on stderr, once the program has ended.
  bool capture(const std::filesystem::path& png);

  // Presses s and waits until screenshot.jpg appears; false on timeout.
  bool screenshot(const std::filesystem::path& saveAs, std::chrono::seconds timeout = std::chrono::seconds(20));

 private:
  void launch(const std::vector<std::string>& args, const Environment& env);
  void xdotool(const std::string& args, int timeoutSeconds = 20);
  void releaseThroughXtest(const std::string& keys);
  void noteEnd(int status);
  std::filesystem::path dir_;
  std::filesystem::path log_;
  pid_t pid_ = -1;
  std::string window_;
  std::string ended_;  // how the program ended, once it has; see log()
  bool toldEnd_ = false;  // capture() has printed the log of a program that ended
};

}  // namespace ps::test
