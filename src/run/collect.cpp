#include "run/collect.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include <opencv2/imgproc.hpp>

#include "core/rng.h"
#include "executive/game_vision.h"
#include "games/game.h"
#include "vision/dense_cnn.h"
#include "run/oracle.h"
#include "run/unicorn_oracle.h"
#include "run/scripted.h"
#include "vision/feed_forward.h"

namespace star::run {

Result<std::vector<std::string>> classifier_classes(const std::string& game) {
  if (game == "rooftop") return std::vector<std::string>{"runner", "crate", "bomb", "other"};
  // Chromium's dino game (tools/dino_labels.h numbers its labels so).
  if (game == "dino") return std::vector<std::string>{"dino", "cactus", "bird", "other"};
  if (game == "unicorn") return std::vector<std::string>{"unicorn", "star", "fairy", "other"};
  return Status::error("classifier classes for game: " + game + " (expected rooftop, dino or unicorn)");
}

void prepared_label_boxes(const GroundTruth& t, const vision::FramePrep& prep, const ImageView& frame, int other_class,
                          std::vector<LabelBox>& out) {
  out.clear();
  auto map = [&](const Box& b) {
    cv::Point2f a = prep.to_prepared({static_cast<float>(b.x), static_cast<float>(b.y)}, frame);
    cv::Point2f c = prep.to_prepared({static_cast<float>(b.x + b.w), static_cast<float>(b.y + b.h)}, frame);
    return cv::Rect2f(a, c);
  };
  if (t.player_visible && t.player.w > 0 && t.player.h > 0) {
    out.push_back({0, map(t.player)});
    if (t.player_torso.w > 0) {
      const cv::Rect2f torso = map(t.player_torso);
      out.back().has_ref = true;
      out.back().ref = {torso.x + torso.width / 2, torso.y + torso.height / 2};
    }
  }
  for (const auto& o : t.objects)
    if (o.active && o.class_id >= 0 && o.class_id != other_class && o.box.w > 0 && o.box.h > 0)
      out.push_back({o.class_id, map(o.box)});
}

int label_point(const std::vector<LabelBox>& boxes, cv::Point2f p, int other_class, float margin,
                float player_core) {
  int best = other_class;
  float best_area = 0;
  for (const auto& b : boxes) {
    const cv::Rect2f& r = b.box;
    const bool inside = p.x >= r.x && p.x < r.x + r.width && p.y >= r.y && p.y < r.y + r.height;
    // Distance to the nearest edge, inside or out, for points near the box.
    const float dx = std::min(std::abs(p.x - r.x), std::abs(p.x - (r.x + r.width)));
    const float dy = std::min(std::abs(p.y - r.y), std::abs(p.y - (r.y + r.height)));
    const bool near_x_edge = dx < margin && p.y > r.y - margin && p.y < r.y + r.height + margin;
    const bool near_y_edge = dy < margin && p.x > r.x - margin && p.x < r.x + r.width + margin;
    if (near_x_edge || near_y_edge) return -1;
    if (b.class_id == 0 && player_core > 0 && p.x > r.x - margin && p.x < r.x + r.width + margin &&
        p.y > r.y - margin && p.y < r.y + r.height + margin) {
      const float cx = r.x + r.width / 2, cy = r.y + r.height / 2;
      if (std::hypot(p.x - cx, p.y - cy) > player_core * r.height) return -1;
    }
    if (inside && (best == other_class || r.area() < best_area)) {
      best = b.class_id;
      best_area = r.area();
    }
  }
  return best;
}

std::unique_ptr<TruthPlayer> make_truth_player(const std::string& game, bool oracle) {
  if (oracle && game == "rooftop") return std::make_unique<RooftopOracle>();
  if (oracle && game == "unicorn") return std::make_unique<UnicornOracle>();
  return std::make_unique<ScriptedJumper>();
}

namespace {

// Phases of play seen in a frame, from the truth (for the manifest: "all phases").
void count_phases(const GroundTruth& t, Json& phases) {
  bool hall = false, bomb = false, crane = false, collapse = false;
  for (const auto& s : t.surfaces) {
    hall |= s.kind == "hallway";
    crane |= s.kind == "crane";
    collapse |= s.kind == "collapse";
  }
  for (const auto& o : t.objects) bomb |= o.kind == "bomb";
  auto inc = [&](const char* k, bool on) {
    if (on) phases[k] = phases.value(k, 0) + 1;
  };
  inc("hallway", hall);
  inc("bomb", bomb);
  inc("crane", crane);
  inc("collapse", collapse);
  inc("shake", std::abs(t.shake_y) > 0.5);
  inc("frames", true);
}

}  // namespace

Result<CollectReport> collect_patches(const CollectOptions& o) {
  auto names = classifier_classes(o.game);
  if (!names) return names.status();
  if (o.seed_last < o.seed_first)
    return Status::error("--seeds: " + std::to_string(o.seed_first) + "-" + std::to_string(o.seed_last) +
                         " (expected A-B with A <= B)");
  if (o.per_class < 1 || o.other < 1) return Status::error("--per-class and --other must be >= 1");
  auto game_r = make_game(o.game);
  if (!game_r) return game_r.status();
  Game& game = *game_r.value();
  const int k = static_cast<int>(names->size()), other = k - 1, p = 30;
  // rooftop's bombs appear in few games and few frames: only they get the larger cap and denser sampling.
  const int bomb_class = o.game == "rooftop" ? 2 : -1;
  const int games = static_cast<int>(o.seed_last - o.seed_first + 1);
  // Per-game caps spread every class over many seeds; bombs appear in few games
  // and few frames, so theirs is larger.
  std::vector<int> want(k, o.per_class), cap(k);
  want[other] = o.other;
  for (int c = 0; c < k; ++c) cap[c] = static_cast<int>(std::ceil(want[c] * (c == bomb_class ? 4.0 : 1.3) / games));

  // The agent's own sampling (AIM maxima + normal clouds) when the basis loads.
  std::unique_ptr<vision::FeedForwardPass> pass;
  const std::string basis_path = o.basis_path.empty() ? vision::default_basis_path(o.game) : o.basis_path;
  // The agent's frame geometry for this game (unicorn: 512x512, executive/game_vision.h).
  const vision::FeedForwardParams vparams = executive::game_vision_params(o.game);
  std::unique_ptr<vision::PatchClassifier> miner;
  if (!o.hard_negative_model.empty()) {
    auto m = vision::load_dense_patch_classifier(o.hard_negative_model);
    if (!m) return m.status();
    if ((*m)->class_names() != names.value())
      return Status::error("--hard-negatives: " + o.hard_negative_model + " (expected a classifier of " + o.game +
                           "'s classes)");
    miner = std::move(m.value());
  }
  if (auto basis = vision::load_aim_basis(basis_path); basis.is_ok())
    pass = std::make_unique<vision::FeedForwardPass>(vparams, std::move(basis.value()), miner.get());
  else if (miner)
    return Status::error("--hard-negatives: needs the AIM basis " + basis_path + " (" + basis.message() + ")");

  CollectReport rep;
  rep.class_names = names.value();
  rep.class_counts.assign(k, 0);
  rep.patches.patch_size = p;
  RgbImage frame(game.frame_width(), game.frame_height());
  vision::FramePrep prep(vparams.prep);
  vision::Foveator fov;
  vision::VisionOutput vout;
  cv::Mat prepared, own_foveated, grey, gx, gy, mag;
  std::vector<cv::Point> edge_pts;
  std::vector<LabelBox> boxes;
  const size_t area = static_cast<size_t>(p) * p;
  GroundTruth truth;
  Json phases = Json::object();
  int64_t frames_sampled = 0, ticks_played = 0;
  double distance_sum = 0;
  std::string player_name;

  for (uint32_t seed = o.seed_first; seed <= o.seed_last; ++seed) {
    game.reset(seed);
    auto player = make_truth_player(o.game, o.oracle);
    player->reset();
    player_name = std::string(player->name());
    Rng rng(0xC011EC7ull ^ (static_cast<uint64_t>(seed) << 20));
    std::vector<int64_t> seen(k, 0);
    std::vector<std::vector<uint8_t>> kept(k);
    const int64_t max_ticks = static_cast<int64_t>(o.max_game_seconds / game.tick_seconds());
    while (!game.over() && game.ticks() < max_ticks) {
      game.truth(truth);
      game.step(player->act(truth, game.ticks() * game.tick_seconds()));
      if (game.over()) break;
      bool bomb_on = std::any_of(truth.objects.begin(), truth.objects.end(),
                                 [&](const TruthObject& t) { return t.class_id == bomb_class && t.active; });
      if (game.ticks() % (bomb_on ? std::max(1, o.frame_stride / 3) : o.frame_stride) != 0) continue;
      game.truth(truth);
      game.render(frame.view());
      if (Status s = prep.prepare(frame.view(), prepared); !s) return s;
      // Gaze: half the time where the START rule looks (w/3, h/2) give or take, else anywhere.
      cv::Point2f gaze = rng.chance(0.5)
                             ? cv::Point2f(static_cast<float>(prepared.cols / 3.0 + 60 * rng.normal()),
                                           static_cast<float>(prepared.rows / 2.0 + 30 * rng.normal()))
                             : cv::Point2f(static_cast<float>(rng.uniform(0, prepared.cols)),
                                           static_cast<float>(rng.uniform(0, prepared.rows)));
      const cv::Mat* foveated = &own_foveated;
      if (pass) {
        pass->run_prepared(prepared, gaze, cv::Mat(), vout);
        foveated = &pass->foveated();
      } else {
        fov.foveate(prepared, gaze, own_foveated);
      }
      prepared_label_boxes(truth, prep, frame.view(), other, boxes);
      count_phases(truth, phases);
      ++frames_sampled;

      // Reservoir sampling per class: each game keeps a uniform sample of all its
      // candidates, so patches come from every part of the game (all speeds and phases).
      auto take = [&](cv::Point2f pt) {
        if (pt.x < 0 || pt.y < 0 || pt.x >= prepared.cols || pt.y >= prepared.rows) return;
        int label = label_point(boxes, pt, other, o.margin_px, o.player_core);
        if (label < 0) return;
        const int64_t n = ++seen[label];
        int64_t slot = n <= cap[label] ? n - 1 : static_cast<int64_t>(rng.next_u64() % static_cast<uint64_t>(n));
        if (slot >= cap[label]) return;
        if (slot == static_cast<int64_t>(kept[label].size() / area)) kept[label].resize((slot + 1) * area);
        vision::cut_grey_patch(o.foveated ? *foveated : prepared, pt, p, kept[label].data() + slot * area);
      };
      auto around = [&](cv::Point2f c, double sigma, int n) {
        for (int i = 0; i < n; ++i)
          take({static_cast<float>(c.x + sigma * rng.normal()), static_cast<float>(c.y + sigma * rng.normal())});
      };
      // Object clouds: as the agent samples around a maximum on the object.
      for (const auto& b : boxes)
        around({b.box.x + b.box.width / 2, b.box.y + b.box.height / 2}, o.sigma_px, b.class_id == bomb_class ? 10 : 4);
      if (miner)
        for (const auto& d : vout.detections)
          if (const int truth_label = label_point(boxes, {d.x, d.y}, other, 0, o.player_core);
              truth_label != d.class_id && truth_label == other)
            around({d.x, d.y}, o.sigma_px, o.hard_negative_points);
      if (pass) {
        // Exactly the agent's sampled points (most of them "other": doves, shards, props, edges).
        for (int i = 0; i < o.maxima_points && !vout.samples.empty(); ++i) {
          const auto& sp = vout.samples[rng.next_u64() % vout.samples.size()];
          take({sp.x, sp.y});
        }
      } else {
        // Strong edges stand in for saliency maxima (flat sky or wall is never salient).
        cv::cvtColor(*foveated, grey, cv::COLOR_RGB2GRAY);
        cv::Sobel(grey, gx, CV_16S, 1, 0);
        cv::Sobel(grey, gy, CV_16S, 0, 1);
        cv::Mat sum = cv::abs(gx) + cv::abs(gy);
        cv::compare(sum, 60, mag, cv::CMP_GT);
        cv::findNonZero(mag, edge_pts);
        for (int i = 0; i < 3 && !edge_pts.empty(); ++i) {
          cv::Point e = edge_pts[rng.next_u64() % edge_pts.size()];
          around(cv::Point2f(e), o.sigma_px / 2, 3);
        }
      }
      take({static_cast<float>(rng.uniform(0, prepared.cols)), static_cast<float>(rng.uniform(0, prepared.rows))});
    }
    for (int c = 0; c < k; ++c) {
      const size_t m = kept[c].size() / area;
      rep.patches.pixels.insert(rep.patches.pixels.end(), kept[c].begin(), kept[c].end());
      rep.patches.labels.insert(rep.patches.labels.end(), m, static_cast<uint8_t>(c));
      rep.patches.groups.insert(rep.patches.groups.end(), m, seed);
      rep.class_counts[c] += static_cast<int>(m);
    }
    ticks_played += game.ticks();
    distance_sum += game.score();
    if (o.progress) o.progress(static_cast<int>(seed - o.seed_first + 1), games, rep.class_counts);
  }
  rep.stats["games"] = games;
  rep.stats["seeds"] = std::to_string(o.seed_first) + "-" + std::to_string(o.seed_last);
  rep.stats["player"] = player_name;
  rep.stats["sampling"] = pass ? "aim maxima (" + basis_path + ") + object clouds" : "edges + object clouds (no AIM basis)";
  rep.stats["frames_sampled"] = frames_sampled;
  rep.stats["ticks_played"] = ticks_played;
  rep.stats["mean_score"] = distance_sum / games;
  rep.stats["phase_frames"] = phases;
  Json counts;
  for (int c = 0; c < k; ++c) counts[rep.class_names[c]] = rep.class_counts[c];
  rep.stats["class_counts"] = counts;
  rep.stats["sigma_px"] = o.sigma_px;
  rep.stats["margin_px"] = o.margin_px;
  rep.stats["player_core"] = o.player_core;
  if (miner) rep.stats["hard_negatives_from"] = o.hard_negative_model;
  return rep;
}

}  // namespace star::run
