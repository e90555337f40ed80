#include "memory/notepad.h"

namespace star::memory {

ActiveScriptNotepad::ActiveScriptNotepad() {
  path.reserve(256);
  objects.reserve(64);
}

void ActiveScriptNotepad::reset() {
  for (auto& v : vars_) v.value = v.initial;
  for (auto& t : timers_) t.running = false;
  current_method = current_node = -1;
  path.clear();
  frames = 0;
  started = false;
  key = KeyHold{};
  expectation = Expectation{};
  expectations_met = expectations_failed = 0;
  scene = SceneEstimate{};
  objects.clear();
  next_object_id = 1;
  planned_press_s = 0;
  plan_valid = false;
}

int ActiveScriptNotepad::define(const std::string& name, Value initial) {
  int s = find(name);
  if (s >= 0) {
    vars_[s].initial = initial;
    vars_[s].value = std::move(initial);
    return s;
  }
  vars_.push_back(Var{name, initial, std::move(initial)});
  return static_cast<int>(vars_.size()) - 1;
}

int ActiveScriptNotepad::find(std::string_view name) const {
  for (size_t i = 0; i < vars_.size(); ++i)
    if (vars_[i].name == name) return static_cast<int>(i);
  return -1;
}

int ActiveScriptNotepad::define_timer(const std::string& name) {
  int t = find_timer(name);
  if (t >= 0) return t;
  timers_.push_back(Timer{name});
  return static_cast<int>(timers_.size()) - 1;
}

int ActiveScriptNotepad::find_timer(std::string_view name) const {
  for (size_t i = 0; i < timers_.size(); ++i)
    if (timers_[i].name == name) return static_cast<int>(i);
  return -1;
}

void ActiveScriptNotepad::start_timer(int t, double now_s, double duration_s) {
  timers_[t].running = true;
  timers_[t].start_s = now_s;
  timers_[t].duration_s = duration_s;
}

bool ActiveScriptNotepad::timer_expired(int t, double now_s) const {
  return timers_[t].running && now_s >= timers_[t].start_s + timers_[t].duration_s;
}

}  // namespace star::memory
