// star-rt capture: grabs one window (or a region of it) through the screen
// adapter and writes a PNG; --compare checks it against a reference PNG;
// --list shows the windows there are.
#include <cstdio>
#include <memory>

#include "cli/command.h"
#include "core/image_io.h"
#include "screen/capture.h"
#include "screen/windows.h"

namespace {
struct Options {
  std::string window;
  std::string out;
  std::string compare;
  std::vector<int> region;
  bool list = false;
  bool json = false;
};

star::Status run_capture(const Options& o) {
  using namespace star::screen;
  auto d = XDisplay::open();
  if (!d) return d.status();
  if (o.list) {
    auto all = list_windows(**d);
    if (!all) return all.status();
    star::Json arr = star::Json::array();
    for (const auto& w : *all)
      arr.push_back({{"id", window_hex(w.id)}, {"title", w.title}, {"class", w.wm_class}, {"x", w.x}, {"y", w.y},
                     {"width", w.width}, {"height", w.height}, {"viewable", w.viewable}});
    if (o.json) star::cli::print_result(star::Json{{"windows", arr}}, true);
    else
      for (const auto& w : *all)
        std::printf("%s %dx%d+%d+%d %s '%s' class '%s'\n", window_hex(w.id).c_str(), w.width, w.height, w.x, w.y,
                    w.viewable ? "visible" : "hidden", w.title.c_str(), w.wm_class.c_str());
    return star::Status::ok();
  }
  if (o.window.empty()) return star::Status::error("capture: --window is required (or --list)");
  if (o.out.empty() && o.compare.empty()) return star::Status::error("capture: --out or --compare is required");
  auto q = WindowQuery::parse(o.window);
  if (!q) return q.status();
  auto w = find_window(**d, *q);
  if (!w) return w.status();
  CaptureDef def;
  def.window = w->id;
  if (!o.region.empty()) {
    if (o.region.size() != 4) return star::Status::error("--region: expected X Y W H");
    def.region = CaptureRegion{o.region[0], o.region[1], o.region[2], o.region[3]};
  }
  auto cap = WindowCapture::open(**d, def);
  if (!cap) return cap.status();
  star::RgbImage img((*cap)->width(), (*cap)->height());
  auto st = (*cap)->grab(img.view());
  if (!st) return st.status();
  star::Json j;
  j["window"] = window_hex(w->id);
  j["title"] = w->title;
  j["width"] = img.width;
  j["height"] = img.height;
  j["method"] = (*cap)->method();
  j["capture_ms"] = (st->t_end_s - st->t_start_s) * 1e3;
  if (!o.out.empty()) {
    if (auto s = star::write_png(o.out, img.view()); !s) return s;
    j["out"] = o.out;
  }
  if (!o.compare.empty()) {
    auto ref = star::read_png(o.compare);
    if (!ref) return ref.status();
    if (ref->width != img.width || ref->height != img.height)
      return star::Status::error("--compare " + o.compare + ": " + std::to_string(ref->width) + "x" +
                                 std::to_string(ref->height) + " (expected the capture's " + std::to_string(img.width) +
                                 "x" + std::to_string(img.height) + ")");
    long differing = 0;
    int max_diff = 0;
    for (size_t i = 0; i < img.pixels.size(); i += 3) {
      int d0 = 0;
      for (int c = 0; c < 3; ++c) d0 = std::max(d0, std::abs(int(img.pixels[i + c]) - int(ref->pixels[i + c])));
      if (d0) ++differing;
      max_diff = std::max(max_diff, d0);
    }
    j["differing_pixels"] = differing;
    j["max_channel_diff"] = max_diff;
  }
  star::cli::print_result(j, o.json);
  return star::Status::ok();
}

void reg(CLI::App& root, star::cli::Action& run) {
  auto opt = std::make_shared<Options>();
  auto* cmd = root.add_subcommand("capture", "grab a window to PNG through the screen adapter (X11)");
  cmd->add_option("--window", opt->window, "title, title:T, contains:T, class:C or id:0x...");
  cmd->add_option("--out", opt->out, "PNG to write");
  cmd->add_option("--compare", opt->compare, "reference PNG: count the differing pixels");
  cmd->add_option("--region", opt->region, "X Y W H inside the window")->expected(4);
  cmd->add_flag("--list", opt->list, "list the windows on the display");
  cmd->add_flag("--json", opt->json, "machine-readable output");
  cmd->callback([&run, opt] { run = [opt] { return run_capture(*opt); }; });
}
STAR_REGISTER_COMMAND("capture", reg);
}  // namespace
