// star-rt train classifier: trains the patch CNN on collected patches.
#include <memory>

#include "cli/command.h"
#include "tools/train_classifier.h"

namespace {
struct Options {
  star::tools::TrainClassifierOptions train;
  bool json = false;
};

void reg(CLI::App& root, star::cli::Action& run) {
  auto opt = std::make_shared<Options>();
  auto* group = star::cli::group(root, "train", "train models from our own data");
  auto* cmd = group->add_subcommand("classifier", "train the patch CNN; prints held-out accuracy");
  cmd->add_option("--game", opt->train.game, "game")->default_val("rooftop");
  cmd->add_option("--data", opt->train.data_dir, "patch directory, or several comma-separated (default out/patches/<game>)");
  cmd->add_option("--out", opt->train.out_path, "model file (default data/models/<game>/classifier.bin)");
  cmd->add_option("--epochs", opt->train.epochs, "epochs")->default_val(opt->train.epochs);
  cmd->add_option("--batch", opt->train.batch_size, "batch size")->default_val(opt->train.batch_size);
  cmd->add_option("--lr", opt->train.learning_rate, "Adam learning rate")->default_val(opt->train.learning_rate);
  cmd->add_option("--conv1-maps", opt->train.conv1_maps, "feature maps of the first convolution")
      ->default_val(opt->train.conv1_maps);
  cmd->add_option("--conv2-maps", opt->train.conv2_maps, "feature maps of the second convolution")
      ->default_val(opt->train.conv2_maps);
  cmd->add_option("--lr-final", opt->train.lr_final_fraction,
                  "cosine decay of the learning rate to this share of it by the last epoch (1: constant)")
      ->default_val(opt->train.lr_final_fraction);
  cmd->add_option("--seed", opt->train.seed, "seed (init, shuffling, held-out split)")->default_val(1);
  cmd->add_option("--heldout", opt->train.heldout_fraction, "share of game seeds held out")
      ->default_val(opt->train.heldout_fraction);
  cmd->add_flag("--quiet", [opt](int64_t) { opt->train.progress = false; }, "no progress bar");
  cmd->add_flag("--json", opt->json, "machine-readable output");
  cmd->callback([&run, opt] {
    run = [opt]() -> star::Status {
      auto r = star::tools::train_classifier(opt->train);
      if (!r) return r.status();
      star::cli::print_result(r.value(), opt->json);
      return star::Status::ok();
    };
  });
}
STAR_REGISTER_COMMAND("train_classifier", reg);
}  // namespace
