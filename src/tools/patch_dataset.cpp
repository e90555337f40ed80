#include "tools/patch_dataset.h"

#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/hash.h"

namespace star::tools {
namespace {
constexpr char kMagic[8] = {'S', 'T', 'A', 'R', 'P', 'A', 'T', '1'};

template <typename T>
void put(std::string& b, const T& v) {
  b.append(reinterpret_cast<const char*>(&v), sizeof v);
}
}  // namespace

Status write_patch_dataset(const std::string& dir, const vision::PatchSet& set, int classes, Json manifest) {
  const size_t n = set.size(), area = static_cast<size_t>(set.patch_size) * set.patch_size;
  if (set.pixels.size() != n * area || set.groups.size() != n)
    return Status::error("patch set: inconsistent sizes (" + std::to_string(n) + " labels, " +
                         std::to_string(set.groups.size()) + " groups, " + std::to_string(set.pixels.size()) + " pixel bytes)");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Status::error("patch set directory: " + dir + " (" + ec.message() + ")");
  std::string b(kMagic, sizeof kMagic);
  put(b, static_cast<uint32_t>(set.patch_size));
  put(b, static_cast<uint32_t>(classes));
  put(b, static_cast<uint64_t>(n));
  b.append(reinterpret_cast<const char*>(set.labels.data()), n);
  b.append(reinterpret_cast<const char*>(set.groups.data()), n * sizeof(uint32_t));
  b.append(reinterpret_cast<const char*>(set.pixels.data()), set.pixels.size());
  put(b, fnv1a(b.data(), b.size()));
  const std::string path = (std::filesystem::path(dir) / "patches.bin").string();
  std::ofstream f(path, std::ios::binary);
  if (!f) return Status::error("patch set: cannot write " + path);
  f.write(b.data(), static_cast<std::streamsize>(b.size()));
  if (!f) return Status::error("patch set: write failed: " + path);
  manifest["patches"] = n;
  manifest["patch_size"] = set.patch_size;
  manifest["file"] = "patches.bin";
  std::ofstream m((std::filesystem::path(dir) / "manifest.json").string());
  m << manifest.dump(2) << "\n";
  if (!m) return Status::error("patch set: cannot write " + dir + "/manifest.json");
  return Status::ok();
}

Result<vision::PatchSet> read_patch_dataset(const std::string& dir) {
  const std::string path = (std::filesystem::path(dir) / "patches.bin").string();
  std::ifstream f(path, std::ios::binary);
  if (!f) return Status::error("patch set: cannot open " + path + " (run star-rt collect patches --out " + dir + ")");
  std::string b((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  auto bad = [&](const std::string& why) { return Status::error("patch set " + path + ": " + why); };
  const size_t head = sizeof kMagic + 4 + 4 + 8;
  if (b.size() < head + 8 || std::memcmp(b.data(), kMagic, sizeof kMagic) != 0) return bad("not a patch file (bad magic)");
  uint64_t stored;
  std::memcpy(&stored, b.data() + b.size() - 8, 8);
  if (fnv1a(b.data(), b.size() - 8) != stored) return bad("corrupt (checksum mismatch)");
  uint32_t p, classes;
  uint64_t n;
  std::memcpy(&p, b.data() + 8, 4);
  std::memcpy(&classes, b.data() + 12, 4);
  std::memcpy(&n, b.data() + 16, 8);
  const size_t area = static_cast<size_t>(p) * p;
  if (p == 0 || p > 256 || b.size() - head - 8 != n * (1 + 4 + area))
    return bad("size does not match its header (" + std::to_string(n) + " patches of " + std::to_string(p) + " px)");
  vision::PatchSet s;
  s.patch_size = static_cast<int>(p);
  const char* d = b.data() + head;
  s.labels.assign(d, d + n);
  d += n;
  s.groups.resize(n);
  std::memcpy(s.groups.data(), d, n * 4);
  d += n * 4;
  s.pixels.assign(d, d + n * area);
  for (uint8_t l : s.labels)
    if (l >= classes) return bad("label " + std::to_string(l) + " (expected < " + std::to_string(classes) + ")");
  return s;
}

void split_by_group(const vision::PatchSet& all, double heldout_fraction, uint64_t seed, vision::PatchSet& train,
                    vision::PatchSet& heldout) {
  train = vision::PatchSet{};
  heldout = vision::PatchSet{};
  train.patch_size = heldout.patch_size = all.patch_size;
  const size_t area = static_cast<size_t>(all.patch_size) * all.patch_size;
  const uint64_t cut = static_cast<uint64_t>(heldout_fraction * 1000.0);
  for (size_t i = 0; i < all.size(); ++i) {
    uint64_t key[2] = {seed, all.groups[i]};
    vision::PatchSet& to = fnv1a(key, sizeof key) % 1000 < cut ? heldout : train;
    to.labels.push_back(all.labels[i]);
    to.groups.push_back(all.groups[i]);
    to.pixels.insert(to.pixels.end(), all.patch(i), all.patch(i) + area);
  }
}

}  // namespace star::tools
