#include "screen/windows.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <thread>

#include "screen/x11_includes.h"

namespace star::screen {

namespace {

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string read_title(Display* dpy, Window w) {
  Atom net_wm_name = XInternAtom(dpy, "_NET_WM_NAME", False);
  Atom utf8 = XInternAtom(dpy, "UTF8_STRING", False);
  Atom type = 0;
  int format = 0;
  unsigned long n = 0, after = 0;
  unsigned char* data = nullptr;
  std::string title;
  if (XGetWindowProperty(dpy, w, net_wm_name, 0, 1024, False, utf8, &type, &format, &n, &after, &data) ==
          Success &&
      data && type == utf8 && format == 8) {
    title.assign(reinterpret_cast<char*>(data), n);
  }
  if (data) XFree(data);
  if (!title.empty()) return title;
  char* name = nullptr;
  if (XFetchName(dpy, w, &name) && name) {
    title = name;
    XFree(name);
  }
  return title;
}

// Fills geometry and state; false if the window is gone (error recorded).
bool fill_info(XDisplay& d, Window w, WindowInfo& out, bool with_names) {
  auto* dpy = static_cast<Display*>(d.raw());
  XWindowAttributes a;
  d.clear_error();
  if (!XGetWindowAttributes(dpy, w, &a)) return false;
  int rx = 0, ry = 0;
  Window child = 0;
  XTranslateCoordinates(dpy, w, a.root, 0, 0, &rx, &ry, &child);
  if (d.take_error()) return false;
  out.id = w;
  out.x = rx;
  out.y = ry;
  out.width = a.width;
  out.height = a.height;
  out.viewable = a.map_state == IsViewable;
  out.depth = a.depth;
  if (with_names) {
    out.title = read_title(dpy, w);
    XClassHint hint{nullptr, nullptr};
    if (XGetClassHint(dpy, w, &hint)) {
      if (hint.res_name) out.wm_instance = hint.res_name;
      if (hint.res_class) out.wm_class = hint.res_class;
      if (hint.res_name) XFree(hint.res_name);
      if (hint.res_class) XFree(hint.res_class);
    }
    if (d.take_error()) return false;
  }
  return true;
}

void walk(XDisplay& d, Window w, std::vector<WindowInfo>& out, int depth) {
  auto* dpy = static_cast<Display*>(d.raw());
  Window root_ret = 0, parent = 0;
  Window* children = nullptr;
  unsigned int n = 0;
  d.clear_error();
  if (!XQueryTree(dpy, w, &root_ret, &parent, &children, &n)) return;  // vanished meanwhile
  for (unsigned int i = 0; i < n; ++i) {
    WindowInfo info;
    if (fill_info(d, children[i], info, true) && (!info.title.empty() || !info.wm_class.empty()))
      out.push_back(info);
    if (depth < 8) walk(d, children[i], out, depth + 1);
  }
  if (children) XFree(children);
}

bool matches(const WindowQuery& q, const WindowInfo& w, bool exact_title) {
  switch (q.by) {
    case WindowQuery::By::Id: return w.id == q.id;
    case WindowQuery::By::Title: return w.title == q.text;
    case WindowQuery::By::TitleContains: return w.title.find(q.text) != std::string::npos;
    case WindowQuery::By::TitleAuto:
      return exact_title ? w.title == q.text : w.title.find(q.text) != std::string::npos;
    case WindowQuery::By::Class: {
      auto t = lower(q.text);
      return lower(w.wm_class) == t || lower(w.wm_instance) == t;
    }
  }
  return false;
}

}  // namespace

Result<WindowQuery> WindowQuery::parse(const std::string& spec) {
  WindowQuery q;
  auto parse_id = [&](const std::string& s) -> Status {
    char* end = nullptr;
    unsigned long v = std::strtoul(s.c_str(), &end, 0);
    if (s.empty() || *end != '\0' || v == 0)
      return Status::error("window id '" + s + "' (expected a number such as 0x1a00003)");
    q.by = By::Id;
    q.id = v;
    return Status::ok();
  };
  auto starts = [&](const char* p) { return spec.rfind(p, 0) == 0; };
  if (spec.empty()) return Status::error("window: empty (expected a title, title:T, contains:T, class:C or id:0x...)");
  if (starts("id:")) {
    if (auto s = parse_id(spec.substr(3)); !s) return s;
  } else if (starts("0x") && spec.size() > 2 &&
             spec.find_first_not_of("0123456789abcdefABCDEF", 2) == std::string::npos) {
    if (auto s = parse_id(spec); !s) return s;
  } else if (starts("title:")) {
    q.by = By::Title;
    q.text = spec.substr(6);
  } else if (starts("contains:")) {
    q.by = By::TitleContains;
    q.text = spec.substr(9);
  } else if (starts("class:")) {
    q.by = By::Class;
    q.text = spec.substr(6);
  } else {
    q.by = By::TitleAuto;
    q.text = spec;
  }
  if (q.by != By::Id && q.text.empty()) return Status::error("window '" + spec + "': empty name after the prefix");
  return q;
}

std::string WindowQuery::describe() const {
  switch (by) {
    case By::Id: return "id " + window_hex(id);
    case By::Title: return "title '" + text + "'";
    case By::TitleContains: return "title containing '" + text + "'";
    case By::TitleAuto: return "title '" + text + "'";
    case By::Class: return "class '" + text + "'";
  }
  return text;
}

Result<std::vector<WindowInfo>> list_windows(XDisplay& d) {
  if (auto s = d.check_alive(); !s) return s;
  std::vector<WindowInfo> out;
  walk(d, static_cast<Window>(d.root()), out, 0);
  if (auto s = d.check_alive(); !s) return s;
  d.clear_error();  // windows that vanished during the walk are simply absent
  return out;
}

Result<WindowInfo> window_info(XDisplay& d, WindowId id) {
  if (auto s = d.check_alive(); !s) return s;
  WindowInfo info;
  if (!fill_info(d, static_cast<Window>(id), info, true)) {
    d.clear_error();
    if (auto s = d.check_alive(); !s) return s;
    return Status::error("window " + window_hex(id) + ": does not exist (closed or vanished)");
  }
  return info;
}

Result<WindowInfo> find_window(XDisplay& d, const WindowQuery& q) {
  if (q.by == WindowQuery::By::Id) return window_info(d, q.id);
  auto all = list_windows(d);
  if (!all) return all.status();
  auto pick = [&](bool exact) -> std::optional<WindowInfo> {
    std::optional<WindowInfo> best;
    for (const auto& w : *all) {
      if (!matches(q, w, exact)) continue;
      auto better = [&](const WindowInfo& a, const WindowInfo& b) {  // a better than b?
        if (a.viewable != b.viewable) return a.viewable;
        return static_cast<long>(a.width) * a.height > static_cast<long>(b.width) * b.height;
      };
      if (!best || better(w, *best)) best = w;
    }
    return best;
  };
  auto best = pick(true);
  if (!best && q.by == WindowQuery::By::TitleAuto) best = pick(false);
  if (best) return *best;
  std::string known;
  int shown = 0;
  for (const auto& w : *all) {
    if (!w.viewable || w.title.empty()) continue;
    if (shown++ == 6) { known += ", ..."; break; }
    known += (known.empty() ? "'" : ", '") + w.title + "'";
  }
  return Status::error("window with " + q.describe() + ": not found on display " + d.name() +
                       " (visible windows: " + (known.empty() ? "none" : known) + ")");
}

Result<WindowInfo> wait_for_window(XDisplay& d, const WindowQuery& q, double timeout_s) {
  auto t0 = std::chrono::steady_clock::now();
  while (true) {
    auto w = find_window(d, q);
    if (w && w->viewable) return w;
    if (auto s = d.check_alive(); !s) return s;
    double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (waited >= timeout_s) {
      if (w) return Status::error("window with " + q.describe() + ": exists but is not visible after " +
                                  std::to_string(timeout_s) + " s");
      return w.status();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

}  // namespace star::screen
