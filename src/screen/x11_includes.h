// Internal to src/screen: the Xlib headers, tamed. Xlib #defines `Status` (and
// other short names), which would clobber star::Status, so every screen .cpp
// includes X11 through this file only, after the star headers.
#pragma once
#include <X11/Xatom.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/XKBlib.h>
#include <X11/extensions/XShm.h>
#include <X11/extensions/XTest.h>
#undef Status
#undef Bool
#undef None
namespace star::screen::xlib {
constexpr unsigned long kNone = 0L;  // Xlib's `None`
}
