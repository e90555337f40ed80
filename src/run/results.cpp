#include "run/results.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <set>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>

#include "executive/jump_model.h"

namespace star::run {

// ---- perception tally --------------------------------------------------------

void PerceptionTally::init(std::vector<std::string> class_names) {
  classes = std::move(class_names);
  present.assign(classes.size(), 0);
  found.assign(classes.size(), 0);
  false_positives.assign(classes.size(), 0);
  frames = 0;
  speed_hist.clear();
  speed_n = 0;
  speed_abs_sum = 0;
  speed_within_50 = 0;
}

void PerceptionTally::add_speed_error(double err) {
  if (!std::isfinite(err)) return;  // no estimate to score
  if (speed_hist.empty()) speed_hist.assign(kSpeedBins + 2, 0);
  double u = (err + kSpeedRangePxS) / kSpeedBinPxS;  // bin index + 1 below
  int bin = u < 0 ? 0 : (u >= kSpeedBins ? kSpeedBins + 1 : 1 + static_cast<int>(std::floor(u)));
  ++speed_hist[bin];
  ++speed_n;
  speed_abs_sum += std::fabs(err);
  if (std::fabs(err) <= 50) ++speed_within_50;
}

void PerceptionTally::merge(const PerceptionTally& o) {
  if (classes.empty() && present.empty()) init(o.classes);
  for (size_t i = 0; i < present.size() && i < o.present.size(); ++i) {
    present[i] += o.present[i];
    found[i] += o.found[i];
    false_positives[i] += o.false_positives[i];
  }
  frames += o.frames;
  if (!o.speed_hist.empty()) {
    if (speed_hist.empty()) speed_hist.assign(kSpeedBins + 2, 0);
    for (size_t i = 0; i < speed_hist.size() && i < o.speed_hist.size(); ++i) speed_hist[i] += o.speed_hist[i];
  }
  speed_n += o.speed_n;
  speed_abs_sum += o.speed_abs_sum;
  speed_within_50 += o.speed_within_50;
}

// ---- one record <-> JSON -------------------------------------------------------

Json to_json(const GameRecord& r) {
  Json j;
  j["seed"] = r.seed;
  j["game"] = r.game;
  j["player"] = r.player;
  j["mode"] = r.mode;
  if (r.mode == "fixed") j["latency_ms"] = r.latency_ms;
  j["score"] = r.score;
  j["distance_m"] = r.distance_m;
  j["frames"] = r.frames;
  j["game_seconds"] = r.game_seconds;
  j["cause"] = r.cause;
  j["truncated"] = r.truncated;
  j["press_ms"] = r.press_ms;
  if (r.obstacle_hits >= 0) j["obstacle_hits"] = r.obstacle_hits;
  if (!r.runs.empty()) {
    Json runs = Json::array();
    for (const auto& u : r.runs) runs.push_back(Json{{"score", u.score}, {"cause", u.cause}, {"seconds", u.seconds}});
    j["runs"] = runs;
  }
  if (r.has_agent) {
    j["agent_steps"] = r.agent_steps;
    j["agent_ms_median"] = r.agent_ms_median;
    j["agent_ms_p99"] = r.agent_ms_p99;
    j["agent_ms_mean"] = r.agent_ms_mean;
    j["stage_ms_median"] = r.stage_ms_median;
    j["stage_ms_p99"] = r.stage_ms_p99;
  }
  if (r.has_perception) {
    const PerceptionTally& p = r.perception;
    Json pj;
    pj["frames"] = p.frames;
    pj["classes"] = p.classes;
    pj["present"] = p.present;
    pj["found"] = p.found;
    pj["false_positives"] = p.false_positives;
    if (p.has_speed()) {
      pj["speed_n"] = p.speed_n;
      pj["speed_abs_sum"] = p.speed_abs_sum;
      pj["speed_within_50"] = p.speed_within_50;
      pj["speed_hist"] = p.speed_hist;
    }
    j["perception"] = pj;
  }
  return j;
}

namespace {

// Field readers: each names the field and the expected type on failure.
struct Reader {
  const Json& j;
  Status status;
  const Json* get(const char* k, bool required) {
    if (!status) return nullptr;
    auto it = j.find(k);
    if (it == j.end()) {
      if (required) status = Status::error(std::string("field '") + k + "' missing");
      return nullptr;
    }
    return &*it;
  }
  void fail(const char* k, const char* expected, const Json& v) {
    std::string shown = v.dump();
    if (shown.size() > 40) shown = shown.substr(0, 40) + "...";
    status = Status::error(std::string("field '") + k + "': " + shown + " (expected " + expected + ")");
  }
  void number(const char* k, double& out, bool required = true, bool non_negative = true) {
    const Json* v = get(k, required);
    if (!v) return;
    if (!v->is_number() || (non_negative && v->get<double>() < 0)) return fail(k, non_negative ? "a number >= 0" : "a number", *v);
    out = v->get<double>();
  }
  template <typename I>
  void integer(const char* k, I& out, bool required = true) {
    const Json* v = get(k, required);
    if (!v) return;
    if (!v->is_number_integer() || v->get<int64_t>() < 0) return fail(k, "an integer >= 0", *v);
    out = v->get<I>();
  }
  void string(const char* k, std::string& out, bool required = true) {
    const Json* v = get(k, required);
    if (!v) return;
    if (!v->is_string()) return fail(k, "a string", *v);
    out = v->get<std::string>();
  }
  void boolean(const char* k, bool& out) {
    const Json* v = get(k, true);
    if (!v) return;
    if (!v->is_boolean()) return fail(k, "true or false", *v);
    out = v->get<bool>();
  }
  void numbers(const char* k, std::vector<double>& out, bool required = true) {
    const Json* v = get(k, required);
    if (!v) return;
    if (!v->is_array()) return fail(k, "an array of numbers", *v);
    out.clear();
    for (const auto& x : *v) {
      if (!x.is_number() || x.get<double>() < 0) return fail(k, "an array of numbers >= 0", *v);
      out.push_back(x.get<double>());
    }
  }
  void counts(const Json& o, const char* k, std::vector<int64_t>& out) {
    if (!status) return;
    auto it = o.find(k);
    if (it == o.end() || !it->is_array()) return fail(k, "an array of counts", it == o.end() ? Json() : *it);
    out.clear();
    for (const auto& x : *it) {
      if (!x.is_number_integer() || x.get<int64_t>() < 0) return fail(k, "an array of counts >= 0", *it);
      out.push_back(x.get<int64_t>());
    }
  }
  void stage_map(const char* k, std::map<std::string, double>& out) {
    const Json* v = get(k, false);
    if (!v) return;
    if (!v->is_object()) return fail(k, "an object of stage: ms", *v);
    for (auto& [name, x] : v->items()) {
      if (!x.is_number() || x.get<double>() < 0) return fail(k, "an object of stage: ms >= 0", *v);
      out[name] = x.get<double>();
    }
  }
};

}  // namespace

Result<GameRecord> record_from_json(const Json& j) {
  if (!j.is_object()) return Status::error("not a JSON object (expected one object per line)");
  GameRecord r;
  Reader rd{j, Status::ok()};
  rd.integer("seed", r.seed);
  rd.string("game", r.game);
  rd.string("player", r.player);
  rd.string("mode", r.mode);
  rd.number("latency_ms", r.latency_ms, false);
  rd.number("score", r.score, true, false);
  rd.number("distance_m", r.distance_m);
  rd.integer("frames", r.frames);
  rd.number("game_seconds", r.game_seconds);
  rd.string("cause", r.cause);
  rd.boolean("truncated", r.truncated);
  rd.numbers("press_ms", r.press_ms);
  rd.integer("obstacle_hits", r.obstacle_hits, false);
  if (rd.status && j.contains("runs")) {
    const Json& runs = j["runs"];
    if (!runs.is_array()) return Status::error("field 'runs': " + runs.dump() + " (expected an array of {score, cause, seconds})");
    for (const auto& u : runs) {
      if (!u.is_object()) return Status::error("field 'runs': " + u.dump() + " (expected an object {score, cause, seconds})");
      RunRecord run;
      Reader ur{u, Status::ok()};
      ur.number("score", run.score, true, false);
      ur.string("cause", run.cause);
      ur.number("seconds", run.seconds);
      if (!ur.status) return Status::error("runs: " + ur.status.message());
      r.runs.push_back(run);
    }
  }
  if (rd.status && j.contains("agent_ms_median")) {
    r.has_agent = true;
    rd.integer("agent_steps", r.agent_steps);
    rd.number("agent_ms_median", r.agent_ms_median);
    rd.number("agent_ms_p99", r.agent_ms_p99);
    rd.number("agent_ms_mean", r.agent_ms_mean);
    rd.stage_map("stage_ms_median", r.stage_ms_median);
    rd.stage_map("stage_ms_p99", r.stage_ms_p99);
  }
  if (rd.status && j.contains("perception")) {
    const Json& p = j["perception"];
    if (!p.is_object()) return Status::error("field 'perception': not an object (expected frames, classes, counts)");
    r.has_perception = true;
    PerceptionTally& t = r.perception;
    std::vector<std::string> names;
    if (!p.contains("classes") || !p["classes"].is_array())
      return Status::error("field 'perception.classes' missing (expected an array of class names)");
    for (const auto& c : p["classes"]) {
      if (!c.is_string()) return Status::error("field 'perception.classes': " + c.dump() + " (expected a string)");
      names.push_back(c.get<std::string>());
    }
    t.init(names);
    rd.counts(p, "present", t.present);
    rd.counts(p, "found", t.found);
    rd.counts(p, "false_positives", t.false_positives);
    if (rd.status && (t.present.size() != names.size() || t.found.size() != names.size() ||
                      t.false_positives.size() != names.size()))
      return Status::error("field 'perception': count arrays of different lengths (expected one count per class)");
    Reader pr{p, Status::ok()};
    pr.integer("frames", t.frames);
    if (p.contains("speed_hist")) {
      pr.integer("speed_n", t.speed_n);
      pr.number("speed_abs_sum", t.speed_abs_sum);
      pr.integer("speed_within_50", t.speed_within_50);
      pr.counts(p, "speed_hist", t.speed_hist);
      if (pr.status && t.speed_hist.size() != PerceptionTally::kSpeedBins + 2)
        return Status::error("field 'perception.speed_hist': " + std::to_string(t.speed_hist.size()) +
                             " bins (expected " + std::to_string(PerceptionTally::kSpeedBins + 2) + ")");
    }
    if (!pr.status) return Status::error("perception: " + pr.status.message());
  }
  if (!rd.status) return rd.status;
  if (!r.truncated && r.cause.empty()) return Status::error("field 'cause': \"\" (expected a cause of death or truncated)");
  return r;
}

// ---- files -------------------------------------------------------------------

Result<LoadedRecords> load_results(const std::vector<std::string>& paths) {
  if (paths.empty()) return Status::error("results: no files given (expected one or more .jsonl files)");
  LoadedRecords out;
  struct Where { std::string file; int64_t line; };
  std::map<uint64_t, Where> seen;
  const GameRecord* first = nullptr;
  Where first_at;
  std::vector<std::pair<GameRecord, Where>> all;
  for (const auto& path : paths) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return Status::error("results: cannot open '" + path + "' (expected a readable .jsonl file)");
    out.files.push_back(path);
    std::string line;
    int64_t n = 0;
    while (std::getline(in, line)) {
      ++n;
      bool complete = !in.eof();  // getline stopped at a newline, not at the end of the file
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;  // blank: nothing to lose
      Json j = Json::parse(line, nullptr, false);
      if (j.is_discarded()) {
        out.skipped.push_back({path, n, complete ? "not valid JSON (skipped)"
                                                 : "truncated line, no newline at the end of the file (skipped)"});
        continue;
      }
      auto r = record_from_json(j);
      if (!r) {
        out.skipped.push_back({path, n, r.message() + " (skipped)"});
        continue;
      }
      all.emplace_back(std::move(r.value()), Where{path, n});
    }
  }
  for (auto& [r, at] : all) {
    if (auto it = seen.find(r.seed); it != seen.end())
      return Status::error("results: duplicate seed " + std::to_string(r.seed) + " at " + at.file + ":" +
                           std::to_string(at.line) + " (first at " + it->second.file + ":" +
                           std::to_string(it->second.line) + "; expected each seed once, e.g. disjoint shards)");
    seen[r.seed] = at;
    if (!first) {
      first = &r;
      first_at = at;
      continue;
    }
    auto differ = [&](const char* what, const std::string& a, const std::string& b) -> Status {
      if (a == b) return Status::ok();
      return Status::error(std::string("results: ") + what + " '" + b + "' at " + at.file + ":" + std::to_string(at.line) +
                           " differs from '" + a + "' at " + first_at.file + ":" + std::to_string(first_at.line) +
                           " (expected one " + what + " per report)");
    };
    if (Status s = differ("game", first->game, r.game); !s) return s;
    if (Status s = differ("player", first->player, r.player); !s) return s;
    if (Status s = differ("mode", first->mode, r.mode); !s) return s;
  }
  for (auto& [r, at] : all) out.records.push_back(std::move(r));
  std::sort(out.records.begin(), out.records.end(), [](auto& a, auto& b) { return a.seed < b.seed; });
  if (out.records.empty())
    return Status::error("results: no valid lines in " + std::to_string(paths.size()) + " file(s)" +
                         (out.skipped.empty() ? "" : ", first problem " + out.skipped.front().to_string()) +
                         " (expected lines written by star-rt eval)");
  return out;
}

// ---- statistics ----------------------------------------------------------------

namespace {

double mean_of(const std::vector<double>& v) {
  if (v.empty()) return 0;
  double s = 0;
  for (double x : v) s += x;
  return s / v.size();
}

// A bin width of 1, 2 or 5 x 10^k that splits [0, hi] into about `target` bins.
double nice_width(double hi, int target) {
  if (hi <= 0) return 1;
  double raw = hi / target;
  double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

Json histogram(const std::vector<double>& v, double width, double lo = 0) {
  double hi = lo;
  for (double x : v) hi = std::max(hi, x);
  int n = std::max(1, static_cast<int>(std::floor((hi - lo) / width)) + 1);
  std::vector<int64_t> counts(n, 0);
  for (double x : v) counts[std::clamp(static_cast<int>(std::floor((x - lo) / width)), 0, n - 1)]++;
  std::vector<double> edges(n + 1);
  for (int i = 0; i <= n; ++i) edges[i] = lo + i * width;
  return Json{{"edges", edges}, {"counts", counts}};
}

// The paper's Table 1 order, then any other stage the agent reports.
std::vector<std::string> stage_order(const std::set<std::string>& present) {
  std::vector<std::string> order;
  for (const char* s : {"prep", "foveate", "lines", "saliency", "maxima", "classify", "cluster", "executive"})
    if (present.count(s)) order.push_back(s);
  for (const auto& s : present)
    if (s != "total" && std::find(order.begin(), order.end(), s) == order.end()) order.push_back(s);
  if (present.count("total")) order.push_back("total");
  return order;
}

}  // namespace

Json summarize(const std::vector<GameRecord>& records) {
  Json j;
  std::vector<double> d, agent_med, agent_p99, presses, hits;
  std::map<std::string, int64_t> causes;
  int64_t truncated = 0;
  double hit_km = 0;
  for (const auto& r : records) {
    d.push_back(r.distance_m);
    if (r.obstacle_hits >= 0) {
      hits.push_back(static_cast<double>(r.obstacle_hits));
      hit_km += r.distance_m / 1000;
    }
    causes[r.cause]++;
    truncated += r.truncated;
    if (r.has_agent) {
      agent_med.push_back(r.agent_ms_median);
      agent_p99.push_back(r.agent_ms_p99);
    }
    presses.insert(presses.end(), r.press_ms.begin(), r.press_ms.end());
  }
  j["games"] = records.size();
  if (!records.empty()) {
    j["game"] = records.front().game;
    j["player"] = records.front().player;
    j["mode"] = records.front().mode;
    j["seed_first"] = records.front().seed;
    j["seed_last"] = records.back().seed;
  }
  j["distance_mean_m"] = mean_of(d);
  j["distance_median_m"] = median_of(d);
  j["distance_min_m"] = d.empty() ? 0 : *std::min_element(d.begin(), d.end());
  j["distance_max_m"] = d.empty() ? 0 : *std::max_element(d.begin(), d.end());
  j["causes"] = causes;
  j["truncated"] = truncated;
  j["presses"] = presses.size();
  j["press_ms_mean"] = mean_of(presses);
  j["press_ms_median"] = median_of(presses);
  if (!hits.empty()) {
    // Obstacles run into (rooftop: crates): per game, and per km run in those games.
    const double total = std::accumulate(hits.begin(), hits.end(), 0.0);
    j["obstacle_hits_mean"] = total / static_cast<double>(hits.size());
    j["obstacle_hits_per_km"] = hit_km > 0 ? total / hit_km : 0.0;
  }
  // Games with several runs (unicorn's wishes): the game's score is their sum,
  // and the bars are set both per game and per run.
  std::vector<double> game_scores, run_scores;
  std::map<std::string, int64_t> run_causes;
  for (const auto& r : records) {
    if (r.runs.empty()) continue;
    game_scores.push_back(r.score);
    for (const auto& u : r.runs) {
      run_scores.push_back(u.score);
      run_causes[u.cause]++;
    }
  }
  if (!run_scores.empty()) {
    j["score_mean"] = mean_of(game_scores);
    j["score_median"] = median_of(game_scores);
    j["score_max"] = *std::max_element(game_scores.begin(), game_scores.end());
    j["runs"] = run_scores.size();
    j["run_score_mean"] = mean_of(run_scores);
    j["run_score_max"] = *std::max_element(run_scores.begin(), run_scores.end());
    j["run_causes"] = run_causes;
  }
  if (!agent_med.empty()) {
    // Over games: the median of each game's median, and of each game's p99.
    j["agent_ms_median"] = median_of(agent_med);
    j["agent_ms_p99"] = median_of(agent_p99);
    j["agent_ms_p99_worst_game"] = *std::max_element(agent_p99.begin(), agent_p99.end());
  }
  return j;
}

Result<Json> build_report(const LoadedRecords& loaded, const ReportOptions& options) {
  const auto& rs = loaded.records;
  if (rs.empty()) return Status::error("report: no games (expected at least one results line)");
  Json rep;
  rep["files"] = loaded.files;
  Json skipped = Json::array();
  for (const auto& s : loaded.skipped) skipped.push_back(s.to_string());
  rep["skipped_lines"] = skipped;
  rep["summary"] = summarize(rs);

  std::vector<double> d, presses;
  for (const auto& r : rs) {
    d.push_back(r.distance_m);
    presses.insert(presses.end(), r.press_ms.begin(), r.press_ms.end());
  }
  double dmax = *std::max_element(d.begin(), d.end());
  rep["distance_hist"] = histogram(d, nice_width(dmax, 20));
  rep["distance_hist"]["unit"] = "m";

  Json press;
  press["n"] = presses.size();
  press["mean_ms"] = mean_of(presses);
  press["median_ms"] = median_of(presses);
  press["p99_ms"] = percentile_of(presses, 0.99);
  // Presses last whole 60 Hz ticks (16.7 ms): one bin per tick, centred on it,
  // so that no duration sits on an edge where rounding would pick the bin.
  press["hist"] = histogram(presses, 1000.0 / 60, -500.0 / 60);
  // The paper's reference means (its "Key press duration" figure).
  press["reference_ms"] = Json{{"humans", 180}, {"paper_agent", 92}};
  rep["press"] = press;

  std::map<std::string, int64_t> causes;
  for (const auto& r : rs) causes[r.cause]++;
  std::vector<std::pair<std::string, int64_t>> cv(causes.begin(), causes.end());
  std::stable_sort(cv.begin(), cv.end(), [](auto& a, auto& b) { return a.second > b.second; });
  Json cj = Json::array();
  for (auto& [c, n] : cv) cj.push_back(Json{{"cause", c}, {"count", n}, {"share", double(n) / rs.size()}});
  rep["causes"] = cj;

  // Table 1: per stage, over games, the median of each game's median and of each game's p99.
  std::set<std::string> stages;
  for (const auto& r : rs)
    for (auto& [k, v] : r.stage_ms_median) stages.insert(k);
  Json timing = Json::array();
  for (const auto& s : stage_order(stages)) {
    std::vector<double> med, p99;
    for (const auto& r : rs) {
      if (auto it = r.stage_ms_median.find(s); it != r.stage_ms_median.end()) med.push_back(it->second);
      if (auto it = r.stage_ms_p99.find(s); it != r.stage_ms_p99.end()) p99.push_back(it->second);
    }
    timing.push_back(Json{{"stage", s}, {"median_ms", median_of(med)}, {"p99_ms", median_of(p99)}, {"games", med.size()}});
  }
  std::vector<double> step_med, step_p99;
  for (const auto& r : rs)
    if (r.has_agent) {
      step_med.push_back(r.agent_ms_median);
      step_p99.push_back(r.agent_ms_p99);
    }
  if (!step_med.empty())
    timing.push_back(Json{{"stage", "step (runner-measured)"}, {"median_ms", median_of(step_med)},
                          {"p99_ms", median_of(step_p99)}, {"games", step_med.size()}});
  if (!timing.empty()) rep["timing"] = timing;

  PerceptionTally all;
  bool any = false;
  for (const auto& r : rs)
    if (r.has_perception) {
      if (any && r.perception.classes != all.classes)
        return Status::error("results: seed " + std::to_string(r.seed) +
                             " has other perception classes (expected the same classifier in every game)");
      all.merge(r.perception);
      any = true;
    }
  if (any && all.has_detection()) {
    Json det = Json::array();
    for (size_t i = 0; i < all.classes.size(); ++i) {
      if (all.present[i] == 0 && all.false_positives[i] == 0) continue;
      det.push_back(Json{{"class", all.classes[i]},
                         {"present", all.present[i]},
                         {"found", all.found[i]},
                         {"rate", all.present[i] ? double(all.found[i]) / all.present[i] : 0.0},
                         {"false_positives", all.false_positives[i]},
                         {"false_positives_per_frame", double(all.false_positives[i]) / all.frames}});
    }
    rep["detection"] = Json{{"frames", all.frames}, {"classes", det}};
  }
  if (any && all.has_speed()) {
    std::vector<double> edges;
    for (int i = 0; i <= PerceptionTally::kSpeedBins; ++i)
      edges.push_back(-PerceptionTally::kSpeedRangePxS + i * PerceptionTally::kSpeedBinPxS);
    std::vector<int64_t> inner(all.speed_hist.begin() + 1, all.speed_hist.end() - 1);
    rep["speed_error"] = Json{{"n", all.speed_n},
                              {"mean_abs_px_s", all.speed_abs_sum / all.speed_n},
                              {"within_50_share", double(all.speed_within_50) / all.speed_n},
                              {"edges", edges},
                              {"counts", inner},
                              {"below_range", all.speed_hist.front()},
                              {"above_range", all.speed_hist.back()}};
  }

  if (!options.jump_model_path.empty() && std::filesystem::exists(options.jump_model_path)) {
    auto m = executive::load_jump_model(options.jump_model_path);
    if (!m) return m.status();
    Json jm;
    jm["path"] = options.jump_model_path;
    jm["params"] = m->to_json();
    std::vector<double> hold, apex, quad;
    const auto& c = m->height_vs_press;
    for (int i = 0; i <= 42; ++i) {
      double h = m->press_cap_s * i / 42.0;
      hold.push_back(h);
      apex.push_back(m->apex(h));
      quad.push_back(c[0] + c[1] * h + c[2] * h * h);
    }
    jm["apex_curve"] = Json{{"hold_s", hold}, {"model_apex_px", apex}, {"quadratic_apex_px", quad}};
    Json traj = Json::array();
    for (double h : {0.05, 0.1, 0.2, m->press_cap_s}) {
      std::vector<double> t, y;
      for (int i = 0; i <= 90; ++i) {
        double ti = i / 60.0;
        double yi = m->height(ti, h);
        if (yi < -40) break;
        t.push_back(ti);
        y.push_back(yi);
      }
      traj.push_back(Json{{"hold_s", h}, {"t_s", t}, {"height_px", y}});
    }
    jm["trajectories"] = traj;
    // The logged jumps it was fitted on (next to the model), as measured apex vs effective hold.
    std::string samples = options.jump_model_path;
    if (auto dot = samples.rfind(".json"); dot != std::string::npos) samples.replace(dot, 5, ".samples.csv");
    std::ifstream in(samples);
    if (in) {
      std::map<long, std::array<double, 3>> jumps;  // id -> apex, speed, press
      std::string line;
      std::getline(in, line);  // header: jump,t_s,height_px,key,speed_px_s,press_s
      while (std::getline(in, line)) {
        long id;
        double t, h, key, v, p;
        if (std::sscanf(line.c_str(), "%ld,%lf,%lf,%lf,%lf,%lf", &id, &t, &h, &key, &v, &p) != 6) continue;
        auto [it, fresh] = jumps.try_emplace(id, std::array<double, 3>{h, v, p});
        if (!fresh) it->second[0] = std::max(it->second[0], h);
      }
      std::vector<double> eh, ap;
      for (auto& [id, a] : jumps) {
        eh.push_back(m->effective_hold(a[2], a[1]));
        ap.push_back(a[0]);
      }
      jm["samples"] = Json{{"path", samples}, {"effective_hold_s", eh}, {"apex_px", ap}};
    }
    rep["jump_model"] = jm;
  }
  return rep;
}

// ---- report files --------------------------------------------------------------

namespace {

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string fmt(double v, int decimals = 1) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

// The report's content as (kind, text) blocks, rendered into Markdown or HTML.
struct Block {
  enum Kind { Heading, Para, Table, Image } kind;
  std::string text;                               // heading, paragraph, image file
  std::vector<std::vector<std::string>> rows;     // table: first row is the header
};

std::vector<Block> report_blocks(const Json& rep) {
  std::vector<Block> b;
  const Json& s = rep["summary"];
  auto num = [](const Json& v, int dec = 1) { return fmt(v.get<double>(), dec); };
  const std::string player = s.value("player", std::string("?"));
  // A section without data says why, so that a missing figure is never silent.
  auto not_perceived = [&](const std::string& what) {
    return "Not measured: these results carry no " + what + " (the perception probe scores the star-rt pixel " +
           "agent against the ground truth; player " + player + " has none).";
  };
  b.push_back({Block::Heading, "STAR-RT evaluation: " + s.value("game", std::string()) + ", player " +
                                   s.value("player", std::string()) + " (" + s.value("mode", std::string()) + ")", {}});
  std::string files;
  for (const auto& f : rep["files"]) files += (files.empty() ? "" : ", ") + f.get<std::string>();
  b.push_back({Block::Para, std::to_string(s["games"].get<int64_t>()) + " games, seeds " +
                                std::to_string(s["seed_first"].get<uint64_t>()) + " to " +
                                std::to_string(s["seed_last"].get<uint64_t>()) + ", from " + files + ".", {}});
  if (!rep["skipped_lines"].empty()) {
    std::string t = "Skipped lines (malformed or truncated):";
    for (const auto& l : rep["skipped_lines"]) t += " " + l.get<std::string>() + ";";
    b.push_back({Block::Para, t, {}});
  }
  b.push_back({Block::Heading, "Distance", {}});
  b.push_back({Block::Table, "", {{"games", "mean m", "median m", "min m", "max m", "truncated"},
                                  {std::to_string(s["games"].get<int64_t>()), num(s["distance_mean_m"]),
                                   num(s["distance_median_m"]), num(s["distance_min_m"]), num(s["distance_max_m"]),
                                   std::to_string(s["truncated"].get<int64_t>())}}});
  b.push_back({Block::Image, "score_hist.png", {}});
  b.push_back({Block::Heading, "Key-press durations", {}});
  const Json& p = rep["press"];
  b.push_back({Block::Para, std::to_string(p["n"].get<int64_t>()) + " presses, mean " + num(p["mean_ms"]) +
                                " ms, median " + num(p["median_ms"]) + " ms, p99 " + num(p["p99_ms"]) +
                                " ms (the paper: humans 180 ms, its agent 92 ms on average).", {}});
  b.push_back({Block::Image, "press_hist.png", {}});
  if (rep.contains("timing")) {
    b.push_back({Block::Heading, "Per-stage timing (the paper's Table 1)", {}});
    Block t{Block::Table, "", {{"stage", "median ms", "p99 ms"}}};
    for (const auto& r : rep["timing"])
      t.rows.push_back({r["stage"].get<std::string>(), num(r["median_ms"], 3), num(r["p99_ms"], 3)});
    b.push_back(t);
    b.push_back({Block::Para, "Over games: the median of each game's median and of each game's p99.", {}});
    b.push_back({Block::Image, "timing.png", {}});
  } else {
    b.push_back({Block::Heading, "Per-stage timing (the paper's Table 1)", {}});
    b.push_back({Block::Para, "Not measured: these results carry no agent timings (player " + player +
                                  " reads no pixels).", {}});
  }
  if (rep.contains("detection")) {
    b.push_back({Block::Heading, "Detection rates", {}});
    Block t{Block::Table, "", {{"class", "present", "found", "rate", "false positives / frame"}}};
    for (const auto& r : rep["detection"]["classes"])
      t.rows.push_back({r["class"].get<std::string>(), std::to_string(r["present"].get<int64_t>()),
                        std::to_string(r["found"].get<int64_t>()), num(r["rate"], 3),
                        num(r["false_positives_per_frame"], 3)});
    b.push_back(t);
    b.push_back({Block::Para, "Over " + std::to_string(rep["detection"]["frames"].get<int64_t>()) + " agent frames.", {}});
    b.push_back({Block::Image, "detection.png", {}});
  } else {
    b.push_back({Block::Heading, "Detection rates", {}});
    b.push_back({Block::Para, not_perceived("detection counts"), {}});
  }
  if (rep.contains("speed_error")) {
    const Json& e = rep["speed_error"];
    b.push_back({Block::Heading, "Speed estimation error", {}});
    b.push_back({Block::Para, std::to_string(e["n"].get<int64_t>()) + " estimates, mean |error| " +
                                  num(e["mean_abs_px_s"]) + " px/s, " + num(e["within_50_share"].get<double>() * 100) +
                                  "% within +-50 px/s (the paper's bound).", {}});
    b.push_back({Block::Image, "speed_error.png", {}});
  } else {
    b.push_back({Block::Heading, "Speed estimation error", {}});
    b.push_back({Block::Para, not_perceived("scroll-speed estimates"), {}});
  }
  b.push_back({Block::Heading, "Causes of death", {}});
  Block c{Block::Table, "", {{"cause", "games", "share"}}};
  for (const auto& r : rep["causes"])
    c.rows.push_back({r["cause"].get<std::string>(), std::to_string(r["count"].get<int64_t>()),
                      fmt(r["share"].get<double>() * 100, 1) + "%"});
  b.push_back(c);
  b.push_back({Block::Image, "causes.png", {}});
  if (rep.contains("jump_model")) {
    const Json& jm = rep["jump_model"];
    b.push_back({Block::Heading, "Jump model", {}});
    b.push_back({Block::Para, "From " + jm["path"].get<std::string>() + ".", {}});
    Block t{Block::Table, "", {{"parameter", "value"}}};
    for (auto& [k, v] : jm["params"].items())
      t.rows.push_back({k, v.is_number() ? fmt(v.get<double>(), 4) : v.dump()});
    b.push_back(t);
    b.push_back({Block::Image, "jump_model.png", {}});
  } else {
    b.push_back({Block::Heading, "Jump model", {}});
    b.push_back({Block::Para, "Not shown: no jump model file (pass --jump-model, or train one with star-rt train jumps).", {}});
  }
  return b;
}

std::string html_escape(const std::string& s) {
  std::string o;
  for (char ch : s) {
    if (ch == '<') o += "&lt;";
    else if (ch == '>') o += "&gt;";
    else if (ch == '&') o += "&amp;";
    else o += ch;
  }
  return o;
}

std::string to_markdown(const std::vector<Block>& blocks) {
  std::ostringstream o;
  bool first = true;
  for (const auto& b : blocks) {
    switch (b.kind) {
      case Block::Heading: o << (first ? "# " : "## ") << b.text << "\n\n"; break;
      case Block::Para: o << b.text << "\n\n"; break;
      case Block::Image: o << "![" << b.text << "](" << b.text << ")\n\n"; break;
      case Block::Table:
        for (size_t r = 0; r < b.rows.size(); ++r) {
          o << "|";
          for (const auto& c : b.rows[r]) o << " " << c << " |";
          o << "\n";
          if (r == 0) {
            o << "|";
            for (size_t i = 0; i < b.rows[r].size(); ++i) o << (i == 0 ? " --- |" : " ---: |");
            o << "\n";
          }
        }
        o << "\n";
        break;
    }
    first = false;
  }
  return o.str();
}

std::string to_html(const std::vector<Block>& blocks) {
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>STAR-RT evaluation</title>\n"
       "<style>body{font-family:sans-serif;max-width:60em;margin:2em auto}table{border-collapse:collapse}"
       "td,th{border:1px solid #ccc;padding:2px 8px;text-align:right}td:first-child{text-align:left}"
       "img{max-width:100%}</style></head><body>\n";
  bool first = true;
  for (const auto& b : blocks) {
    switch (b.kind) {
      case Block::Heading: o << (first ? "<h1>" : "<h2>") << html_escape(b.text) << (first ? "</h1>\n" : "</h2>\n"); break;
      case Block::Para: o << "<p>" << html_escape(b.text) << "</p>\n"; break;
      case Block::Image: o << "<p><img src=\"" << b.text << "\" alt=\"" << b.text << "\"></p>\n"; break;
      case Block::Table:
        o << "<table>\n";
        for (size_t r = 0; r < b.rows.size(); ++r) {
          o << "<tr>";
          for (const auto& c : b.rows[r]) o << (r ? "<td>" : "<th>") << html_escape(c) << (r ? "</td>" : "</th>");
          o << "</tr>\n";
        }
        o << "</table>\n";
        break;
    }
    first = false;
  }
  o << "</body></html>\n";
  return o.str();
}

Status write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  if (!f) return Status::error("report: cannot write '" + path + "' (expected a writable folder)");
  f << text;
  return f ? Status::ok() : Status::error("report: writing '" + path + "' failed (expected free disk space)");
}

}  // namespace

Status write_report(const Json& report, const std::string& dir, const std::string& script) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Status::error("--out: cannot create '" + dir + "': " + ec.message() + " (expected a writable folder)");
  if (!std::filesystem::exists(script))
    return Status::error("report: plot script '" + script + "' not found (expected tools/report.py of the source tree, or pass --script)");
  const std::string stats = (std::filesystem::path(dir) / "stats.json").string();
  if (Status s = write_text(stats, report.dump(1) + "\n"); !s) return s;
  // The system Python has matplotlib (Debian python3-matplotlib); a user's
  // pyenv or venv first on PATH may not. $STAR_RT_PYTHON overrides both.
  std::string python = "python3";
  if (const char* env = std::getenv("STAR_RT_PYTHON"); env && *env) python = env;
  else if (access("/usr/bin/python3", X_OK) == 0) python = "/usr/bin/python3";
  const std::string cmd = shell_quote(python) + " " + shell_quote(script) + " " + shell_quote(stats) + " " + shell_quote(dir) + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return Status::error("report: cannot run python3 (expected python3 with matplotlib: python3-matplotlib)");
  std::string output;
  char buf[512];
  while (std::fgets(buf, sizeof buf, pipe)) output += buf;
  int rc = pclose(pipe);
  int code = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  if (code == 127) return Status::error("report: " + python + " not found (expected python3 with matplotlib: apt-get install python3-matplotlib)");
  if (code != 0) {
    while (!output.empty() && (output.back() == '\n' || output.back() == '\r')) output.pop_back();
    std::string last = output.substr(output.rfind('\n') == std::string::npos ? 0 : output.rfind('\n') + 1);
    return Status::error("report: " + script + " failed (exit " + std::to_string(code) + "): " + last);
  }
  const auto blocks = report_blocks(report);
  for (const auto& b : blocks)
    if (b.kind == Block::Image && !std::filesystem::exists(std::filesystem::path(dir) / b.text))
      return Status::error("report: " + script + " did not write '" + b.text + "' (expected every figure of the report)");
  if (Status s = write_text((std::filesystem::path(dir) / "report.md").string(), to_markdown(blocks)); !s) return s;
  return write_text((std::filesystem::path(dir) / "report.html").string(), to_html(blocks));
}

}  // namespace star::run
