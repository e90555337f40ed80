// star-rt collect patches: labelled patches for the patch CNN from seeded games.
#include <cstdio>
#include <memory>

#include "cli/command.h"
#include "run/collect.h"
#include "tools/patch_dataset.h"

namespace {
struct Options {
  star::run::CollectOptions collect;
  std::string out;  // default out/patches/<game>
  std::string seeds;
  bool json = false;
};

star::Status parse_seeds(const std::string& s, star::run::CollectOptions& c) {
  if (s.empty()) return star::Status::ok();
  unsigned a = 0, b = 0;
  char tail = 0;
  if (std::sscanf(s.c_str(), "%u-%u%c", &a, &b, &tail) != 2 || b < a)
    return star::Status::error("--seeds: " + s + " (expected A-B with A <= B, e.g. 1000-1059)");
  c.seed_first = a;
  c.seed_last = b;
  return star::Status::ok();
}

void reg(CLI::App& root, star::cli::Action& run) {
  auto opt = std::make_shared<Options>();
  auto* group = star::cli::group(root, "collect", "collect training data from our games");
  auto* cmd = group->add_subcommand("patches", "labelled 30x30 patches for the patch CNN (from the ground truth)");
  cmd->add_option("--game", opt->collect.game, "game")->default_val("rooftop");
  cmd->add_option("--out", opt->out, "output directory (patches.bin + manifest.json; default out/patches/<game>)");
  cmd->add_option("--seeds", opt->seeds, "game seeds A-B (default 1000-1059)");
  cmd->add_option("--per-class", opt->collect.per_class, "patches wanted per object class")->default_val(6000);
  cmd->add_option("--other", opt->collect.other, "patches wanted of class other")->default_val(18000);
  cmd->add_option("--max-seconds", opt->collect.max_game_seconds, "game seconds per seed at most")->default_val(150);
  cmd->add_option("--player-core", opt->collect.player_core,
                  "label the player only within this fraction of its height of its centre (0: its whole box)")
      ->default_val(0.25)->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--hard-negatives", opt->collect.hard_negative_model,
                  "classifier file: its false detections add clouds of (mostly other) patches");
  cmd->add_option("--basis", opt->collect.basis_path, "AIM basis for the agent's sampling (default data/models/<game>/aim_basis.bin)");
  cmd->add_flag("--scripted", [opt](int64_t) { opt->collect.oracle = false; }, "scripted jumper instead of the oracle");
  cmd->add_flag("--foveated", opt->collect.foveated, "cut patches from the foveated frame (random gaze)");
  cmd->add_flag("--json", opt->json, "machine-readable output");
  cmd->callback([&run, opt] {
    run = [opt]() -> star::Status {
      if (auto s = parse_seeds(opt->seeds, opt->collect); !s) return s;
      if (opt->out.empty()) opt->out = "out/patches/" + opt->collect.game;
      opt->collect.progress = [](int done, int total, const std::vector<int>& counts) {
        std::fprintf(stderr, "\rcollect: game %d/%d, patches", done, total);
        for (int c : counts) std::fprintf(stderr, " %d", c);
        if (done == total) std::fprintf(stderr, "\n");
        std::fflush(stderr);
      };
      auto rep = star::run::collect_patches(opt->collect);
      if (!rep) return rep.status();
      star::Json manifest = rep->stats;
      manifest["game"] = opt->collect.game;
      manifest["class_names"] = rep->class_names;
      if (auto s = star::tools::write_patch_dataset(opt->out, rep->patches, static_cast<int>(rep->class_names.size()),
                                                    manifest);
          !s)
        return s;
      star::Json j = rep->stats;
      j["out"] = opt->out;
      j["patches"] = rep->patches.size();
      star::cli::print_result(j, opt->json);
      return star::Status::ok();
    };
  });
}
STAR_REGISTER_COMMAND("collect_patches", reg);
}  // namespace
