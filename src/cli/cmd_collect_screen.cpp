// star-rt collect screen --game dino: labelled patches (and frames for the AIM
// basis, and logged jumps for the jump model) captured from the real game.
// Launches Chromium on chrome://dino (a private Xvfb when DISPLAY is unset),
// plays it with the labeller-driven rule player (tools/dino_labels.h) in real
// time, restarts after every crash, and labels what it captured with our
// labeller. Each game is one group, so `star-rt train classifier` holds out
// whole games. Night mode appears by itself past 700 points; every sampled
// frame is also cut inverted with probability --invert, as the page's night
// mode is exactly `filter: invert(1)` (facts sheet section 5).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <opencv2/core.hpp>

#include "cli/command.h"
#include "core/image_io.h"
#include "core/paths.h"
#include "core/rng.h"
#include "executive/jump_model.h"
#include "run/collect.h"
#include "run/dino_basis.h"
#include "run/dino_canvas.h"
#include "run/dino_game.h"
#include "run/screen_runner.h"
#include "screen/dino_launcher.h"
#include "tools/dino_labels.h"
#include "tools/patch_dataset.h"
#include "tools/train_jumps.h"
#include "vision/classify.h"
#include "vision/frame_prep.h"

namespace {

struct Options {
  std::string game = "dino";
  std::string out = "out/patches/dino";
  std::string frames_dir;        // PNG canvas frames for the AIM basis ("" = none)
  std::string digits = "";       // where to save the learned digit templates ("" = data/models/dino/digits.txt)
  std::string jumps = "";        // where to save the fitted jump model ("" = data/models/dino/jump_model.json)
  std::string chromium = "chromium";
  double minutes = 3;
  int stride = 3;                // sample every Nth captured frame (every frame while a bird is in view)
  double sigma_px = 10;
  double invert = 0.3;
  int frames_every = 20;         // save one canvas PNG in this many sampled frames
  uint64_t seed = 1;
  uint32_t group_base = 0;       // group ids: base + game index (use distinct bases across runs)
  bool json = false;
  bool verbose = false;
  std::string label_png;
  std::string basis_from;  // learn the AIM basis from these captured frames only
  std::string basis_out;
};

using star::tools::DinoLabels;
using star::tools::DinoObject;

// --label PNG: prints what the labeller and the digit cells make of one captured canvas frame.
star::Status label_png(const Options& o) {
  using namespace star;
  auto img = read_png(o.label_png);
  if (!img) return img.status();
  const int s = img->width / 600;
  tools::DinoLabeller lab;
  tools::DinoLabels out;
  if (Status st = lab.label(img->view(), s, out); !st) return st;
  Json objs = Json::array();
  for (const auto& ob : out.objects)
    objs.push_back({{"class", ob.class_id}, {"x", ob.x}, {"y", ob.y}, {"w", ob.w}, {"h", ob.h}, {"area", ob.area}});
  std::string glyphs;
  for (int i = 0; i < run::DigitReader::kDigits; ++i) {
    auto g = run::DigitReader::glyph(img->view(), s, out.palette, i);
    int ink = 0;
    for (auto v : g) ink += v;
    glyphs += std::to_string(ink) + " ";
    if (o.verbose)
      for (int y = 0; y < run::DigitReader::kH; ++y) {
        for (int x = 0; x < run::DigitReader::kW; ++x) std::fputc(g[y * run::DigitReader::kW + x] ? '#' : '.', stderr);
        std::fputc('\n', stderr);
      }
  }
  Json j{{"usable", out.usable}, {"ground_row", out.ground_row}, {"background", out.palette.background},
         {"sprite", out.palette.sprite}, {"objects", objs}, {"glyph_ink", glyphs},
         {"game_over", run::dino_game_over_shown(img->view(), s, out.palette)}};
  cli::print_result(j, true);
  return Status::ok();
}

star::Status collect(const Options& o) {
  using namespace star;
  if (!o.label_png.empty()) return label_png(o);
  if (!o.basis_from.empty()) {
    run::FramesBasisDef bd;
    bd.frames_dir = o.basis_from;
    bd.out_path = o.basis_out.empty() ? default_data_dir() + "/models/dino/aim_basis.bin" : o.basis_out;
    bd.seed = o.seed;
    auto r = run::learn_basis_from_frames(bd);
    if (!r) return r.status();
    cli::print_result(*r, o.json);
    return Status::ok();
  }
  if (o.game != "dino") return Status::error("collect screen: game '" + o.game + "' (expected dino)");
  auto names = run::classifier_classes("dino");
  if (!names) return names.status();
  if (o.minutes <= 0 || o.minutes > 120) return Status::error("--minutes: " + std::to_string(o.minutes) + " (expected 0..120)");
  screen::DinoLaunchDef ld;
  ld.chromium = o.chromium;
  ld.die_with_parent = true;
  auto session = screen::launch_dino(ld);
  if (!session) return session.status();
  run::ScreenRunDef sd;
  sd.display = (*session)->display;
  sd.window = "id:" + screen::window_hex((*session)->window.id);
  auto runner = run::ScreenRunner::open(sd);
  if (!runner) return runner.status();
  auto canvas = run::start_dino_and_find_canvas(**runner);
  if (!canvas) return canvas.status();
  const int sc = canvas->scale;
  if (!o.frames_dir.empty()) std::filesystem::create_directories(o.frames_dir);

  tools::DinoRuleAgent agent(sc);
  run::DigitReader digits;
  run::DinoGameTracker tracker(sc, nullptr);
  vision::FramePrep prep;
  cv::Mat prepared, inverted;
  std::vector<run::LabelBox> boxes;
  vision::PatchSet set;
  set.patch_size = 30;
  const int k = static_cast<int>(names->size()), other = k - 1;
  std::vector<int> counts(k, 0);
  Rng rng(o.seed * 0x9E3779B97F4A7C15ull + 5);
  uint32_t game_index = 0;
  int64_t frame_no = 0, sampled = 0, saved_frames = 0, night_sampled = 0;
  std::vector<int> scores;
  double over_at = -1;
  // Logged jumps: height of the dino's bottom above its resting bottom, capture px.
  std::vector<executive::JumpSample> jumps;
  executive::JumpSample cur_jump;
  double jump_t0 = -1, rest_bottom = -1, jump_speed = 0;
  const double to_prep = 1024.0 / (600.0 * sc) * sc;  // canvas units -> prepared px (x); y uses the same ratio (4:1)

  auto cut = [&](const cv::Mat& img, cv::Point2f p, int label) {
    if (label < 0 || p.x < 0 || p.y < 0 || p.x >= img.cols || p.y >= img.rows) return;
    const size_t area = 900, at = set.pixels.size();
    set.pixels.resize(at + area);
    vision::cut_grey_patch(img, p, 30, set.pixels.data() + at);
    set.labels.push_back(static_cast<uint8_t>(label));
    set.groups.push_back(o.group_base + game_index);
    ++counts[label];
  };

  auto hook = [&](const Frame& f, const AgentDecision& d) -> bool {
    ++frame_no;
    const auto ev = tracker.update(f.image, f.time_s);
    if (o.verbose && frame_no % 30 == 0) {
      const auto& l = agent.labels();
      std::fprintf(stderr, "t %.1f running %d usable %d objects %zu dino %d bg %d sprite %d speed %.0f digits %d\n",
                   f.time_s, tracker.running(), l.usable, l.objects.size(), l.dino() != nullptr, l.palette.background,
                   l.palette.sprite, agent.speed_px_s(), digits.known());
      if (frame_no == 60) (void)write_png("/tmp/dino_debug.png", f.image);
    }
    if (ev == run::DinoGameTracker::Event::Over) {
      over_at = f.time_s;
      scores.push_back(digits.complete() ? digits.read(f.image, sc) : -1);
      if (o.verbose) {
        char name[64];
        std::snprintf(name, sizeof name, "/tmp/dino_over_%02u.png", game_index);
        (void)write_png(name, f.image);
      }
      ++game_index;
      jump_t0 = -1;
    }
    // Restart: Space, released >= 1200 ms after the crash (facts sheet section 6).
    if (!tracker.running()) {
      const double since = over_at < 0 ? 10 : f.time_s - over_at;
      if (since > 1.4 && frame_no % 30 == 0) {
        (void)(*runner)->keyboard().tap("space", 0.05);
        agent.reset();
      }
      return true;
    }
    if (!digits.complete()) digits.learn(f.image, sc);
    const DinoLabels& lab = agent.labels();
    if (!lab.usable) return true;
    const DinoObject* dino = lab.dino();
    // Jump logging for the jump model (only the first 60 frames after a press).
    for (int i = 0; i < d.n_events; ++i)
      if (d.events[i].key == Key::Jump && d.events[i].down && dino && rest_bottom > 0) {
        if (jump_t0 >= 0 && cur_jump.ty.size() > 10) jumps.push_back(cur_jump);
        cur_jump = executive::JumpSample{};
        cur_jump.press_s = d.events[i + 1 < d.n_events ? i + 1 : i].delay_s;
        cur_jump.speed_px_s = agent.speed_px_s() * sc;
        jump_t0 = f.time_s;
      }
    if (dino) {
      const double h = (rest_bottom - dino->bottom()) * sc;
      // Logged from the press until it lands again (the fit models the flight only).
      const bool landed = !cur_jump.ty.empty() && cur_jump.ty.back().second > 10 * sc && h <= 0;
      if (jump_t0 >= 0 && f.time_s - jump_t0 < 0.9 && !landed) {
        cur_jump.ty.push_back({f.time_s - jump_t0, std::max(0.0, h)});
      } else if (jump_t0 >= 0) {
        if (cur_jump.ty.size() > 10) jumps.push_back(cur_jump);
        jump_t0 = -1;
      }
      if (jump_t0 < 0 && !agent.labels().objects.empty()) rest_bottom = std::max<double>(rest_bottom, dino->bottom());
    }
    (void)jump_speed;
    bool bird = false;
    for (const auto& ob : lab.objects) bird |= ob.class_id == tools::kBirdClass;
    if (!bird && frame_no % o.stride != 0) return true;
    if (f.time_s - tracker.started_s() < 2.0) return true;  // the intro slide: the dino is not at x 50 yet
    ++sampled;
    if (lab.palette.night) ++night_sampled;
    if (!prep.prepare(f.image, prepared)) return true;
    const float fx = static_cast<float>(prepared.cols) / 600.0f, fy = static_cast<float>(prepared.rows) / 150.0f;
    boxes.clear();
    for (const auto& ob : lab.objects)
      if (ob.class_id != tools::kDinoOtherClass)
        boxes.push_back({ob.class_id, cv::Rect2f(ob.x * fx, ob.y * fy, ob.w * fx, ob.h * fy)});
    const bool inv = rng.chance(o.invert);
    if (inv) cv::subtract(cv::Scalar::all(255), prepared, inverted);
    const cv::Mat& img = inv ? inverted : prepared;
    auto label_at = [&](cv::Point2f p) { return run::label_point(boxes, p, other, 2.0f); };
    for (const auto& b : boxes) {
      const int n = b.class_id == tools::kBirdClass ? 10 : (b.class_id == tools::kCactusClass ? 5 : 3);
      for (int i = 0; i < n; ++i) {
        cv::Point2f p(static_cast<float>(b.box.x + b.box.width / 2 + o.sigma_px * rng.normal()),
                      static_cast<float>(b.box.y + b.box.height / 2 + o.sigma_px * rng.normal()));
        cut(img, p, label_at(p));
      }
    }
    // Other: on the other components (ground bumps, digits, moon, stars), along the ground, anywhere.
    for (const auto& ob : lab.objects)
      if (ob.class_id == tools::kDinoOtherClass && rng.chance(0.3)) {
        cv::Point2f p(ob.cx() * fx, (ob.y + ob.h / 2) * fy);
        cut(img, p, label_at(p));
      }
    for (int i = 0; i < 3; ++i) {
      cv::Point2f p(static_cast<float>(rng.uniform(0, prepared.cols)),
                    static_cast<float>(lab.ground_row * fy + 12 * rng.normal()));
      cut(img, p, label_at(p));
    }
    cv::Point2f p(static_cast<float>(rng.uniform(0, prepared.cols)), static_cast<float>(rng.uniform(0, prepared.rows)));
    cut(img, p, label_at(p));
    if (!o.frames_dir.empty() && sampled % o.frames_every == 0) {
      char name[64];
      std::snprintf(name, sizeof name, "/g%04u_%06lld.png", o.group_base + game_index, static_cast<long long>(frame_no));
      if (write_png(o.frames_dir + name, f.image)) ++saved_frames;
    }
    (void)to_prep;
    return true;
  };
  auto r = (*runner)->run(agent, o.minutes * 60.0, hook);
  if (!r) return r.status();
  if (set.size() == 0) return Status::error("collect screen: no patches (the game never ran?)");
  Json manifest;
  manifest["game"] = "dino";
  manifest["source"] = "chromium chrome://dino, captured " + std::to_string(canvas->width) + "x" +
                       std::to_string(canvas->height) + " (scale " + std::to_string(sc) + ")";
  manifest["labeller"] = "tools/dino_labels (connected components + rules)";
  manifest["games"] = game_index + 1;
  manifest["group_base"] = o.group_base;
  manifest["sampled_frames"] = sampled;
  manifest["night_sampled_frames"] = night_sampled;
  manifest["invert_probability"] = o.invert;
  Json cc;
  for (int c = 0; c < k; ++c) cc[(*names)[c]] = counts[c];
  manifest["class_counts"] = cc;
  if (Status s = tools::write_patch_dataset(o.out, set, k, manifest); !s) return s;

  Json j = manifest;
  j["out"] = o.out;
  j["scores"] = scores;
  j["run"] = run::to_json(*r);
  j["frames_saved"] = saved_frames;
  const std::string models = default_data_dir() + "/models/dino";
  std::filesystem::create_directories(models);
  const std::string dpath = o.digits.empty() ? models + "/digits.txt" : o.digits;
  if (digits.complete()) {
    if (Status s = digits.save(dpath); !s) return s;
    j["digits"] = dpath;
  } else {
    j["digits"] = "only " + std::to_string(digits.known()) + " of 10 learned (not saved)";
  }
  j["jumps_logged"] = jumps.size();
  if (o.verbose) (void)tools::write_jump_samples_csv(jumps, "/tmp/dino_jumps.csv");
  if (jumps.size() >= 8 && o.jumps != "none") {
    auto m = executive::fit_jump_model(jumps, 1.0 / 60, "dino");
    if (m) {
      const std::string jpath = o.jumps.empty() ? models + "/jump_model.json" : o.jumps;
      if (Status s = executive::save_jump_model(*m, jpath); !s) return s;
      j["jump_model"] = jpath;
      j["jump_model_rms_px"] = m->rms_px;
    } else {
      j["jump_model"] = m.status().message();
    }
  }
  cli::print_result(j, o.json);
  return Status::ok();
}

void reg(CLI::App& root, star::cli::Action& run) {
  auto opt = std::make_shared<Options>();
  auto* group = star::cli::group(root, "collect", "collect training data from our games");
  auto* cmd = group->add_subcommand("screen", "patches, frames and jumps captured from a real game window (dino)");
  cmd->add_option("--game", opt->game, "game (dino)")->default_val("dino");
  cmd->add_option("--out", opt->out, "patch directory (patches.bin + manifest.json)")->default_val(opt->out);
  cmd->add_option("--frames", opt->frames_dir, "also save canvas PNGs here (for star-rt train basis --frames)");
  cmd->add_option("--digits", opt->digits, "where to save the score digit templates (default data/models/dino/digits.txt)");
  cmd->add_option("--jump-model", opt->jumps, "where to save the jump model fitted to logged jumps ('none': do not)");
  cmd->add_option("--chromium", opt->chromium, "Chromium executable")->default_val("chromium");
  cmd->add_option("--minutes", opt->minutes, "wall-clock minutes to play and capture")->default_val(opt->minutes);
  cmd->add_option("--stride", opt->stride, "sample every Nth captured frame")->default_val(opt->stride)->check(CLI::Range(1, 1000));
  cmd->add_option("--invert", opt->invert, "probability of also cutting a frame inverted (night)")->default_val(opt->invert);
  cmd->add_option("--seed", opt->seed, "sampling seed")->default_val(1);
  cmd->add_option("--group-base", opt->group_base, "first group id (distinct per collection run)")->default_val(0);
  cmd->add_flag("--json", opt->json, "machine-readable output");
  cmd->add_option("--label", opt->label_png, "only label this captured canvas PNG and print the objects (JSON)");
  cmd->add_option("--basis-from", opt->basis_from, "only learn the dino AIM basis from these captured PNGs (see --frames)");
  cmd->add_option("--basis-out", opt->basis_out, "with --basis-from: the basis file (default data/models/dino/aim_basis.bin)");
  cmd->add_flag("--verbose", opt->verbose, "a status line every 30 frames on stderr");
  cmd->callback([&run, opt] { run = [opt] { return collect(*opt); }; });
}
STAR_REGISTER_COMMAND("collect_screen", reg);

}  // namespace
