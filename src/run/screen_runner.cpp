#include "run/screen_runner.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <thread>

#include "core/stats.h"

namespace star::run {

namespace {
// Keys due this soon are sent before the next capture (see run).
constexpr double kKeyWaitS = 0.02;
}  // namespace

Json to_json(const ScreenRunResult& r) {
  Json j;
  j["window"] = r.window;
  j["title"] = r.title;
  j["capture_method"] = r.capture_method;
  j["width"] = r.width;
  j["height"] = r.height;
  j["frames"] = r.frames;
  j["seconds"] = r.seconds;
  j["frames_per_s"] = r.frames_per_s;
  j["capture_ms_median"] = r.capture_ms_median;
  j["capture_ms_p99"] = r.capture_ms_p99;
  j["agent_ms_median"] = r.agent_ms_median;
  j["agent_ms_p99"] = r.agent_ms_p99;
  j["loop_ms_median"] = r.loop_ms_median;
  j["key_events"] = r.key_events;
  j["jumps"] = r.jumps;
  j["window_moves"] = r.window_moves;
  j["press_ms_median"] = median_of(r.press_ms);
  j["stage_ms_median"] = r.stage_ms_median;
  j["stop"] = r.stop;
  return j;
}

Result<std::unique_ptr<ScreenRunner>> ScreenRunner::open(const ScreenRunDef& def) {
  std::unique_ptr<ScreenRunner> r(new ScreenRunner());
  auto d = screen::XDisplay::open(def.display);
  if (!d) return d.status();
  r->dpy_ = std::move(d.value());
  if (def.window.empty()) return Status::error("screen: no window given (expected --window TITLE, id:0x.. or class:C)");
  auto q = screen::WindowQuery::parse(def.window);
  if (!q) return q.status();
  auto w = def.wait_window_s > 0 ? screen::wait_for_window(*r->dpy_, *q, def.wait_window_s)
                                 : screen::find_window(*r->dpy_, *q);
  if (!w) return w.status();
  if (!w->viewable)
    return Status::error("window " + screen::window_hex(w->id) + " ('" + w->title + "'): not visible (expected a mapped window)");
  r->window_ = *w;
  r->jump_ends_down_ = def.jump_ends_down;
  auto kb = screen::XTestKeyboard::open(*r->dpy_);
  if (!kb) return kb.status();
  r->kb_ = std::move(kb.value());
  if (Status s = r->kb_->bind(def.keys); !s) return s;
  if (def.focus)
    if (Status s = r->focus(); !s) return s;
  if (Status s = r->set_region({}); !s) return s;
  return r;
}

ScreenRunner::~ScreenRunner() {
  if (kb_ && dpy_ && !dpy_->broken()) (void)kb_->release_all();
  cap_.reset();  // before the display goes
}

Status ScreenRunner::focus() { return screen::focus_window(*dpy_, window_.id); }

Status ScreenRunner::set_region(const screen::CaptureRegion& region) {
  cap_.reset();
  screen::CaptureDef cd;
  cd.window = window_.id;
  cd.region = region;
  auto c = screen::WindowCapture::open(*dpy_, cd);
  if (!c) return c.status();
  cap_ = std::move(c.value());
  frame_ = RgbImage(cap_->width(), cap_->height());
  return Status::ok();
}

Status ScreenRunner::grab_window(RgbImage& out) {
  screen::CaptureDef cd;
  cd.window = window_.id;
  auto c = screen::WindowCapture::open(*dpy_, cd);
  if (!c) return c.status();
  out = RgbImage((*c)->width(), (*c)->height());
  auto st = (*c)->grab(out.view());
  return st ? Status::ok() : st.status();
}

Status ScreenRunner::apply_due(double now_s, ScreenRunResult& r) {
  // In scheduling order among equal times; a press's release always comes after it.
  for (size_t i = 0; i < pending_.size();) {
    if (pending_[i].due_s <= now_s) {
      const KeyEvent e = pending_[i].e;  // a copy: erased below
      const bool was = held_.has(e.key);
      held_.set(e.key, e.down);
      if (e.key == Key::Jump && !was && e.down) {
        jump_down_s_ = now_s;
        ++r.jumps;
      }
      if (e.key == Key::Jump && was && !e.down) r.press_ms.push_back((now_s - jump_down_s_) * 1000.0);
      pending_.erase(pending_.begin() + static_cast<long>(i));
      // Each change goes out on its own: a release and a new press due at the
      // same time must reach the game as key up, key down (a new jump), not
      // cancel out.
      if (was != e.down) {
        ++r.key_events;
        if (Status s = kb_->apply(held_); !s) return s;
      }
    } else {
      ++i;
    }
  }
  return Status::ok();
}

Result<ScreenRunResult> ScreenRunner::run(FrameAgent& agent, double max_seconds, const ScreenFrameHook& hook) {
  if (!cap_) return Status::error("screen: no capture open");
  ScreenRunResult r;
  r.window = screen::window_hex(window_.id);
  r.title = window_.title;
  r.capture_method = cap_->method();
  r.width = cap_->width();
  r.height = cap_->height();
  std::vector<double> cap_ms, agent_ms, loop_ms;
  std::map<std::string, std::vector<double>> stages;
  cap_ms.reserve(4096);
  agent_ms.reserve(4096);
  loop_ms.reserve(4096);
  pending_.clear();
  held_ = KeySet{};
  const double t0 = screen::steady_now_s();
  auto now = [&] { return screen::steady_now_s() - t0; };
  Status failed = Status::ok();
  r.stop = "max_seconds";
  while (now() < max_seconds) {
    // A key due before this frame's capture and step are done would go out
    // late by them (the step takes ~15 ms, more under load): send it first.
    double soon = now() + kKeyWaitS;
    for (const auto& p : pending_) soon = std::min(soon, p.due_s);
    if (soon < now() + kKeyWaitS) {
      const double left = soon - now();
      if (left > 0) std::this_thread::sleep_for(std::chrono::duration<double>(left));
    }
    const double loop_start = now();
    if (failed = apply_due(loop_start, r); !failed) break;
    auto st = cap_->grab(frame_.view());
    if (!st) { failed = st.status(); break; }
    if (st->moved) ++r.window_moves;
    cap_ms.push_back((st->t_end_s - st->t_start_s) * 1000.0);
    if (failed = apply_due(now(), r); !failed) break;
    Frame f{frame_.view(), st->t_end_s - t0, st->index};
    const double a = screen::steady_now_s();
    AgentDecision d = agent.step(f);
    const double b = screen::steady_now_s();
    agent_ms.push_back((b - a) * 1000.0);
    const Json timings = agent.last_timings();
    for (auto& [k, v] : timings.items())
      if (v.is_number()) stages[k].push_back(v.get<double>());
    const double sent = b - t0;
    // A new press of a key supersedes the timed release of its earlier press
    // (the agent's own events release that one first): left scheduled, it
    // would cut the new press short (a duck refreshed every frame stood up
    // between frames).
    size_t earlier = pending_.size();
    for (int i = 0; i < d.n_events; ++i) {
      const KeyEvent& e = d.events[i];
      if (jump_ends_down_ && e.key == Key::Jump && e.down) {
        for (size_t j = 0; j < earlier;) {
          if (pending_[j].e.key == Key::Down) {
            pending_.erase(pending_.begin() + static_cast<long>(j));
            --earlier;
          } else {
            ++j;
          }
        }
        pending_.push_back({sent + e.delay_s, KeyEvent{Key::Down, false, e.delay_s}});
      }
      for (size_t j = 0; e.down && j < earlier;) {
        if (pending_[j].e.key == e.key) {
          pending_.erase(pending_.begin() + static_cast<long>(j));
          --earlier;
        } else {
          ++j;
        }
      }
      pending_.push_back({sent + e.delay_s, e});
    }
    if (failed = apply_due(now(), r); !failed) break;
    ++r.frames;
    loop_ms.push_back((now() - loop_start) * 1000.0);
    if (hook && !hook(f, d)) { r.stop = "stopped"; break; }
    // A frame taken sooner than the game's next tick (60 Hz) would show the same picture.
    const double next = loop_start + 1.0 / 60;
    while (now() < next) {
      double wake = next;
      for (const auto& p : pending_) wake = std::min(wake, p.due_s);
      const double left = wake - now();
      if (left > 0) std::this_thread::sleep_for(std::chrono::duration<double>(left));
      if (failed = apply_due(now(), r); !failed) break;
    }
    if (!failed) break;
  }
  r.seconds = now();
  held_ = KeySet{};
  pending_.clear();
  Status released = dpy_->broken() ? Status::ok() : kb_->release_all();
  if (!failed) return failed;
  if (!released) return released;
  r.frames_per_s = r.seconds > 0 ? r.frames / r.seconds : 0;
  r.capture_ms_median = median_of(cap_ms);
  r.capture_ms_p99 = percentile_of(cap_ms, 0.99);
  r.agent_ms_median = median_of(agent_ms);
  r.agent_ms_p99 = percentile_of(agent_ms, 0.99);
  r.loop_ms_median = median_of(loop_ms);
  r.stage_ms_median["capture"] = r.capture_ms_median;
  for (auto& [k, v] : stages) r.stage_ms_median[k] = median_of(v);
  return r;
}

}  // namespace star::run
