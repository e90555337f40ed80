#include "run/agent_runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <thread>

#include "core/image.h"
#include "core/stats.h"

namespace star::run {

namespace {

struct PendingEvent {
  int64_t tick;  // applied before this tick is stepped
  KeyEvent event;
};

// Holds the key state and the key events still to come, and measures presses.
class KeyTimeline {
 public:
  void schedule(int64_t tick, const KeyEvent& e) { pending_.push_back({tick, e}); }
  // Applies every event due at or before `tick`; returns the keys held during it.
  KeySet at(int64_t tick, double tick_s, std::vector<double>& press_ms) {
    // Stable order: by tick, then by scheduling order.
    for (size_t i = 0; i < pending_.size();) {
      if (pending_[i].tick <= tick) {
        const KeyEvent& e = pending_[i].event;
        bool was = held_.has(e.key);
        held_.set(e.key, e.down);
        if (e.key == Key::Jump) {
          if (!was && e.down) jump_down_tick_ = tick;
          if (was && !e.down) press_ms.push_back((tick - jump_down_tick_) * tick_s * 1000.0);
        }
        pending_.erase(pending_.begin() + static_cast<long>(i));
      } else {
        ++i;
      }
    }
    return held_;
  }

 private:
  std::vector<PendingEvent> pending_;
  KeySet held_;
  int64_t jump_down_tick_ = 0;
};

}  // namespace

AgentRunResult run_agent_episode(Game& game, FrameAgent& agent, const AgentRunOptions& opt) {
  AgentRunResult out;
  EpisodeResult& ep = out.episode;
  ep.seed = opt.seed;
  game.reset(opt.seed);
  agent.reset();
  const double tick_s = game.tick_seconds();
  const int64_t max_ticks = static_cast<int64_t>(std::ceil(opt.max_seconds / tick_s));
  RgbImage pixels(game.frame_width(), game.frame_height());
  KeyTimeline keys;
  std::vector<double> agent_ms;
  std::map<std::string, std::vector<double>> stage_ms;
  SteadyClock steady;
  const Clock& wall = opt.clock ? *opt.clock : steady;
  const double t0 = wall.now_s();

  // Steps the game until it has done `target` ticks (or is over).
  auto advance_to = [&](int64_t target) {
    while (game.ticks() < target && !game.over() && game.ticks() < max_ticks) {
      KeySet held = keys.at(game.ticks(), tick_s, ep.press_ms);
      game.step(held);
    }
  };

  while (!game.over() && game.ticks() < max_ticks) {
    const int64_t obs_tick = game.ticks();
    game.render(pixels.view());
    Frame frame{pixels.view(), obs_tick * tick_s, obs_tick};
    auto a = std::chrono::steady_clock::now();
    AgentDecision d = agent.step(frame);
    auto b = std::chrono::steady_clock::now();
    double cost_s = std::chrono::duration<double>(b - a).count();
    agent_ms.push_back(cost_s * 1000.0);
    const Json timings = agent.last_timings();  // keep the object alive while iterating
    for (auto& [k, v] : timings.items())
      if (v.is_number()) stage_ms[k].push_back(v.get<double>());
    ++out.agent_steps;
    if (opt.on_frame) opt.on_frame(game, frame, d);

    int64_t land_tick;
    if (opt.timing == Timing::Realtime) {
      // Keys land now on the wall clock; the game catches up to it.
      double now = wall.now_s() - t0;
      land_tick = std::max<int64_t>(obs_tick + 1, static_cast<int64_t>(std::ceil(now / tick_s)));
    } else {
      double charge = opt.timing == Timing::Fixed ? opt.fixed_latency_s : cost_s;
      // Rounded up to the next tick, and at least one tick: the agent never
      // sees the same frame twice.
      land_tick = std::max<int64_t>(obs_tick + 1,
                                    static_cast<int64_t>(std::ceil((obs_tick * tick_s + charge) / tick_s - 1e-9)));
    }
    for (int i = 0; i < d.n_events; ++i) {
      const KeyEvent& e = d.events[i];
      int64_t dt_ticks = static_cast<int64_t>(std::llround(e.delay_s / tick_s));
      keys.schedule(land_tick + dt_ticks, e);
    }
    if (opt.timing == Timing::Realtime) {
      // Wait for the wall clock to reach the landing tick, then catch the game up.
      double due = land_tick * tick_s;
      double now = wall.now_s() - t0;
      if (due > now) std::this_thread::sleep_for(std::chrono::duration<double>(due - now));
    }
    advance_to(land_tick);
  }
  ep.frames = game.ticks();
  ep.game_seconds = game.ticks() * tick_s;
  ep.score = game.score();
  ep.distance_m = game.score();
  ep.cause = game.cause();
  ep.truncated = !game.over();
  out.agent_ms_median = median_of(agent_ms);
  out.agent_ms_p99 = percentile_of(agent_ms, 0.99);
  double sum = 0;
  for (double v : agent_ms) sum += v;
  out.agent_ms_mean = agent_ms.empty() ? 0 : sum / agent_ms.size();
  out.stage_ms = Json::object();
  for (auto& [k, v] : stage_ms) out.stage_ms[k] = median_of(v);
  return out;
}

Json to_json(const AgentRunResult& r) {
  Json j = to_json(r.episode);
  j["agent_steps"] = r.agent_steps;
  j["agent_ms_median"] = r.agent_ms_median;
  j["agent_ms_p99"] = r.agent_ms_p99;
  j["agent_ms_mean"] = r.agent_ms_mean;
  j["stage_ms_median"] = r.stage_ms;
  return j;
}

}  // namespace star::run
