// star-rt perceive: detection rates of the VH on oracle play (the paper's criteria).
#include <cstdio>
#include <memory>

#include "cli/command.h"
#include "run/perceive.h"

namespace {
struct Options {
  star::run::PerceiveOptions perceive;
  bool json = false;
};

void reg(CLI::App& root, star::cli::Action& run) {
  auto opt = std::make_shared<Options>();
  auto* cmd = root.add_subcommand("perceive", "evaluate the feed-forward pass: runner/crate/bomb detection rates");
  cmd->add_option("--game", opt->perceive.game, "game")->default_val("rooftop");
  cmd->add_option("--frames", opt->perceive.frames, "frames to evaluate")->default_val(opt->perceive.frames);
  cmd->add_option("--seed-base", opt->perceive.seed_base, "first game seed (not a training seed)")
      ->default_val(opt->perceive.seed_base);
  cmd->add_option("--stride", opt->perceive.frame_stride, "evaluate every Nth tick")->default_val(opt->perceive.frame_stride);
  cmd->add_option("--attention", opt->perceive.attention,
                  "agent (the STAR-RT agent sees every frame and its detections are scored) or program (the pass "
                  "under a fixed emulation of the rooftop program)")
      ->default_val(opt->perceive.attention);
  cmd->add_option("--player", opt->perceive.player,
                  "with --attention agent, who plays: oracle (the ground truth; the agent's keys are ignored) or agent "
                  "(the STAR-RT agent plays, one tick's latency)")
      ->default_val(opt->perceive.player);
  cmd->add_option("--classifier", opt->perceive.classifier_path, "model file (default data/models/<game>/classifier.bin)");
  cmd->add_option("--verifier", opt->perceive.verifier_path,
                  "the refinement's verifier CNN (default data/models/<game>/verifier.bin if present; none: no verifier)");
  cmd->add_option("--basis", opt->perceive.basis_path, "AIM basis (default data/models/<game>/aim_basis.bin)");
  cmd->add_option("--events", opt->perceive.events_path,
                  "write each miss and false detection as a JSON line to this file (attention agent)");
  cmd->add_flag("--json", opt->json, "machine-readable output");
  cmd->callback([&run, opt] {
    run = [opt]() -> star::Status {
      if (opt->perceive.frame_stride < 1)
        return star::Status::error("--stride: " + std::to_string(opt->perceive.frame_stride) + " (expected >= 1)");
      opt->perceive.progress = [](int done, int total) {
        std::fprintf(stderr, "\rperceive: %d/%d frames", done, total);
        if (done == total) std::fprintf(stderr, "\n");
        std::fflush(stderr);
      };
      if (!opt->perceive.events_path.empty() && opt->perceive.attention != "agent")
        return star::Status::error("--events: needs --attention agent (got " + opt->perceive.attention + ")");
      auto r = star::run::perceive(opt->perceive);
      if (!r) return r.status();
      star::cli::print_result(r.value(), opt->json);
      return star::Status::ok();
    };
  });
}
STAR_REGISTER_COMMAND("perceive", reg);
}  // namespace
