// Subcommands register themselves here, one file each (cmd_*.cpp), so that the
// CLI stays thin: parse flags, call the layer, print text or --json.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "core/json.h"
#include "core/status.h"

namespace star::cli {

// A command's body runs after parsing; a failed Status becomes one line on
// stderr ("star-rt: <message>") and exit code 1.
using Action = std::function<Status()>;
// Called once with the root app; adds its subcommand and returns its action
// slot, which CLI11's callback fills.
using Registrar = std::function<void(CLI::App& root, Action& run)>;

struct Registration {
  Registration(const char* name, Registrar r);
};
std::vector<std::pair<std::string, Registrar>>& registrars();

// Returns the subcommand `name` of `parent`, adding it on first use: groups
// such as "bench", "train" and "collect" gather sub-subcommands from several files.
CLI::App* group(CLI::App& parent, const std::string& name, const std::string& description);

// Prints a figure set either as JSON (one object on stdout) or as "key: value" lines.
void print_result(const Json& j, bool as_json);

}  // namespace star::cli

#define STAR_CLI_CONCAT2(a, b) a##b
#define STAR_CLI_CONCAT(a, b) STAR_CLI_CONCAT2(a, b)
#define STAR_REGISTER_COMMAND(name, fn) \
  static ::star::cli::Registration STAR_CLI_CONCAT(star_reg_, __LINE__)(name, fn)
