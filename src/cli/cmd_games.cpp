// star-rt games: lists the games this build knows. The model for a command:
// options in a shared struct, the body in an Action that returns a Status.
#include <memory>

#include "cli/command.h"
#include "games/game.h"

namespace {
struct Options {
  bool json = false;
};

void reg(CLI::App& root, star::cli::Action& run) {
  auto opt = std::make_shared<Options>();
  auto* cmd = root.add_subcommand("games", "list the games this build knows");
  cmd->add_flag("--json", opt->json, "machine-readable output");
  cmd->callback([&run, opt] {
    run = [opt] {
      star::Json j;
      j["games"] = star::game_names();
      star::cli::print_result(j, opt->json);
      return star::Status::ok();
    };
  });
}
STAR_REGISTER_COMMAND("games", reg);
}  // namespace
