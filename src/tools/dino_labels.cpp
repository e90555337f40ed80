#include "tools/dino_labels.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <opencv2/imgproc.hpp>

namespace star::tools {

const DinoObject* DinoLabels::dino() const {
  for (const auto& o : objects)
    if (o.class_id == kDinoClass) return &o;
  return nullptr;
}

Status DinoLabeller::label(const ImageView& c, int s, DinoLabels& out) {
  out.objects.clear();
  out.usable = false;
  if (s < 1 || c.width != 600 * s || c.height != 150 * s)
    return Status::error("dino labels: frame " + std::to_string(c.width) + "x" + std::to_string(c.height) +
                         " at scale " + std::to_string(s) + " (expected the canvas only: 600s x 150s)");
  out.palette = run::dino_palette(c);
  if (out.palette.contrast < 60) return Status::ok();  // mid-fade: nothing to label reliably
  // The mask in canvas units: one sample per canvas pixel (its centre).
  mask_.create(150, 600, CV_8U);
  const int half = out.palette.contrast / 2;
  for (int y = 0; y < 150; ++y) {
    const uint8_t* r = c.row(y * s + s / 2);
    uint8_t* m = mask_.ptr<uint8_t>(y);
    for (int x = 0; x < 600; ++x) m[x] = std::abs(run::grey_of(r + 3 * (x * s + s / 2)) - out.palette.background) > half;
  }
  // The ground line: the fullest row near kDinoGroundY; cleared so that what
  // stands on it becomes its own component.
  int gy = static_cast<int>(run::kDinoGroundY), best = -1;
  for (int y = 128; y < 148; ++y) {
    int n = cv::countNonZero(mask_.row(y));
    if (n > best) { best = n; gy = y; }
  }
  out.ground_row = gy;
  if (best < 300) return Status::ok();  // no ground line: not the game (or fully faded)
  mask_.row(gy).setTo(0);
  const int n = cv::connectedComponentsWithStats(mask_, cc_, stats_, centroids_, 8, CV_32S);
  int text_like = 0;
  for (int i = 1; i < n; ++i) {
    const int* st = stats_.ptr<int>(i);
    DinoObject o;
    o.x = static_cast<float>(st[cv::CC_STAT_LEFT]);
    o.y = static_cast<float>(st[cv::CC_STAT_TOP]);
    o.w = static_cast<float>(st[cv::CC_STAT_WIDTH]);
    o.h = static_cast<float>(st[cv::CC_STAT_HEIGHT]);
    o.area = st[cv::CC_STAT_AREA];
    if (o.area < 6) continue;  // ground specks
    if (o.y >= 35 && o.bottom() <= 57 && o.h >= 8 && o.h <= 13 && o.x >= 190 && o.x + o.w <= 410) ++text_like;
    out.objects.push_back(o);
  }
  // Game over: GAME OVER is 8 letter components on one row at y~42.
  if (text_like >= 6) return Status::ok();
  const float ground_top = static_cast<float>(gy) - 2;
  // The dino: 44x47 (ducking 59x30) at the left, the largest such. Chromium
  // 156 runs it at canvas x ~13 (the 2014 code's START_X_POS was 50).
  DinoObject* dino = nullptr;
  for (auto& o : out.objects) {
    const bool place = o.x <= 40 && o.cx() < 80 && o.w >= 30 && o.w <= 64 && o.h >= 22 && o.h <= 50;
    if (place && (!dino || o.area > dino->area)) dino = &o;
  }
  if (dino) dino->class_id = kDinoClass;
  for (auto& o : out.objects) {
    if (&o == dino) continue;
    if (o.y < 20 && o.x >= 300) continue;  // score and HI score digits
    const bool grounded = o.bottom() >= ground_top;
    const bool bird_shape = o.w >= 34 && o.w <= 50 && o.h >= 14 && o.h <= 34;
    if (bird_shape && (!grounded || o.h <= 30)) o.class_id = kBirdClass;
    else if (grounded && o.h >= 26 && o.h <= 52 && o.w >= 10 && o.w <= 80) o.class_id = kCactusClass;
  }
  out.usable = true;
  return Status::ok();
}

void DinoRuleAgent::reset() {
  speed_ = 0;
  last_t_ = -1;
  last_x_ = -1;
  air_until_ = 0;
  ducking_ = false;
}

AgentDecision DinoRuleAgent::step(const Frame& f) {
  AgentDecision d;
  if (!labeller_.label(f.image, scale_, labels_) || !labels_.usable) return d;
  const DinoObject* dino = labels_.dino();
  const float front = dino ? dino->x + dino->w : 57.0f;
  // The nearest obstacle ahead of the dino's back.
  const DinoObject* next = nullptr;
  for (const auto& o : labels_.objects)
    if ((o.class_id == kCactusClass || o.class_id == kBirdClass) && o.x + o.w > (dino ? dino->x : 50.0f) &&
        o.x > (dino ? dino->x + 10 : 20.0f) && (!next || o.x < next->x))
      next = &o;
  if (next && last_x_ >= 0 && last_t_ >= 0 && f.time_s > last_t_) {
    const double v = (last_x_ - next->x) / (f.time_s - last_t_);
    if (v > 100 && v < 1500) speed_ = speed_ == 0 ? v : 0.8 * speed_ + 0.2 * v;
  }
  last_x_ = next ? next->x : -1;
  last_t_ = f.time_s;
  const double v = speed_ > 0 ? speed_ : 360.0;  // 6 px/frame at 60 Hz: the starting speed
  bool duck = false;
  if (next && f.time_s >= air_until_) {
    const double gap = next->x - front;
    const double t = gap / v;
    const bool high = next->class_id == kBirdClass && next->bottom() < p_.high_bird_bottom;
    const bool mid = next->class_id == kBirdClass && !high && next->bottom() < p_.mid_bird_bottom;
    if (mid && t <= p_.duck_lead_s) duck = true;
    else if (!high && !mid && t <= p_.lead_s && next->x + next->w > front - 4) {
      d.press(Key::Jump, p_.hold_s);
      air_until_ = f.time_s + 0.45;
    }
  }
  if (duck != ducking_) {
    d.add(Key::Down, duck);
    ducking_ = duck;
  }
  return d;
}

}  // namespace star::tools
