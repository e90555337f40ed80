#include "run/truth_vision.h"

#include <algorithm>

#include "executive/game_vision.h"

namespace star::run {

void TruthVision::set(const GroundTruth& truth, const ImageView& frame) {
  prepared_label_boxes(truth, prep_, frame, other_, boxes_);
  lines_.clear();
  const cv::Point2f origin = prep_.to_prepared({0, 0}, frame);
  const cv::Point2f far = prep_.to_prepared({static_cast<float>(frame.width), static_cast<float>(frame.height)}, frame);
  for (const auto& s : truth.surfaces) {
    if (s.top.size() < 2) continue;
    for (size_t i = 0; i + 1 < s.top.size(); ++i) {
      cv::Point2f a = prep_.to_prepared({static_cast<float>(s.top[i].first), static_cast<float>(s.top[i].second)}, frame);
      cv::Point2f b =
          prep_.to_prepared({static_cast<float>(s.top[i + 1].first), static_cast<float>(s.top[i + 1].second)}, frame);
      if (b.x < a.x) std::swap(a, b);
      // Clip to the frame, as an edge detector sees only what is on screen.
      const float x1 = std::max(a.x, origin.x), x2 = std::min(b.x, far.x - 1);
      if (x2 - x1 < 8 || a.y < origin.y || a.y >= far.y) continue;
      auto y_at = [&](float x) { return b.x > a.x ? a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x) : a.y; };
      lines_.push_back({x1, y_at(x1), x2, y_at(x2)});
    }
  }
}

void TruthVision::perceive(const cv::Mat&, cv::Point2f, vision::VisionOutput& out) {
  out.lines = lines_;
  out.maxima.clear();
  out.samples.clear();
  out.detections.clear();
  for (const auto& b : boxes_)
    out.detections.push_back({b.class_id, b.box.x + b.box.width / 2, b.box.y + b.box.height / 2, 1.0f, 50});
  out.saliency.release();
  out.timings = vision::StageTimings{};
}

AgentDecision OracleStarRt::step(const Frame& frame) {
  if (game_ != nullptr) {
    game_->truth(truth_);
    vision_->set(truth_, frame.image);
  }
  return agent_->step(frame);
}

Result<std::unique_ptr<OracleStarRt>> make_oracle_star_rt(const std::string& game, const std::string& data_dir) {
  auto classes = classifier_classes(game);
  if (!classes) return classes.status();
  agent::StarRtConfig c;
  c.game = game;
  c.data_dir = data_dir;
  // unicorn's own frame geometry, so the truth lands in the agent's pixels (make_star_rt keeps it).
  if (game == "unicorn") executive::apply_game_vision(executive::game_vision(game), c.vision, &c.parameters);
  auto vision = std::make_shared<TruthVision>(c.vision.prep, static_cast<int>(classes->size()) - 1);
  c.vision_source = vision;
  auto a = agent::make_star_rt(c);
  if (!a) return a.status();
  return std::make_unique<OracleStarRt>(std::move(a.value()), std::move(vision));
}

}  // namespace star::run
