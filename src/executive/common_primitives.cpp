// Primitives every game's programs may use: the VH stages, gaze, fixation
// history, vAE priming, keys and the script monitor's expectations.
#include <algorithm>
#include <cmath>

#include "executive/context.h"
#include "executive/primitive_sets.h"

namespace star::executive {
namespace {

using V = Value;
using P = ParamSpec;
const std::vector<std::string> kKeys = {"jump", "dash", "down"};

Key key_of(const std::string& s) {
  if (s == "dash") return Key::Dash;
  if (s == "down") return Key::Down;
  return Key::Jump;
}

void set_gaze(ExecutionContext& c, float x, float y) {
  c.gaze_x = std::clamp(x, 0.0f, static_cast<float>(std::max(0, c.frame_w - 1)));
  c.gaze_y = std::clamp(y, 0.0f, static_cast<float>(std::max(0, c.frame_h - 1)));
  c.gaze_moved = true;
}

}  // namespace

// Presses `key` `delay_s` from now for `seconds` (capped at 0.35 s: longer has
// no effect in these games). The vTE reports the key held from now on.
static void press_key_at(ExecutionContext& c, Key key, double delay_s, double seconds) {
  auto& k = c.notepad->key;
  k.key = key;
  k.down = true;
  k.pressed_at_s = c.now_s + std::max(0.0, delay_s);
  k.release_at_s = k.pressed_at_s + std::clamp(seconds, 0.0, 0.35);
  k.presses++;
}
static void press_key(ExecutionContext& c, Key key, double seconds) { press_key_at(c, key, 0, seconds); }

void register_common_primitives(PrimitiveRegistry& r) {
  // ---- VH stages (vAE cycle) ----
  r.add_action("load_new_frame", {}, [](ExecutionContext& c, const Args&) {
    return c.perception ? c.perception->load_new_frame(c) : Status::ok();
  }, "LOAD NEW FRAME: grab and foveate at the gaze (the agent's Perception)");
  r.add_action("feed_forward_pass", {}, [](ExecutionContext& c, const Args&) {
    if (c.perception) {
      Status s = c.perception->feed_forward_pass(c);
      if (!s) return s;
    }
    // The new attentional sample goes to the tWM ring, overwriting the oldest record.
    if (c.twm) c.twm->push(*c.blackboard);
    return Status::ok();
  }, "FEED-FORWARD PASS: the VH fills the blackboard, which is then recorded in tWM");

  // ---- gaze ----
  r.add_action("set_gaze", {P::req("fx", ValueType::Number, "fraction of the frame width, 0..1"),
                            P::req("fy", ValueType::Number, "fraction of the frame height, 0..1")},
               [](ExecutionContext& c, const Args& a) {
                 set_gaze(c, static_cast<float>(a.num(0) * c.frame_w), static_cast<float>(a.num(1) * c.frame_h));
                 return Status::ok();
               }, "moves the gaze to a fixed place of the frame");
  r.add_action("shift_gaze_right", {P::req("step_px", ValueType::Number, "frame px per frame"),
                                    P::opt("margin_px", V::number(48), "stop this far from the right edge")},
               [](ExecutionContext& c, const Args& a) {
                 const float limit = static_cast<float>(c.frame_w - a.num(1));
                 set_gaze(c, std::min(c.gaze_x + static_cast<float>(a.num(0)), limit), c.gaze_y);
                 return Status::ok();
               }, "sweeps the gaze right (along the platform); it stops at the image edge");
  r.add_action("fixate_salient", {P::opt("x_min", V::number(0), "fraction of the width"),
                                  P::opt("x_max", V::number(1), "fraction of the width"),
                                  P::opt("fovea_px", V::number(72), "fovea radius, frame px")},
               [](ExecutionContext& c, const Args& a) {
                 if (!c.fc || !c.fhm) return Status::error("fixate_salient: no fixation controller in the context");
                 Fixation f = c.fc->next(*c.blackboard, c.saliency, *c.fhm, c.gaze_x, c.gaze_y,
                                         static_cast<float>(a.num(2)), static_cast<float>(a.num(0) * c.frame_w),
                                         static_cast<float>(a.num(1) * c.frame_w));
                 if (f.valid) set_gaze(c, f.x, f.y);
                 return Status::ok();
               }, "FC: fixates the maximum of the history-biased priority map");
  r.add_action("update_fixation_history", {P::opt("follow_scroll", V::boolean(true), "shift the history with the world")},
               [](ExecutionContext& c, const Args& a) {
                 if (!c.fhm) return Status::error("update_fixation_history: no fixation history map in the context");
                 c.fhm->decay();
                 if (a.flag(0) && c.notepad->scene.speed_valid) c.fhm->shift(c.notepad->scene.frame_dx);
                 c.fhm->add_fixation(c.gaze_x, c.gaze_y);
                 return Status::ok();
               }, "FHM: decays, follows the scroll, records the current fixation");
  r.add_action("inhibition", {P::req("on", ValueType::Bool, "inhibition of return")},
               [](ExecutionContext& c, const Args& a) {
                 if (c.fhm) c.fhm->set_inhibition(a.flag(0));
                 return Status::ok();
               }, "switches inhibition of return on or off (tracking overrides it)");

  // ---- vAE priming ----
  r.add_action("prime_region", {P::req("x0", ValueType::Number, "fraction of width"), P::req("x1", ValueType::Number),
                                P::opt("y0", V::number(0)), P::opt("y1", V::number(1)),
                                P::opt("weight", V::number(1)), P::opt("floor", V::number(0.25), "weight elsewhere"),
                                P::opt("add", V::boolean(false), "add to the current prime instead of starting anew")},
               [](ExecutionContext& c, const Args& a) {
                 if (!c.priming) return Status::error("prime_region: no priming maps in the context");
                 if (!a.flag(6)) c.priming->begin(static_cast<float>(a.num(5)));
                 c.priming->prime_rect(static_cast<float>(a.num(0) * c.frame_w), static_cast<float>(a.num(2) * c.frame_h),
                                       static_cast<float>(a.num(1) * c.frame_w), static_cast<float>(a.num(3) * c.frame_h),
                                       static_cast<float>(a.num(4)));
                 return Status::ok();
               }, "spatial priming: a rectangle of the frame (e.g. the runner's left third)");
  r.add_action("prime_above_platforms", {P::req("band_px", ValueType::Number, "height of the band above each edge"),
                                         P::opt("weight", V::number(1))},
               [](ExecutionContext& c, const Args& a) {
                 if (!c.priming) return Status::error("prime_above_platforms: no priming maps in the context");
                 c.priming->prime_above_lines(c.blackboard->lines, static_cast<float>(a.num(0)),
                                              static_cast<float>(a.num(1)));
                 return Status::ok();
               }, "spatial priming for objects: they sit on top of platforms");
  r.add_action("clear_priming", {}, [](ExecutionContext& c, const Args&) {
    if (c.priming) c.priming->clear();
    return Status::ok();
  });

  // ---- keys ----
  r.add_action("press", {P::one_of("key", kKeys), P::req("ms", ValueType::Number, "hold, capped at 350")},
               [](ExecutionContext& c, const Args& a) {
                 press_key(c, key_of(a.str(0)), a.num(1) / 1000.0);
                 return Status::ok();
               }, "presses a key for a fixed time");
  r.add_action("release", {P::one_of("key", kKeys)}, [](ExecutionContext& c, const Args& a) {
    if (c.notepad->key.key == key_of(a.str(0))) c.notepad->key.down = false;
    return Status::ok();
  });
  r.add_predicate("key_held", {P::one_of("key", kKeys)}, [](ExecutionContext& c, const Args& a) {
    return c.notepad->key.down && c.notepad->key.key == key_of(a.str(0));
  });

  // ---- script monitor ----
  r.add_action("expect", {P::req("predicate", ValueType::String, "a registered predicate"),
                          P::req("within_ms", ValueType::Number), P::opt("negate", V::boolean(false))},
               [](ExecutionContext& c, const Args& a) {
                 const int i = c.registry ? c.registry->index_of(a.str(0)) : -1;
                 if (i < 0 || !c.registry->at(i).is_predicate)
                   return Status::error("expect: unknown predicate '" + a.str(0) + "'");
                 c.notepad->expectation.predicate = i;
                 c.notepad->expectation.negate = a.flag(2);
                 c.notepad->expectation.deadline_s = c.now_s + a.num(1) / 1000.0;
                 return Status::ok();
               }, "the monitor checks that the predicate holds (default arguments) before the deadline");
}

// Exposed to game primitive sets.
void press_key_for(ExecutionContext& c, Key key, double seconds) { press_key(c, key, seconds); }
void press_key_after(ExecutionContext& c, Key key, double delay_s, double seconds) {
  press_key_at(c, key, delay_s, seconds);
}
Key key_from_name(const std::string& s) { return key_of(s); }

}  // namespace star::executive
