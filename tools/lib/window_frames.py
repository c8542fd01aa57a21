"""What the window benchmarks under tools/ share: reading the window's frame
log (--frame-log, ui/frame_log.h), waiting for it to go quiet, and xdotool."""
import subprocess
import time


def read_frames(log):
    """Every logged UI frame as (ui_ms, scene_drawn, scene_frames, divisor,
    last_full_ms); comment lines (each scene's header) are skipped."""
    frames = []
    try:
        with open(log) as f:
            for line in f:
                if line.startswith("#") or not line.strip():
                    continue
                idx, ui_ms, drawn, scenes, divisor, full_ms = line.split()[:6]
                frames.append((float(ui_ms), int(drawn), int(scenes), int(divisor), float(full_ms)))
    except FileNotFoundError:
        pass
    return frames


def settle(log, quiet_s=1.5, timeout_s=300):
    """Waits until no frame has been logged for quiet_s seconds; returns the
    frame count and when the count last changed (time.monotonic())."""
    count, changed, deadline = -1, time.monotonic(), time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        n = len(read_frames(log))
        if n != count:
            count, changed = n, time.monotonic()
        elif n > 0 and time.monotonic() - changed >= quiet_s:
            return n, changed
        time.sleep(0.05)
    raise RuntimeError("the window never went idle")


def xdotool(*args):
    return subprocess.run(["xdotool", *args], check=True, capture_output=True, text=True).stdout.strip()


def window_of(pid):
    """The program's window, once it is visible."""
    found = xdotool("search", "--sync", "--onlyvisible", "--pid", str(pid), "--name", "ProgrammableShading")
    return found.splitlines()[0]
