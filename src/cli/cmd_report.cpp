// star-rt report: merges `star-rt eval` results (shards), reports every line it
// had to skip on stderr, and writes DIR/report.md and DIR/report.html with the
// paper's figures redrawn from the data (PNG, via tools/report.py).
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/command.h"
#include "core/paths.h"
#include "run/results.h"

namespace {

struct Options {
  std::vector<std::string> files;
  std::string out;
  std::string script;
  std::string jump_model;
  bool json = false;
};

star::Status report(const Options& o) {
  using namespace star::run;
  auto loaded = load_results(o.files);
  if (!loaded) return loaded.status();
  for (const auto& s : loaded->skipped) std::fprintf(stderr, "star-rt report: %s\n", s.to_string().c_str());
  std::filesystem::path data = star::default_data_dir();
  if (!data.has_filename()) data = data.parent_path();  // "data/" -> "data"
  ReportOptions ro;
  ro.jump_model_path = o.jump_model.empty()
                           ? (data / "models" / loaded->records.front().game / "jump_model.json").string()
                           : o.jump_model;
  auto rep = build_report(loaded.value(), ro);
  if (!rep) return rep.status();
  const std::string script = o.script.empty() ? (data.parent_path() / "tools" / "report.py").string() : o.script;
  if (star::Status s = write_report(rep.value(), o.out, script); !s) return s;
  star::Json j;
  if (o.json) {
    j = rep.value();
  } else {
    j = rep.value()["summary"];
    j["skipped_lines"] = loaded->skipped.size();
  }
  j["report"] = (std::filesystem::path(o.out) / "report.md").string();
  star::cli::print_result(j, o.json);
  return star::Status::ok();
}

void reg(CLI::App& root, star::cli::Action& run) {
  auto opt = std::make_shared<Options>();
  auto* cmd = root.add_subcommand("report", "merge star-rt eval results and write a Markdown/HTML report with figures");
  cmd->add_option("files", opt->files, "results files (.jsonl) from star-rt eval, e.g. one per shard")->required();
  cmd->add_option("--out", opt->out, "report folder")->required();
  cmd->add_option("--script", opt->script, "plot script (default: tools/report.py of the source tree)");
  cmd->add_option("--jump-model", opt->jump_model, "jump model to show (default: data/models/<game>/jump_model.json)");
  cmd->add_flag("--json", opt->json, "print every statistic of the report as JSON");
  cmd->callback([&run, opt] { run = [opt] { return report(*opt); }; });
}
STAR_REGISTER_COMMAND("report", reg);

}  // namespace
