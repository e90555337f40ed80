// star-rt train jumps --game rooftop: learns the jump model from logged jumps,
// writes data/models/<game>/jump_model.json (+ .samples.csv) and plots the
// trajectories and the fit (tools/plot_jumps.py) to docs/jump-model.png.
#include <cstdlib>
#include <memory>

#include "cli/command.h"
#include "tools/train_jumps.h"

namespace {

struct Options {
  star::tools::TrainJumpsDef def;
  std::string out;
  std::string plot = "docs/jump-model.png";
  bool no_plot = false;
  bool json = false;
};

void reg(CLI::App& root, star::cli::Action& run) {
  auto* train = star::cli::group(root, "train", "train the learned parts (classifier, ICA basis, jump model)");
  auto opt = std::make_shared<Options>();
  auto* cmd = train->add_subcommand("jumps", "learn the jump model from logged jumps on flat ground");
  cmd->add_option("--game", opt->def.game, "game")->capture_default_str();
  cmd->add_option("--jumps", opt->def.jumps, "jumps to log")->capture_default_str();
  cmd->add_option("--seed", opt->def.seed, "seed of speeds and press durations")->capture_default_str();
  cmd->add_option("--out", opt->out, "model file (default data/models/<game>/jump_model.json)");
  cmd->add_option("--plot", opt->plot, "PNG of trajectories and fit")->capture_default_str();
  cmd->add_flag("--no-plot", opt->no_plot, "skip the plot");
  cmd->add_flag("--json", opt->json, "machine-readable output");
  cmd->callback([&run, opt] {
    run = [opt]() -> star::Status {
      auto r = star::tools::train_jumps(opt->def);
      if (!r) return r.status();
      const std::string out = opt->out.empty() ? "data/models/" + opt->def.game + "/jump_model.json" : opt->out;
      star::Status s = star::executive::save_jump_model(r->model, out);
      if (!s) return s;
      std::string csv = out;
      if (csv.size() > 5 && csv.substr(csv.size() - 5) == ".json") csv.resize(csv.size() - 5);
      csv += ".samples.csv";
      if (!(s = star::tools::write_jump_samples_csv(r->samples, csv))) return s;
      if (!opt->no_plot) {
        // The system Python has matplotlib (Debian python3-matplotlib); a user's pyenv may not.
        const std::string py = std::system("test -x /usr/bin/python3") == 0 ? "/usr/bin/python3" : "python3";
        const std::string cmdline = py + " tools/plot_jumps.py '" + csv + "' '" + out + "' '" + opt->plot + "'";
        if (std::system(cmdline.c_str()) != 0)
          return star::Status::error("train jumps: plotting failed: " + cmdline + " (expected python3 with matplotlib)");
      }
      star::Json j = r->model.to_json();
      j["model"] = out;
      j["samples_csv"] = csv;
      if (!opt->no_plot) j["plot"] = opt->plot;
      star::cli::print_result(j, opt->json);
      return star::Status::ok();
    };
  });
}
STAR_REGISTER_COMMAND("train_jumps", reg);

}  // namespace
