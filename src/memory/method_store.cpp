#include "memory/method_store.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace star::memory {

Result<std::string> read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::error(path + ": cannot open (expected a readable file)");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Status MethodStore::open(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return Status::error("method store: " + dir + " (expected a folder of *.yaml programs)");
  dir_ = dir;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    auto text = read_text_file(f.string());
    if (!text) return text.status();
    std::string task = f.stem().string();
    try {
      YAML::Node root = YAML::Load(*text);
      if (root.IsMap() && root["task"] && root["task"].IsScalar()) task = root["task"].as<std::string>();
    } catch (const YAML::Exception& e) {
      return Status::error(f.string() + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
    }
    add(MethodSource{task, f.string(), std::move(*text)});
  }
  return Status::ok();
}

void MethodStore::add(MethodSource src) {
  for (auto& e : entries_)
    if (e.task == src.task) { e = std::move(src); return; }
  entries_.push_back(std::move(src));
}

Result<MethodSource> MethodStore::fetch(const std::string& task) const {
  for (const auto& e : entries_)
    if (e.task == task) return e;
  std::string known;
  for (const auto& e : entries_) known += (known.empty() ? "" : ", ") + e.task;
  return Status::error("method store: no program for task '" + task + "' in " + (dir_.empty() ? "<memory>" : dir_) +
                       " (expected one of: " + (known.empty() ? "none" : known) + ")");
}

std::vector<std::string> MethodStore::tasks() const {
  std::vector<std::string> t;
  for (const auto& e : entries_) t.push_back(e.task);
  return t;
}

}  // namespace star::memory
