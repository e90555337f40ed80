#include "screen/dino_launcher.h"

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "screen/keyboard.h"
#include "screen/x11.h"

namespace star::screen {

namespace {
void sleep_s(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }
}  // namespace

void DinoSession::detach() {
  detached = true;
  chromium.detach();
  if (xvfb) xvfb->detach();
}

DinoSession::~DinoSession() {
  if (detached) return;
  chromium.stop(3.0);  // before its display goes
  xvfb.reset();
  if (!profile_dir.empty()) {
    std::error_code ec;
    std::filesystem::remove_all(profile_dir, ec);
  }
}

Result<std::unique_ptr<DinoSession>> launch_dino(const DinoLaunchDef& def) {
  // Check what we can before starting anything, so a failure leaves nothing behind.
  std::string exe = find_executable(def.chromium);
  if (exe.empty())
    return Status::error("chromium '" + def.chromium +
                         "': not found (expected Debian's chromium package: apt-get install chromium)");
  if (def.window_width < 600 || def.window_height < 300)
    return Status::error("dino window " + std::to_string(def.window_width) + "x" + std::to_string(def.window_height) +
                         ": too small (expected at least 600x300, so the game keeps its full speed)");
  auto session = std::make_unique<DinoSession>();
  if (!def.display.empty()) {
    session->display = def.display;
  } else {
    XvfbDef xd;
    xd.width = std::max(1280, def.window_width);
    xd.height = std::max(720, def.window_height);
    xd.die_with_parent = def.die_with_parent;  // false: it must outlive `star-rt launch dino`
    if (auto s = ensure_display(xd, session->xvfb, session->display); !s) return s;
  }
  auto dpy = XDisplay::open(session->display);
  if (!dpy) return dpy.status();

  char tmpl[] = "/tmp/star-rt-chromium-XXXXXX";
  if (!mkdtemp(tmpl)) return Status::error("chromium profile: cannot create a directory in /tmp");
  session->profile_dir = tmpl;
  SpawnDef sd;
  sd.argv = {exe, "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--no-default-browser-check",
             "--disable-background-networking", "--disable-component-update", "--disable-sync", "--test-type",
             "--password-store=basic", "--force-device-scale-factor=1",
             "--disable-features=Translate,MediaRouter", "--user-data-dir=" + session->profile_dir,
             "--window-size=" + std::to_string(def.window_width) + "," + std::to_string(def.window_height),
             "--window-position=0,0"};
  sd.env = {{"DISPLAY", session->display}};
  sd.output_path = def.log_path;
  sd.die_with_parent = def.die_with_parent;
  auto proc = ChildProcess::spawn(sd);
  if (!proc) return proc.status();
  session->chromium = std::move(*proc);

  WindowQuery by_class;
  by_class.by = WindowQuery::By::Class;
  by_class.text = "chromium";
  auto t0 = std::chrono::steady_clock::now();
  auto left = [&] { return def.timeout_s - std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  Result<WindowInfo> win = Status::error("chromium: no window");
  while (left() > 0) {
    if (!session->chromium.running())
      return Status::error("chromium: exited with code " + std::to_string(session->chromium.exit_code()) +
                           " before opening a window (see " + def.log_path + ")");
    win = find_window(**dpy, by_class);
    // The real browser window is the big one with a title (not the 1x1 helpers).
    if (win && win->viewable && win->width >= 600 && !win->title.empty()) break;
    sleep_s(0.2);
  }
  if (!win || !win->viewable)
    return Status::error("chromium: no visible browser window after " + std::to_string(def.timeout_s) + " s");
  auto kb = XTestKeyboard::open(**dpy);
  if (!kb) return kb.status();
  // The omnibox sequence of the facts sheet: chrome://dino on the command line
  // shows the new-tab page instead.
  bool loaded = false;
  for (int attempt = 0; attempt < 3 && !loaded && left() > 0; ++attempt) {
    sleep_s(attempt == 0 ? 1.0 : 2.0);  // let the first paint settle
    if (auto s = focus_window(**dpy, win->id); !s) return s;
    if (auto s = (*kb)->tap("ctrl+l"); !s) return s;
    sleep_s(0.3);
    if (auto s = (*kb)->type_text("chrome://dino"); !s) return s;
    sleep_s(0.2);
    if (auto s = (*kb)->tap("Return"); !s) return s;
    while (left() > 0) {
      auto w = window_info(**dpy, win->id);
      if (!w) return Status::error("chromium: its window closed while loading chrome://dino");
      if (w->title.find("dino") != std::string::npos) {
        loaded = true;
        win = *w;
        break;
      }
      if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > 8.0 * (attempt + 1)) break;
      sleep_s(0.1);
    }
  }
  if (!loaded) return Status::error("chromium: chrome://dino did not load (window title stayed '" + win->title + "')");
  sleep_s(0.5);
  if (auto s = focus_window(**dpy, win->id); !s) return s;
  auto fresh = window_info(**dpy, win->id);
  if (!fresh) return fresh.status();
  session->window = *fresh;
  return session;
}

}  // namespace star::screen
