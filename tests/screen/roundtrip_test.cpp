// Our own game through the screen, end to end under a private Xvfb:
// `star-rt game rooftop --seed 3 --start-paused` shows its reset frame; the
// capture must equal `star-rt render` of the same state pixel for pixel (no
// window manager, so the window system adds nothing); then a jump sent with
// XTest must make the runner rise (seen in --log-state), and Escape quits.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/image_io.h"
#include "screen/capture.h"
#include "screen/keyboard.h"
#include "screen/windows.h"
#include "screen/xvfb.h"

namespace star::screen {
namespace {

const std::string kStarRt = std::string(STAR_BINARY_DIR) + "/star-rt";

std::string temp_dir() {
  char tmpl[] = "/tmp/star-screen-test-XXXXXX";
  return mkdtemp(tmpl) ? tmpl : "/tmp";
}

void sleep_s(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

TEST(ScreenRoundTrip, CaptureEqualsHeadlessRenderAndXTestJumps) {
  ASSERT_EQ(access(kStarRt.c_str(), X_OK), 0) << kStarRt << " not built";
  const std::string dir = temp_dir();
  // The headless reference: reset(3), no ticks, render.
  {
    SpawnDef sd;
    sd.argv = {kStarRt, "render", "--game", "rooftop", "--seed", "3", "--ticks", "0", "--out", dir + "/ref.png"};
    sd.output_path = dir + "/render.log";
    auto p = ChildProcess::spawn(sd);
    ASSERT_TRUE(p.is_ok()) << p.message();
    for (int i = 0; i < 500 && p->running(); ++i) sleep_s(0.02);
    ASSERT_EQ(p->exit_code(), 0) << "star-rt render failed, see " << dir << "/render.log";
  }
  auto ref = read_png(dir + "/ref.png");
  ASSERT_TRUE(ref.is_ok()) << ref.message();

  auto x = XvfbServer::start(XvfbDef{});
  ASSERT_TRUE(x.is_ok()) << x.message();
  auto d = XDisplay::open((*x)->display());
  ASSERT_TRUE(d.is_ok()) << d.message();
  SpawnDef gd;
  gd.argv = {kStarRt, "game", "rooftop", "--seed", "3", "--start-paused", "--log-state", "--max-seconds", "60"};
  gd.env = {{"DISPLAY", (*x)->display()}};
  gd.output_path = dir + "/game.log";
  auto game = ChildProcess::spawn(gd);
  ASSERT_TRUE(game.is_ok()) << game.message();

  // The game logs {"window":"shown"} once its window is up and drawn: wait for
  // that, so that the capture cannot open a window SDL is still setting up
  // (a fresh-clone CI run found one gone a moment later).
  for (int i = 0; i < 200 && !(std::filesystem::exists(gd.output_path) && std::filesystem::file_size(gd.output_path) > 0); ++i) sleep_s(0.05);
  auto win = wait_for_window(**d, *WindowQuery::parse("title:star-rt rooftop"), 10.0);
  ASSERT_TRUE(win.is_ok()) << win.message();
  ASSERT_EQ(win->width, ref->width);
  ASSERT_EQ(win->height, ref->height);
  auto cap = WindowCapture::open(**d, CaptureDef{win->id, {}, true});
  ASSERT_TRUE(cap.is_ok()) << cap.message();
  EXPECT_TRUE((*cap)->uses_shm()) << (*cap)->method();
  RgbImage got(win->width, win->height);
  long differing = -1;
  std::string last;
  int grabbed = 0;
  for (int i = 0; i < 300 && differing != 0; ++i) {  // the first paint (and the map) may still be on its way (15 s: a loaded machine)
    auto st = (*cap)->grab(got.view());
    if (!st.is_ok()) {  // not mapped yet on a loaded machine: try again
      last = st.message();
      sleep_s(0.05);
      continue;
    }
    ++grabbed;
    differing = 0;
    for (size_t k = 0; k < got.pixels.size(); k += 3)
      differing += got.pixels[k] != ref->pixels[k] || got.pixels[k + 1] != ref->pixels[k + 1] ||
                   got.pixels[k + 2] != ref->pixels[k + 2];
    if (differing) sleep_s(0.05);
  }
  ASSERT_GT(grabbed, 0) << last;
  EXPECT_EQ(differing, 0) << "captured reset frame differs from the headless render";
  if (differing) write_png(dir + "/captured.png", got.view());

  auto kb = XTestKeyboard::open(**d);
  ASSERT_TRUE(kb.is_ok()) << kb.message();
  ASSERT_TRUE(focus_window(**d, win->id).is_ok());
  ASSERT_TRUE((*kb)->tap("Return", 0.05).is_ok());  // any key starts the game; Return is not a jump
  sleep_s(0.8);
  ASSERT_TRUE((*kb)->tap("x", 0.25).is_ok());
  sleep_s(0.8);
  ASSERT_TRUE((*kb)->tap("Escape", 0.05).is_ok());
  for (int i = 0; i < 250 && game->running(); ++i) sleep_s(0.02);
  EXPECT_FALSE(game->running()) << "Escape did not quit the game";
  EXPECT_EQ(game->exit_code(), 0);

  std::ifstream log(dir + "/game.log");
  std::vector<nlohmann::json> ticks;
  nlohmann::json result;
  for (std::string line; std::getline(log, line);) {
    auto j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded()) continue;
    if (j.contains("tick")) ticks.push_back(j);
    else if (j.contains("distance_m")) result = j;
  }
  ASSERT_GT(ticks.size(), 60u) << "the game did not run after the start key";
  EXPECT_EQ(ticks.front()["tick"], 1);
  EXPECT_FALSE(ticks.front()["jump"].get<bool>()) << "the start key must not count as a jump";
  size_t first_jump = 0;
  while (first_jump < ticks.size() && !ticks[first_jump]["jump"].get<bool>()) ++first_jump;
  ASSERT_LT(first_jump, ticks.size()) << "the XTest jump never reached the game";
  double y0 = ticks[first_jump]["y"];
  double y_min = y0;
  for (size_t i = first_jump; i < std::min(ticks.size(), first_jump + 40); ++i) y_min = std::min(y_min, ticks[i]["y"].get<double>());
  EXPECT_LT(y_min, y0 - 5.0) << "the runner did not rise after the jump (y " << y0 << " -> min " << y_min << ")";
  ASSERT_TRUE(result.contains("distance_m"));
  EXPECT_GT(result["distance_m"].get<double>(), 0.0);
  if (!::testing::Test::HasFailure()) std::filesystem::remove_all(dir);  // kept for a look on failure
}

}  // namespace
}  // namespace star::screen
