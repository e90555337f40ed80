// The screen adapter against a real (virtual) X server: each test process
// starts its own Xvfb on a free display (:97 and up) and stops it at the end.
#include <gtest/gtest.h>
#include <signal.h>

#include <cerrno>
#include <cstring>
#include <chrono>
#include <cstdlib>
#include <thread>

#include "screen/capture.h"
#include "screen/keyboard.h"
#include "screen/pattern_window.h"
#include "screen/windows.h"
#include "screen/xvfb.h"

namespace star::screen {
namespace {

RgbImage pattern(int w, int h, int seed) {
  RgbImage img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      uint8_t* p = img.view().row(y) + 3 * x;
      p[0] = static_cast<uint8_t>(x * 7 + seed);
      p[1] = static_cast<uint8_t>(y * 13 + x * seed);
      p[2] = static_cast<uint8_t>((x ^ y) + 3 * seed);
    }
  return img;
}

class X11Test : public ::testing::Test {
 protected:
  void SetUp() override {
    auto x = XvfbServer::start(XvfbDef{});
    ASSERT_TRUE(x.is_ok()) << x.message();
    xvfb_ = std::move(*x);
    auto a = XDisplay::open(xvfb_->display());
    ASSERT_TRUE(a.is_ok()) << a.message();
    app_ = std::move(*a);  // the "application" side: owns the test window
    auto b = XDisplay::open(xvfb_->display());
    ASSERT_TRUE(b.is_ok()) << b.message();
    cap_ = std::move(*b);  // the agent side: finds, captures, types
  }
  void TearDown() override {
    cap_.reset();
    app_.reset();
    xvfb_.reset();
  }
  std::unique_ptr<PatternWindow> open_window(const std::string& title, int w = 320, int h = 96) {
    auto win = PatternWindow::open(*app_, title, 10, 20, w, h);
    EXPECT_TRUE(win.is_ok()) << win.message();
    return win.is_ok() ? std::move(*win) : nullptr;
  }
  std::unique_ptr<XvfbServer> xvfb_;
  std::unique_ptr<XDisplay> app_, cap_;
};

TEST(X11NoServer, UnsetDisplayIsOneClearError) {
  const char* old = std::getenv("DISPLAY");
  std::string saved = old ? old : "";
  unsetenv("DISPLAY");
  auto d = XDisplay::open();
  if (!saved.empty()) setenv("DISPLAY", saved.c_str(), 1);
  ASSERT_FALSE(d.is_ok());
  EXPECT_NE(d.message().find("DISPLAY is unset"), std::string::npos) << d.message();
  auto e = XDisplay::open(":4999");
  ASSERT_FALSE(e.is_ok());
  EXPECT_NE(e.message().find(":4999"), std::string::npos) << e.message();
}

TEST(X11NoServer, XvfbStopsAndLeavesNoProcess) {
  auto x = XvfbServer::start(XvfbDef{});
  ASSERT_TRUE(x.is_ok()) << x.message();
  pid_t pid = (*x)->pid();
  EXPECT_GE(std::stoi((*x)->display().substr(1)), 97);
  EXPECT_EQ(kill(pid, 0), 0);
  x->reset();
  EXPECT_EQ(kill(pid, 0), -1);
  EXPECT_EQ(errno, ESRCH);
}

TEST_F(X11Test, FindsWindowsByTitleClassAndId) {
  auto win = open_window("star pattern one");
  ASSERT_TRUE(win);
  for (const char* spec : {"star pattern one", "title:star pattern one", "pattern on", "contains:pattern",
                           "class:StarPattern", "class:star-pattern"}) {
    auto q = WindowQuery::parse(spec);
    ASSERT_TRUE(q.is_ok());
    auto w = find_window(*cap_, *q);
    ASSERT_TRUE(w.is_ok()) << spec << ": " << w.message();
    EXPECT_EQ(w->id, win->id()) << spec;
    EXPECT_EQ(w->width, 320);
    EXPECT_EQ(w->height, 96);
    EXPECT_EQ(w->x, 10);
    EXPECT_EQ(w->y, 20);
    EXPECT_TRUE(w->viewable);
  }
  auto by_id = find_window(*cap_, *WindowQuery::parse("id:" + window_hex(win->id())));
  ASSERT_TRUE(by_id.is_ok()) << by_id.message();
  EXPECT_EQ(by_id->title, "star pattern one");
  auto missing = find_window(*cap_, *WindowQuery::parse("no such window"));
  ASSERT_FALSE(missing.is_ok());
  EXPECT_NE(missing.message().find("not found"), std::string::npos) << missing.message();
  EXPECT_NE(missing.message().find("star pattern one"), std::string::npos) << missing.message();
  auto bad_id = find_window(*cap_, *WindowQuery::parse("id:0x7ffffff"));
  ASSERT_FALSE(bad_id.is_ok());
  EXPECT_NE(bad_id.message().find("does not exist"), std::string::npos) << bad_id.message();
}

void expect_capture_equals(XDisplay& d, PatternWindow& win, bool shm, const RgbImage& shown) {
  CaptureDef def;
  def.window = win.id();
  def.allow_shm = shm;
  auto cap = WindowCapture::open(d, def);
  ASSERT_TRUE(cap.is_ok()) << cap.message();
  EXPECT_EQ((*cap)->uses_shm(), shm) << (*cap)->method();
  if (!shm) {
    EXPECT_EQ((*cap)->method().rfind("xgetimage (", 0), 0u);
  }
  RgbImage got(win.width(), win.height());
  auto st = (*cap)->grab(got.view());
  ASSERT_TRUE(st.is_ok()) << st.message();
  EXPECT_GE(st->t_end_s, st->t_start_s);
  EXPECT_EQ(got.pixels, shown.pixels);
}

TEST_F(X11Test, CaptureEqualsTheShownImageWithXShmAndWithout) {
  auto win = open_window("star capture");
  ASSERT_TRUE(win);
  auto img = pattern(320, 96, 5);
  ASSERT_TRUE(win->show(img.view()).is_ok());
  expect_capture_equals(*cap_, *win, true, img);
  expect_capture_equals(*cap_, *win, false, img);
}

TEST_F(X11Test, RegionCaptureAndTimestamps) {
  auto win = open_window("star region");
  ASSERT_TRUE(win);
  auto img = pattern(320, 96, 9);
  ASSERT_TRUE(win->show(img.view()).is_ok());
  CaptureDef def;
  def.window = win->id();
  def.region = CaptureRegion{33, 7, 101, 50};
  auto cap = WindowCapture::open(*cap_, def);
  ASSERT_TRUE(cap.is_ok()) << cap.message();
  RgbImage got(101, 50);
  double last = 0;
  for (int i = 0; i < 5; ++i) {
    auto st = (*cap)->grab(got.view());
    ASSERT_TRUE(st.is_ok()) << st.message();
    EXPECT_EQ(st->index, i);
    EXPECT_GT(st->t_start_s, last);
    last = st->t_end_s;
  }
  for (int y = 0; y < 50; ++y)
    ASSERT_EQ(0, std::memcmp(got.view().row(y), img.view().row(y + 7) + 3 * 33, 101 * 3)) << "row " << y;
  RgbImage wrong(100, 50);
  EXPECT_FALSE((*cap)->grab(wrong.view()).is_ok());
  def.region = CaptureRegion{300, 0, 50, 10};  // sticks out of the window
  auto outside = WindowCapture::open(*cap_, def);
  ASSERT_FALSE(outside.is_ok());
  EXPECT_NE(outside.message().find("outside window"), std::string::npos) << outside.message();
}

TEST_F(X11Test, MovedWindowIsFollowedResizedIsAnError) {
  auto win = open_window("star move");
  ASSERT_TRUE(win);
  auto img = pattern(320, 96, 2);
  ASSERT_TRUE(win->show(img.view()).is_ok());
  auto cap = WindowCapture::open(*cap_, CaptureDef{win->id(), {}, true});
  ASSERT_TRUE(cap.is_ok()) << cap.message();
  RgbImage got(320, 96);
  ASSERT_TRUE((*cap)->grab(got.view()).is_ok());
  ASSERT_TRUE(win->move(200, 150).is_ok());
  ASSERT_TRUE(win->show(img.view()).is_ok());  // no backing store: redraw after the move
  auto st = (*cap)->grab(got.view());
  ASSERT_TRUE(st.is_ok()) << st.message();
  EXPECT_TRUE(st->moved);
  EXPECT_EQ(st->window_x, 200);
  EXPECT_EQ(st->window_y, 150);
  EXPECT_EQ(got.pixels, img.pixels);
  ASSERT_TRUE(win->resize(300, 96).is_ok());
  auto r = (*cap)->grab(got.view());
  ASSERT_FALSE(r.is_ok());
  EXPECT_NE(r.message().find("resized from 320x96 to 300x96"), std::string::npos) << r.message();
}

TEST_F(X11Test, WindowClosedMidCaptureIsAnErrorNotACrash) {
  auto win = open_window("star vanish");
  ASSERT_TRUE(win);
  auto cap = WindowCapture::open(*cap_, CaptureDef{win->id(), {}, true});
  ASSERT_TRUE(cap.is_ok()) << cap.message();
  RgbImage got(320, 96);
  ASSERT_TRUE((*cap)->grab(got.view()).is_ok());
  win->destroy();
  for (int i = 0; i < 3; ++i) {
    auto st = (*cap)->grab(got.view());
    ASSERT_FALSE(st.is_ok());
    EXPECT_NE(st.message().find("closed"), std::string::npos) << st.message();
  }
  EXPECT_FALSE(cap_->broken());
}

TEST_F(X11Test, ServerGoneIsAnErrorNotAnExit) {
  auto win = open_window("star server");
  ASSERT_TRUE(win);
  auto cap = WindowCapture::open(*cap_, CaptureDef{win->id(), {}, true});
  ASSERT_TRUE(cap.is_ok()) << cap.message();
  RgbImage got(320, 96);
  ASSERT_TRUE((*cap)->grab(got.view()).is_ok());
  xvfb_->stop();
  // The dying server may first unmap its windows: those events come first,
  // then the lost connection. Every grab is an error; none exits the process.
  std::string last;
  for (int i = 0; i < 4; ++i) {
    auto st = (*cap)->grab(got.view());
    ASSERT_FALSE(st.is_ok());
    last = st.message();
  }
  EXPECT_TRUE(cap_->broken());
  EXPECT_NE(last.find("connection lost"), std::string::npos) << last;
}

TEST_F(X11Test, XTestKeysReachTheFocusedWindow) {
  auto win = open_window("star keys");
  ASSERT_TRUE(win);
  auto kb = XTestKeyboard::open(*cap_);
  ASSERT_TRUE(kb.is_ok()) << kb.message();
  ASSERT_TRUE(focus_window(*cap_, win->id()).is_ok());
  auto next_event = [&] {
    for (int i = 0; i < 200; ++i) {
      if (int e = win->next_key_event()) return e;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return 0;
  };
  ASSERT_TRUE((*kb)->press("x").is_ok());
  int down = next_event();
  EXPECT_GT(down, 0);
  ASSERT_TRUE((*kb)->release("x").is_ok());
  EXPECT_EQ(next_event(), -down);
  // A KeySet through a bound map: only changes are sent.
  ASSERT_TRUE((*kb)->bind(KeyMap{}).is_ok());
  ASSERT_TRUE((*kb)->apply(KeySet::of(Key::Jump)).is_ok());
  int space = next_event();
  EXPECT_GT(space, 0);
  EXPECT_NE(space, down);
  ASSERT_TRUE((*kb)->apply(KeySet::of(Key::Jump)).is_ok());  // still held: nothing sent
  ASSERT_TRUE((*kb)->apply(KeySet{}).is_ok());
  EXPECT_EQ(next_event(), -space);
  EXPECT_EQ(win->next_key_event(), 0);
  auto bad = (*kb)->press("NoSuchKey");
  ASSERT_FALSE(bad.is_ok());
  EXPECT_NE(bad.message().find("NoSuchKey"), std::string::npos);
  // Typing with shift: ':' is shift+semicolon on the default map.
  ASSERT_TRUE((*kb)->type_text("a:").is_ok());
  int n = 0;
  while (next_event() != 0) ++n;
  EXPECT_EQ(n, 6);  // a down/up, shift down, ; down/up, shift up
}

}  // namespace
}  // namespace star::screen
