// star-rt launch dino | xvfb: starts what screen play needs and leaves it
// running; prints the display, window id and pids (kill them with
// `kill -- -PID`: each runs in its own process group).
#include <memory>

#include "cli/command.h"
#include "screen/dino_launcher.h"
#include "screen/xvfb.h"

namespace {
struct DinoOptions {
  std::string chromium = "chromium";
  int width = 1200, height = 500;
  double timeout_s = 40;
  std::string log = "/dev/null";
  bool json = false;
};
struct XvfbOptions {
  int width = 1280, height = 720;
  bool json = false;
};

star::Status run_dino(const DinoOptions& o) {
  star::screen::DinoLaunchDef def;
  def.chromium = o.chromium;
  def.window_width = o.width;
  def.window_height = o.height;
  def.timeout_s = o.timeout_s;
  def.log_path = o.log;
  auto s = star::screen::launch_dino(def);
  if (!s) return s.status();
  auto& ses = **s;
  star::Json j;
  j["display"] = ses.display;
  j["window"] = star::screen::window_hex(ses.window.id);
  j["window_id"] = ses.window.id;
  j["title"] = ses.window.title;
  j["width"] = ses.window.width;
  j["height"] = ses.window.height;
  j["chromium_pid"] = ses.chromium.pid();
  j["xvfb_pid"] = ses.xvfb ? ses.xvfb->pid() : 0;
  j["started_xvfb"] = static_cast<bool>(ses.xvfb);
  j["profile_dir"] = ses.profile_dir;
  ses.detach();
  star::cli::print_result(j, o.json);
  return star::Status::ok();
}

star::Status run_xvfb(const XvfbOptions& o) {
  star::screen::XvfbDef def;
  def.width = o.width;
  def.height = o.height;
  def.die_with_parent = false;
  auto x = star::screen::XvfbServer::start(def);
  if (!x) return x.status();
  star::Json j;
  j["display"] = (*x)->display();
  j["xvfb_pid"] = (*x)->pid();
  (*x)->detach();
  star::cli::print_result(j, o.json);
  return star::Status::ok();
}

void reg(CLI::App& root, star::cli::Action& run) {
  auto* launch = star::cli::group(root, "launch", "start what screen play needs (Xvfb, Chromium's dino game)");
  auto d = std::make_shared<DinoOptions>();
  auto* dino = launch->add_subcommand("dino", "Chromium's chrome://dino in a fixed window (Xvfb if DISPLAY is unset)");
  dino->add_option("--chromium", d->chromium, "Chromium executable");
  dino->add_option("--width", d->width, "outer window width (1200: the canvas at a clean 2x)");
  dino->add_option("--height", d->height, "outer window height");
  dino->add_option("--timeout", d->timeout_s, "seconds to wait for the browser and the page");
  dino->add_option("--log", d->log, "file for Chromium's output");
  dino->add_flag("--json", d->json, "machine-readable output");
  dino->callback([&run, d] { run = [d] { return run_dino(*d); }; });
  auto x = std::make_shared<XvfbOptions>();
  auto* xvfb = launch->add_subcommand("xvfb", "a virtual X server on a free display (:97 and up)");
  xvfb->add_option("--width", x->width, "screen width");
  xvfb->add_option("--height", x->height, "screen height");
  xvfb->add_flag("--json", x->json, "machine-readable output");
  xvfb->callback([&run, x] { run = [x] { return run_xvfb(*x); }; });
}
STAR_REGISTER_COMMAND("launch", reg);
}  // namespace
