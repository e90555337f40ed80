// star-rt: the one binary. Each subcommand lives in its own cmd_*.cpp.
#include <algorithm>
#include <cstdio>
#include <iostream>

#include "cli/command.h"

namespace star::cli {

std::vector<std::pair<std::string, Registrar>>& registrars() {
  static std::vector<std::pair<std::string, Registrar>> r;
  return r;
}

Registration::Registration(const char* name, Registrar r) { registrars().emplace_back(name, std::move(r)); }

CLI::App* group(CLI::App& parent, const std::string& name, const std::string& description) {
  for (auto* sub : parent.get_subcommands([](CLI::App*) { return true; }))
    if (sub->get_name() == name) return sub;
  auto* g = parent.add_subcommand(name, description);
  g->require_subcommand(1);
  return g;
}

void print_result(const Json& j, bool as_json) {
  if (as_json) {
    std::cout << j.dump() << std::endl;
    return;
  }
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (it->is_string()) std::cout << it.key() << ": " << it->get<std::string>() << "\n";
    else std::cout << it.key() << ": " << it->dump() << "\n";
  }
  std::cout.flush();
}

}  // namespace star::cli

int main(int argc, char** argv) {
  using namespace star::cli;
  CLI::App app{"STAR-RT: plays real-time games from pixels with the STAR attention model"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "all subcommands' help");
  Action action;
  // Stable order, whatever the link order of the cmd files.
  auto regs = registrars();
  std::sort(regs.begin(), regs.end(), [](auto& a, auto& b) { return a.first < b.first; });
  for (auto& [name, reg] : regs) reg(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One clear line naming the bad input, then a pointer to --help.
    std::fprintf(stderr, "star-rt: %s (see star-rt --help)\n", e.what());
    return 2;
  }
  if (!action) {
    std::fprintf(stderr, "star-rt: no command ran (see star-rt --help)\n");
    return 2;
  }
  star::Status s;
  try {
    s = action();
  } catch (const std::exception& e) {
    s = star::Status::error(std::string("internal error: ") + e.what());
  }
  if (!s.is_ok()) {
    std::fprintf(stderr, "star-rt: %s\n", s.message().c_str());
    return 1;
  }
  return 0;
}
