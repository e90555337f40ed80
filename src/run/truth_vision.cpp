#include "run/truth_vision.h"

#include <algorithm>
#include <sstream>
#include <utility>

#include "executive/game_vision.h"

namespace star::run {

void TruthVision::set(const GroundTruth& truth, const ImageView& frame) {
  prepared_label_boxes(truth, prep_, frame, other_, boxes_);
  lines_.clear();
  const cv::Point2f origin = prep_.to_prepared({0, 0}, frame);
  const cv::Point2f far = prep_.to_prepared({static_cast<float>(frame.width), static_cast<float>(frame.height)}, frame);
  cv::Point2f hall_floor(-1e9f, 0);  // the last hallway's floor start, for its window
  for (const auto& s : truth.surfaces) {
    if (s.top.size() < 2) continue;
    if (walls_) {
      // A vertical line at the surface's start, from y1 to y2 clipped to the frame.
      const cv::Point2f a =
          prep_.to_prepared({static_cast<float>(s.top.front().first), static_cast<float>(s.top.front().second)}, frame);
      auto vertical = [&](float y1, float y2) {
        y1 = std::max(y1, origin.y);
        y2 = std::min(y2, far.y - 1);
        if (a.x >= origin.x && a.x < far.x && y2 - y1 >= 30) lines_.push_back({a.x, y1, a.x, y2});
      };
      if (s.kind == "ceiling") {
        // A hallway's window at its start: a white strip from the floor up to
        // the ceiling's underside (or out of the frame's top).
        if (std::fabs(a.x - hall_floor.x) < 2) vertical(a.y, hall_floor.y);
      } else if (s.solid_left_wall) {
        // The building's left wall, from its roof (or the frame's top) down to
        // the frame's bottom, as the Hough stage finds a facade's edge.
        vertical(a.y, far.y);
      }
      if (s.kind == "hallway") hall_floor = a;
    }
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

std::string TruthParts::name() const {
  if (all()) return "all";
  std::string n;
  for (auto [on, part] : {std::pair{player, "player"}, {objects, "objects"}, {lines, "lines"}})
    if (on) n += (n.empty() ? "" : "+") + std::string(part);
  return n.empty() ? "none" : n;
}

Result<TruthParts> parse_truth_parts(const std::string& text) {
  if (text.empty() || text == "all") return TruthParts{};
  TruthParts p{false, false, false};
  std::string part;
  auto bad = [&](const std::string& what) {
    return Status::error("oracle parts: '" + what + "' in '" + text +
                         "' (expected all, or player, objects, lines joined by ',' or '+')");
  };
  std::string norm = text;
  std::replace(norm.begin(), norm.end(), '+', ',');
  std::stringstream items(norm);
  while (std::getline(items, part, ',')) {
    if (part == "player" || part == "runner") p.player = true;
    else if (part == "objects") p.objects = true;
    else if (part == "lines") p.lines = true;
    else return bad(part);
  }
  if (!p.player && !p.objects && !p.lines) return bad(text);
  return p;
}

void TruthVision::perceive(const cv::Mat&, cv::Point2f, vision::VisionOutput& out) {
  if (parts_.all()) {
    out.maxima.clear();
    out.samples.clear();
    out.detections.clear();
    out.saliency.release();
    out.timings = vision::StageTimings{};
  } else {
    // Keep the pass's detections of the parts that stay perceived.
    std::erase_if(out.detections, [&](const vision::Detection& d) {
      return d.class_id == 0 ? parts_.player : parts_.objects;
    });
  }
  if (parts_.lines) out.lines = lines_;
  for (const auto& b : boxes_)
    if (b.class_id == 0 ? parts_.player : parts_.objects)
      out.detections.push_back({b.class_id, b.box.x + b.box.width / 2, b.box.y + b.box.height / 2, 1.0f, 50});
}

AgentDecision OracleStarRt::step(const Frame& frame) {
  if (game_ != nullptr) {
    game_->truth(truth_);
    vision_->set(truth_, frame.image);
  }
  return agent_->step(frame);
}

Result<std::unique_ptr<OracleStarRt>> make_oracle_star_rt(const std::string& game, const std::string& data_dir,
                                                          TruthParts parts) {
  auto classes = classifier_classes(game);
  if (!classes) return classes.status();
  agent::StarRtConfig c;
  c.game = game;
  c.data_dir = data_dir;
  // The game's own frame geometry, so the truth lands in the agent's pixels (make_star_rt keeps it).
  executive::apply_game_vision(executive::game_vision(game), c.vision, &c.parameters);
  auto vision = std::make_shared<TruthVision>(c.vision.prep, static_cast<int>(classes->size()) - 1, parts, game == "rooftop");
  c.vision_source = vision;
  auto a = agent::make_star_rt(c);
  if (!a) return a.status();
  return std::make_unique<OracleStarRt>(std::move(a.value()), std::move(vision));
}

}  // namespace star::run
