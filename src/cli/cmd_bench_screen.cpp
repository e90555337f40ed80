// star-rt bench screen: how long one capture of a 960x320 window takes
// through the screen adapter (XShm + conversion into an RGB view). Without
// --window it opens its own window with changing content on a second X
// connection (and its own Xvfb if DISPLAY is unset).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <set>
#include <thread>
#include <vector>

#include "cli/command.h"
#include "core/stats.h"
#include "core/hash.h"
#include "screen/capture.h"
#include "screen/pattern_window.h"
#include "screen/windows.h"
#include "screen/xvfb.h"

namespace {
struct Options {
  std::string window;
  int frames = 2000;
  int width = 960, height = 320;
  bool no_shm = false;
  bool json = false;
};

// Draws a moving gradient into the window at about 60 Hz until told to stop.
void animate(const std::string& display, int w, int h, std::atomic<bool>& stop, std::atomic<int>& state,
             star::screen::WindowId& id) {
  using namespace star::screen;
  auto d = XDisplay::open(display);
  if (!d) { state = -1; return; }
  auto win = PatternWindow::open(**d, "star-rt bench screen", 0, 0, w, h);
  if (!win) { state = -1; return; }
  id = (*win)->id();
  star::RgbImage img(w, h);
  for (int t = 0; !stop; ++t) {
    for (int y = 0; y < h; ++y) {
      uint8_t* r = img.view().row(y);
      for (int x = 0; x < w; ++x) {
        r[3 * x] = static_cast<uint8_t>(x + t * 3);
        r[3 * x + 1] = static_cast<uint8_t>(y * 2 + t);
        r[3 * x + 2] = static_cast<uint8_t>((x ^ y) + t * 5);
      }
    }
    if (!(*win)->show(img.view())) break;
    if (t == 0) state = 1;
    std::this_thread::sleep_for(std::chrono::milliseconds(16));
  }
}

star::Status run_bench(const Options& o) {
  using namespace star::screen;
  if (o.frames < 10) return star::Status::error("--frames " + std::to_string(o.frames) + " (expected at least 10)");
  std::unique_ptr<XvfbServer> xvfb;
  std::string display;
  if (auto s = ensure_display(XvfbDef{}, xvfb, display); !s) return s;
  auto d = XDisplay::open(display);
  if (!d) return d.status();
  std::atomic<bool> stop{false};
  std::atomic<int> state{0};
  WindowId own = 0;
  std::thread painter;
  WindowInfo target;
  if (o.window.empty()) {
    painter = std::thread(animate, display, o.width, o.height, std::ref(stop), std::ref(state), std::ref(own));
    for (int i = 0; i < 500 && state == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (state != 1) {
      stop = true;
      painter.join();
      return star::Status::error("bench screen: could not open its own window on " + display);
    }
    auto w = window_info(**d, own);
    if (!w) { stop = true; painter.join(); return w.status(); }
    target = *w;
  } else {
    auto q = WindowQuery::parse(o.window);
    if (!q) return q.status();
    auto w = find_window(**d, *q);
    if (!w) return w.status();
    target = *w;
  }
  auto finish = [&](star::Status s) {
    stop = true;
    if (painter.joinable()) painter.join();
    return s;
  };
  CaptureDef def;
  def.window = target.id;
  def.allow_shm = !o.no_shm;
  auto cap = WindowCapture::open(**d, def);
  if (!cap) return finish(cap.status());
  star::RgbImage img((*cap)->width(), (*cap)->height());
  std::vector<double> ms;
  ms.reserve(o.frames);
  std::set<uint64_t> distinct;
  double t_first = 0, t_last = 0;
  for (int i = 0; i < o.frames; ++i) {
    auto st = (*cap)->grab(img.view());
    if (!st) return finish(st.status());
    if (i == 0) t_first = st->t_start_s;
    t_last = st->t_end_s;
    ms.push_back((st->t_end_s - st->t_start_s) * 1e3);
    // Proof the content is live (not a stale buffer): a sparse hash of one row.
    if (i % 16 == 0) distinct.insert(star::fnv1a(img.view().row(img.height / 2), img.width * 3));
  }
  auto sorted = ms;
  std::sort(sorted.begin(), sorted.end());
  auto pct = [&](double p) { return p == 0.5 ? star::median_of(ms) : star::percentile_of(ms, p); };
  double mean = 0;
  for (double v : ms) mean += v;
  mean /= ms.size();
  star::Json j;
  j["window"] = window_hex(target.id);
  j["title"] = target.title;
  j["width"] = img.width;
  j["height"] = img.height;
  j["frames"] = o.frames;
  j["method"] = (*cap)->method();
  j["median_ms"] = pct(0.5);
  j["p99_ms"] = pct(0.99);
  j["mean_ms"] = mean;
  j["max_ms"] = sorted.back();
  j["captures_per_s"] = o.frames / (t_last - t_first);
  j["distinct_frames_sampled"] = distinct.size();
  j["bar_ms"] = 3.39;  // the paper's screenshot time
  j["own_window"] = o.window.empty();
  j["started_xvfb"] = static_cast<bool>(xvfb);
  cap->reset();
  finish(star::Status::ok());
  star::cli::print_result(j, o.json);
  return star::Status::ok();
}

void reg(CLI::App& root, star::cli::Action& run) {
  auto* bench = star::cli::group(root, "bench", "speed measurements");
  auto opt = std::make_shared<Options>();
  auto* cmd = bench->add_subcommand("screen", "capture time of a window through XShm");
  cmd->add_option("--window", opt->window, "window to capture (default: its own 960x320 window)");
  cmd->add_option("--frames", opt->frames, "captures to time");
  cmd->add_flag("--no-shm", opt->no_shm, "time the XGetImage fallback instead");
  cmd->add_flag("--json", opt->json, "machine-readable output");
  cmd->callback([&run, opt] { run = [opt] { return run_bench(*opt); }; });
}
STAR_REGISTER_COMMAND("bench_screen", reg);
}  // namespace
