// `star-rt perceive --attention agent`: the agent's own perception. The
// oracle plays (so the game reaches every phase) and the STAR-RT agent is
// handed every frame and runs its whole step (program, priming, attention,
// fixation control, VH pass), its keys going nowhere; or (--player agent) the
// agent plays its own game at one tick's latency. Every frame_stride-th frame
// its detections are scored by the paper's criteria (perceive.h), and its
// scroll-speed estimate (the external functions' displacement vote) is
// compared with the true scroll speed; with the agent playing also on the
// 100 frames before each of its jump presses (the paper's speed measure).
#include <algorithm>
#include <cmath>
#include <deque>
#include <fstream>
#include <initializer_list>
#include <limits>

#include "agent/star_rt.h"
#include "core/stats.h"
#include "executive/game_vision.h"
#include "games/game.h"
#include "run/agent_runner.h"
#include "run/collect.h"
#include "run/perceive.h"

namespace star::run {

namespace {
// The player-class detections of a frame, [x, y, votes, confidence] each (events only).
Json player_dets(const std::vector<vision::Detection>& dets) {
  Json a = Json::array();
  for (const auto& d : dets)
    if (d.class_id == 0) a.push_back(Json::array({d.x, d.y, d.votes, d.confidence}));
  return a;
}

// The program's platforms against the truth's, prepared px (games whose
// surfaces are straight roofs, rooftop): the end of the roof under the
// runner, and the next roof's start and top, on frames where the truth
// shows each inside the frame. A platform the agent has not found counts
// as a miss.
struct PlatformTally {
  std::vector<double> end_err, next_x_err, next_y_err;
  int end_frames = 0, next_frames = 0;
};
void tally_platforms(const GroundTruth& t, const memory::SceneEstimate& sc, const vision::FramePrep& prep,
                     const ImageView& frame, cv::Size psize, PlatformTally& out, Json* event) {
  const double rx = t.player_hitbox.x + 0.5 * t.player_hitbox.w;
  const TruthSurface* cur = nullptr;
  const TruthSurface* next = nullptr;
  auto walkable = [](const TruthSurface& s) { return s.top.size() >= 2 && s.kind != "ceiling"; };
  for (const auto& s : t.surfaces)
    if (walkable(s) && s.top.front().first <= rx && rx <= s.top.back().first) cur = &s;
  if (!cur) return;
  for (const auto& s : t.surfaces)
    if (walkable(s) && s.top.front().first > cur->top.back().first &&
        (!next || s.top.front().first < next->top.front().first))
      next = &s;
  auto prepared = [&](std::pair<double, double> p) {
    return prep.to_prepared({static_cast<float>(p.first), static_cast<float>(p.second)}, frame);
  };
  const cv::Point2f end = prepared(cur->top.back());
  if (end.x < psize.width) {
    ++out.end_frames;
    if (sc.current.found && !sc.current.extends_past_right) out.end_err.push_back(sc.current.edge.x2 - end.x);
    if (event) (*event)["end"] = Json::array({end.x, sc.current.found ? sc.current.edge.x2 : -1.0f});
  }
  if (!next) return;
  const cv::Point2f start = prepared(next->top.front());
  if (start.x < psize.width) {
    ++out.next_frames;
    if (sc.next.found) {
      out.next_x_err.push_back(sc.next.edge.x1 - start.x);
      out.next_y_err.push_back(sc.next.edge.y1 - start.y);
    }
    if (event)
      (*event)["next"] = Json::array({start.x, start.y, sc.next.found ? sc.next.edge.x1 : -1.0f,
                                      sc.next.found ? sc.next.edge.y1 : -1.0f});
  }
}

// Whether a platform's end (either end of a walkable top) lies in the frame:
// where the paper's ground truth for the speed can be had at all. It overlaid
// consecutive frames and measured the displacement, which shows nothing while
// "the platform spans the whole screen" or "no platforms are visible", and
// it took that into account in its evaluation.
bool platform_end_in_view(const GroundTruth& t, int w, int h) {
  auto inside = [&](std::pair<double, double> p) { return p.first >= 0 && p.first < w && p.second >= 0 && p.second < h; };
  for (const auto& s : t.surfaces)
    if (s.kind != "ceiling" && !s.top.empty() && (inside(s.top.front()) || inside(s.top.back()))) return true;
  return false;
}

// A signed error's median, the |error|'s median and 95th percentile, and the
// share of `total` frames within +-each tolerance ("within_<tol>"; frames
// with no value in `err` count as outside).
Json error_report(const std::vector<double>& err, int total, std::initializer_list<int> tols) {
  std::vector<double> a(err.size());
  std::transform(err.begin(), err.end(), a.begin(), [](double e) { return std::fabs(e); });
  Json j;
  j["error_median"] = median_of(err);
  j["abs_error_median"] = median_of(a);
  j["abs_error_p95"] = percentile_of(a, 0.95);
  for (int tol : tols)
    j["within_" + std::to_string(tol)] =
        static_cast<double>(std::count_if(a.begin(), a.end(), [&](double e) { return e <= tol; })) / std::max(1, total);
  return j;
}
}  // namespace

Result<Json> perceive_with_agent(const PerceiveOptions& o) {
  auto names = classifier_classes(o.game);
  if (!names) return names.status();
  if (o.frames < 1) return Status::error("--frames: " + std::to_string(o.frames) + " (expected >= 1)");
  if (o.frame_stride < 1) return Status::error("--stride: " + std::to_string(o.frame_stride) + " (expected >= 1)");
  auto game_r = make_game(o.game);
  if (!game_r) return game_r.status();
  Game& game = *game_r.value();
  agent::StarRtConfig c;
  c.game = o.game;
  c.classifier_path = o.classifier_path;
  c.verifier_path = o.verifier_path;
  c.basis_path = o.basis_path;
  auto made = agent::make_star_rt(c);
  if (!made) return made.status();
  agent::StarRt& star = *made.value();
  const int k = static_cast<int>(names->size()), other = k - 1;
  const vision::FramePrep prep(star.config().vision.prep);
  const cv::Size psize = star.config().vision.prep.output;
  RgbImage frame(game.frame_width(), game.frame_height());
  GroundTruth truth;
  std::vector<LabelBox> boxes, hidden_boxes;
  PerceiveCounts counts(k), hidden(k);
  // The agent's tracked player (the notepad's), in visible and hidden frames.
  struct PlayerTally {
    int present = 0, found = 0, carried = 0, carried_found = 0;  // carried: no detection taken this frame
  } tracked_visible, tracked_hidden;
  std::vector<vision::Detection> tracked_dets;
  std::ofstream events;
  if (!o.events_path.empty()) {
    events.open(o.events_path);
    if (!events) return Status::error("--events: " + o.events_path + " (expected a writable file)");
  }
  std::vector<double> pass_ms, speed_err, agent_speed_err;
  PlatformTally platforms;
  // Player "agent": the scene speed's error on the kBeforeJump frames before
  // each of its jump presses (the paper's measure for both games).
  constexpr int kBeforeJump = 100;
  std::vector<double> before_jump_err;
  // The same frames where the displacement can be measured: a platform's end
  // in view in the frame and in the one before (platform_end_in_view).
  std::vector<double> before_jump_measurable_err;
  int before_jump_measurable = 0;
  int jumps_scored = 0;
  GroundTruth jump_truth;
  // The speed estimates are in prepared px/s, the truth in frame px/s: prepared px per frame px.
  const double sx = (prep.to_prepared({100, 0}, frame.view()).x - prep.to_prepared({0, 0}, frame.view()).x) / 100.0;
  int done = 0;
  uint32_t seed = o.seed_base;
  // Scores the frame the agent has just stepped on (game at that frame's tick).
  auto score_now = [&](const Game& game) {
    game.truth(truth);
    prepared_label_boxes(truth, prep, frame.view(), other, boxes);
    score_frame(boxes, star.vision_output().detections, psize, other, counts);
    // Frames where an explosion hides the (living) player have no player box
    // above; scored here on their own, as if it could be seen.
    const bool hidden_now = !truth.player_visible && truth.player_state != "dead";
    if (hidden_now) {
      truth.player_visible = true;
      prepared_label_boxes(truth, prep, frame.view(), other, hidden_boxes);
      hidden_boxes.resize(std::min<size_t>(hidden_boxes.size(), 1));  // the player comes first
      score_frame(hidden_boxes, star.vision_output().detections, psize, other, hidden);
    }
    // The agent's own player: the notepad's position (the detection it took,
    // or where its tracking carries the player through frames without one),
    // scored as one detection by the same criteria, visible or hidden.
    const std::vector<LabelBox>& player_truth = hidden_now ? hidden_boxes : boxes;
    const auto& scene = star.executive_memory().notepad.scene;
    tracked_dets.clear();
    if (scene.runner_known) {
      vision::Detection d;
      d.class_id = 0;
      d.x = scene.runner_x;
      d.y = scene.runner_y;
      tracked_dets.push_back(d);
    }
    if (!player_truth.empty() && player_truth[0].class_id == 0) {
      const LabelBox& pt = player_truth[0];
      if (mostly_inside(pt.box, psize)) {
        const bool found = !tracked_dets.empty() && detection_matches(pt, tracked_dets[0]);
        PlayerTally& tally = hidden_now ? tracked_hidden : tracked_visible;
        ++tally.present;
        tally.found += found;
        if (scene.runner_known && !scene.runner_detected) {
          ++tally.carried;
          tally.carried_found += found;
        }
        if (events.is_open()) {
          const cv::Point2f c = pt.centre();
          events << Json{{"event", "player"}, {"seed", seed}, {"tick", game.ticks()}, {"hidden", hidden_now},
                         {"state", truth.player_state}, {"x", c.x}, {"y", c.y}, {"h", pt.box.height},
                         {"known", scene.runner_known}, {"detected", scene.runner_detected},
                         {"tx", scene.runner_x}, {"ty", scene.runner_y}, {"since", scene.frames_since_runner},
                         {"found", found}, {"dets", player_dets(star.vision_output().detections)}}
                        .dump()
                 << "\n";
        }
      }
    }
    if (events.is_open())
      for (Json& e : describe_events(boxes, star.vision_output(), psize, names.value())) {
        e["seed"] = seed;
        e["tick"] = game.ticks();
        events << e.dump() << "\n";
      }
    if (o.game == "rooftop") {
      Json pe{{"event", "platform"}, {"seed", seed}, {"tick", game.ticks()}};
      tally_platforms(truth, scene, prep, frame.view(), psize, platforms, events.is_open() ? &pe : nullptr);
      if (events.is_open() && pe.size() > 3) events << pe.dump() << "\n";
    }
    pass_ms.push_back(star.vision_output().timings.total);
    // Both leftward (sx above converts the estimate to frame px/s).
    const auto& speed = star.executive_memory().external;
    if (speed.speed_valid() && sx > 0) speed_err.push_back(speed.speed_px_s() / sx - truth.scroll_speed);
    if (scene.speed_valid && sx > 0) agent_speed_err.push_back(scene.speed_px_s / sx - truth.scroll_speed);
    if (events.is_open())
      events << Json{{"event", "speed"}, {"seed", seed}, {"tick", game.ticks()}, {"truth", truth.scroll_speed},
                     {"run_truth", truth.run_speed},
                     {"estimate", speed.speed_valid() && sx > 0 ? speed.speed_px_s() / sx : -1.0},
                     {"agent", scene.speed_valid && sx > 0 ? scene.speed_px_s / sx : -1.0},
                     {"player_state", truth.player_state}}
                    .dump()
             << "\n";
    ++done;
    if (o.progress && (done % 50 == 0 || done == o.frames)) o.progress(done, o.frames);
  };
  while (done < o.frames) {
    const int64_t max_ticks = static_cast<int64_t>(o.max_game_seconds / game.tick_seconds());
    if (o.player == "agent") {
      // The agent plays (its keys land one tick later, fixed latency), as
      // in a recorded game of its own: what it knows of its own presses
      // (a dash's push) then holds.
      AgentRunOptions ro;
      ro.seed = seed;
      ro.timing = Timing::Fixed;
      ro.fixed_latency_s = game.tick_seconds();
      const int64_t left = static_cast<int64_t>(o.frames - done) * o.frame_stride;
      ro.max_seconds = std::min<int64_t>(max_ticks, left) * game.tick_seconds();
      // The scene speed's error on the last frames (NaN: no estimate), and
      // whether the truth could be measured from the frames there.
      std::deque<std::pair<double, bool>> window;
      bool end_seen_before = false;
      ro.on_frame = [&](const Game& g, const Frame&, const AgentDecision& d) {
        if (done >= o.frames) return;
        // The paper's speed measure: the frames before each jump press.
        g.truth(jump_truth);
        const auto& scene = star.executive_memory().notepad.scene;
        bool pressed = false;
        for (int i = 0; i < d.n_events; ++i) pressed |= d.events[i].key == Key::Jump && d.events[i].down;
        if (pressed && static_cast<int>(window.size()) == kBeforeJump) {
          ++jumps_scored;
          for (const auto& [e, measurable] : window) {
            if (!std::isnan(e)) before_jump_err.push_back(e);
            if (!measurable) continue;
            ++before_jump_measurable;
            if (!std::isnan(e)) before_jump_measurable_err.push_back(e);
          }
        }
        const bool end_seen = platform_end_in_view(jump_truth, g.frame_width(), g.frame_height());
        window.emplace_back(scene.speed_valid && sx > 0 && jump_truth.player_state != "dead"
                                ? scene.speed_px_s / sx - jump_truth.scroll_speed
                                : std::numeric_limits<double>::quiet_NaN(),
                            end_seen && end_seen_before);
        end_seen_before = end_seen;
        if (static_cast<int>(window.size()) > kBeforeJump) window.pop_front();
        if (g.ticks() % o.frame_stride == 0) score_now(g);
      };
      (void)run_agent_episode(game, star, ro);
    } else {
      game.reset(seed);
      star.reset();
      auto player = make_truth_player(o.game, true);
      player->reset();
      while (!game.over() && game.ticks() < max_ticks && done < o.frames) {
        game.truth(truth);
        game.step(player->act(truth, game.ticks() * game.tick_seconds()));
        if (game.over()) break;
        game.render(frame.view());
        const Frame f{frame.view(), game.ticks() * game.tick_seconds(), game.ticks()};
        (void)star.step(f);
        if (game.ticks() % o.frame_stride == 0) score_now(game);
      }
    }
    ++seed;
  }
  Json j = perceive_report(counts, names.value());
  // The player's rate above counts only the frames it can be seen in; the
  // paper's 95% for the unicorn counts every frame, its misses "mostly" those
  // where "the unicorn ... disappears behind the explosion".
  const std::string& player = names.value()[0];
  j[player + "_hidden_frames"] = hidden.present[0];
  j[player + "_hidden_found"] = hidden.found[0];
  j[player + "_rate_with_hidden"] =
      counts.present[0] + hidden.present[0] > 0
          ? static_cast<double>(counts.found[0] + hidden.found[0]) / (counts.present[0] + hidden.present[0])
          : 0.0;
  // The same for the agent's tracked player (what its program plays with).
  const auto rate = [](int f, int p) { return p > 0 ? static_cast<double>(f) / p : 0.0; };
  Json tr;
  tr["rate"] = rate(tracked_visible.found, tracked_visible.present);
  tr["rate_hidden"] = rate(tracked_hidden.found, tracked_hidden.present);
  tr["rate_with_hidden"] = rate(tracked_visible.found + tracked_hidden.found,
                                tracked_visible.present + tracked_hidden.present);
  tr["frames"] = tracked_visible.present + tracked_hidden.present;
  tr["hidden_frames"] = tracked_hidden.present;
  tr["carried_frames"] = tracked_visible.carried + tracked_hidden.carried;
  tr["carried_found"] = tracked_visible.carried_found + tracked_hidden.carried_found;
  j[player + "_tracked"] = tr;
  j["game"] = o.game;
  j["attention"] = o.attention;
  j["player"] = o.player;
  j["frames"] = done;
  j["seeds"] = std::to_string(o.seed_base) + "-" + std::to_string(seed - 1);
  j["classifier"] = star.config().classifier_path;
  j["verifier"] = star.config().verifier_path.empty() ? "none" : star.config().verifier_path;
  j["pass_ms_median"] = median_of(pass_ms);
  j["pass_ms_p99"] = percentile_of(pass_ms, 0.99);
  // Scroll speed, frame px/s: the signed error's median, the |error|'s median
  // and 95th percentile, and the share of scored frames within +-20 and +-50
  // (frames before the estimate is valid count as misses).
  // speed_px_s: the external functions' estimator (ExternalState); speed_agent_px_s:
  // the notepad's scene speed, what the program plays with (unicorn: the
  // estimator's running speed plus the camera's pull on the tracked unicorn).
  auto speed_report = [&](const std::vector<double>& err, int total) {
    Json sp = error_report(err, total, {20, 50});
    sp["frames_valid"] = static_cast<int>(err.size());
    return sp;
  };
  j["speed_px_s"] = speed_report(speed_err, done);
  j["speed_agent_px_s"] = speed_report(agent_speed_err, done);
  if (o.game == "rooftop") {
    // The program's roofs against the truth's (prepared px; within 8 px).
    auto roof_report = [](const std::vector<double>& err, int frames) {
      Json r = error_report(err, frames, {8});
      r["frames"] = frames;
      r["found"] = static_cast<int>(err.size());
      return r;
    };
    Json pj;
    pj["roof_end_x"] = roof_report(platforms.end_err, platforms.end_frames);
    pj["next_roof_x"] = roof_report(platforms.next_x_err, platforms.next_frames);
    pj["next_roof_y"] = roof_report(platforms.next_y_err, platforms.next_frames);
    j["platforms_px"] = pj;
  }
  if (o.player == "agent") {
    // Frames without an estimate (or dead) count as misses here too.
    Json bj = speed_report(before_jump_err, jumps_scored * kBeforeJump);
    bj["jumps"] = jumps_scored;
    bj["frames_each"] = kBeforeJump;
    j["speed_agent_before_jumps_px_s"] = bj;
    // Only those where a platform's end is in view in the frame and the one
    // before: the frames the paper's ground truth covers.
    Json bm = speed_report(before_jump_measurable_err, before_jump_measurable);
    bm["frames"] = before_jump_measurable;
    bm["share_of_before_jump_frames"] =
        jumps_scored > 0 ? static_cast<double>(before_jump_measurable) / (jumps_scored * kBeforeJump) : 0.0;
    j["speed_agent_before_jumps_measurable_px_s"] = bm;
  }
  return j;
}

}  // namespace star::run
