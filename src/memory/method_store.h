// mLTM: the method store. Cognitive Programs live as YAML files in a folder
// (data/programs); each names the task it serves (`task: rooftop`) and is
// fetched by that name (paper: "methods are fetched from the long-term memory
// using the details of the task as indices"). The store only finds and reads
// the text; the executive parses and validates it.
#pragma once
#include <string>
#include <vector>

#include "core/status.h"

namespace star::memory {

struct MethodSource {
  std::string task;
  std::string path;  // file it came from, for error messages
  std::string text;  // YAML
};

class MethodStore {
 public:
  // Indexes every *.yaml file in `dir` by its top-level `task:` key (or, if it
  // has none, by its file name without extension).
  Status open(const std::string& dir);
  // Adds one in-memory program (tests, tools).
  void add(MethodSource src);
  Result<MethodSource> fetch(const std::string& task) const;
  std::vector<std::string> tasks() const;
  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
  std::vector<MethodSource> entries_;
};

// Reads a whole text file.
Result<std::string> read_text_file(const std::string& path);

}  // namespace star::memory
