// Finding windows: by id, exact or substring title (_NET_WM_NAME, else
// WM_NAME) or WM_CLASS, walking the whole tree with XQueryTree.
#pragma once
#include <string>
#include <vector>

#include "core/status.h"
#include "screen/x11.h"

namespace star::screen {

struct WindowInfo {
  WindowId id = 0;
  std::string title;
  std::string wm_class;     // WM_CLASS class part ("Chromium"); "" if none
  std::string wm_instance;  // WM_CLASS instance part ("chromium")
  int x = 0, y = 0;         // top-left in root (screen) coordinates
  int width = 0, height = 0;
  bool viewable = false;    // mapped and all ancestors mapped
  int depth = 0;
};

struct WindowQuery {
  enum class By { Id, Title, TitleContains, TitleAuto, Class };
  By by = By::TitleAuto;
  std::string text;  // title or class
  WindowId id = 0;
  // "id:0x1a00003" or "0x1a00003" -> Id; "title:T" exact; "contains:T"
  // substring; "class:C" (class or instance, case-insensitive); anything else
  // is a title: exact if some window has it, else a substring.
  static Result<WindowQuery> parse(const std::string& spec);
  std::string describe() const;
};

// Every window under the root that has a title or a class, depth first.
Result<std::vector<WindowInfo>> list_windows(XDisplay& d);
// The best match: viewable first, then the largest. The error lists what exists.
Result<WindowInfo> find_window(XDisplay& d, const WindowQuery& q);
// Polls until a viewable match appears or timeout_s passes.
Result<WindowInfo> wait_for_window(XDisplay& d, const WindowQuery& q, double timeout_s);
// Fresh attributes of one window; a vanished one is an error, never a crash.
Result<WindowInfo> window_info(XDisplay& d, WindowId id);

}  // namespace star::screen
