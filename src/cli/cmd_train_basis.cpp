// star-rt train basis: learns AIM's ICA basis from frames the game renders.
#include <memory>

#include "cli/command.h"
#include "tools/train_basis.h"

namespace {
struct Options {
  star::tools::TrainBasisOptions train;
  bool json = false;
  bool quiet = false;
};

void reg(CLI::App& root, star::cli::Action& run) {
  auto opt = std::make_shared<Options>();
  auto* group = star::cli::group(root, "train", "train models from our own data");
  auto* cmd = group->add_subcommand("basis", "learn the AIM ICA basis (FastICA) from rendered frames");
  auto& t = opt->train;
  cmd->add_option("--game", t.game, "game")->default_val("rooftop");
  cmd->add_option("--frames", t.frames, "frames rendered (from many seeds)")->default_val(t.frames);
  cmd->add_option("--seed", t.seed, "first game seed; also seeds patch sampling and FastICA")->default_val(t.seed);
  cmd->add_option("--out", t.out_path, "basis file (default data/models/<game>/aim_basis.bin)");
  cmd->add_option("--patch", t.patch, "patch side at the AIM scale (odd)")->default_val(t.patch);
  cmd->add_option("--downscale", t.downscale, "prepared-frame pixels per AIM pixel")->default_val(t.downscale);
  cmd->add_option("--channels", t.channels, "1 = grey, 3 = RGB, 0 = grey if the frames are exactly grey")->default_val(t.channels);
  cmd->add_option("--patches", t.patches, "patches sampled (flat ones excluded)")->default_val(t.patches);
  cmd->add_option("--variance", t.variance_kept, "PCA variance kept before ICA")->default_val(t.variance_kept);
  cmd->add_option("--max-components", t.max_components, "cap on K")->default_val(t.max_components);
  cmd->add_option("--ica-iterations", t.max_iter, "FastICA iteration cap")->default_val(t.max_iter);
  cmd->add_flag("--quiet", opt->quiet, "no progress lines");
  cmd->add_flag("--json", opt->json, "machine-readable output");
  cmd->callback([&run, opt] {
    run = [opt]() -> star::Status {
      opt->train.progress = !opt->quiet;
      auto r = star::tools::train_basis(opt->train);
      if (!r) return r.status();
      star::cli::print_result(r.value(), opt->json);
      return star::Status::ok();
    };
  });
}
STAR_REGISTER_COMMAND("train_basis", reg);
}  // namespace
