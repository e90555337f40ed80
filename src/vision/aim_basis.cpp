#include "vision/aim_basis.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>

#include "core/hash.h"

namespace star::vision {

namespace {
constexpr char kMagic[8] = {'S', 'T', 'A', 'R', 'A', 'I', 'M', '1'};
constexpr uint32_t kVersion = 1;
constexpr size_t kHeader = 48;

template <typename T>
void put(std::vector<uint8_t>& b, T v) {
  uint8_t tmp[sizeof(T)];
  std::memcpy(tmp, &v, sizeof(T));  // the project targets little-endian x86-64 and ARM
  b.insert(b.end(), tmp, tmp + sizeof(T));
}
template <typename T>
T get(const std::vector<uint8_t>& b, size_t at) {
  T v;
  std::memcpy(&v, b.data() + at, sizeof(T));
  return v;
}
}  // namespace

Status AimBasis::validate() const {
  if (count < 1 || count > 256) return Status::error("aim basis: count " + std::to_string(count) + " (expected 1..256)");
  if (patch < 3 || patch > 31 || patch % 2 == 0)
    return Status::error("aim basis: patch " + std::to_string(patch) + " (expected odd, 3..31)");
  if (channels != 1 && channels != 3)
    return Status::error("aim basis: channels " + std::to_string(channels) + " (expected 1 or 3)");
  if (!(downscale >= 1.f && downscale <= 64.f))
    return Status::error("aim basis: downscale " + std::to_string(downscale) + " (expected 1..64)");
  if (filters.size() != static_cast<size_t>(count) * dims())
    return Status::error("aim basis: " + std::to_string(filters.size()) + " filter weights (expected " +
                         std::to_string(static_cast<size_t>(count) * dims()) + ")");
  return Status::ok();
}

Status save_aim_basis(const AimBasis& b, const std::string& path) {
  if (Status s = b.validate(); !s) return s;
  std::vector<uint8_t> buf;
  buf.insert(buf.end(), kMagic, kMagic + 8);
  put<uint32_t>(buf, kVersion);
  put<uint32_t>(buf, static_cast<uint32_t>(b.count));
  put<uint32_t>(buf, static_cast<uint32_t>(b.patch));
  put<uint32_t>(buf, static_cast<uint32_t>(b.channels));
  put<float>(buf, b.downscale);
  put<float>(buf, b.variance);
  put<uint32_t>(buf, b.patches);
  put<uint32_t>(buf, b.frames);
  put<uint64_t>(buf, b.seed);
  for (float f : b.filters) put<float>(buf, f);
  put<uint64_t>(buf, fnv1a(buf.data(), buf.size()));
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) return Status::error("aim basis: cannot write " + path);
  f.write(reinterpret_cast<const char*>(buf.data()), static_cast<std::streamsize>(buf.size()));
  if (!f) return Status::error("aim basis: write failed for " + path);
  return Status::ok();
}

Result<AimBasis> load_aim_basis(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return Status::error("aim basis: " + path + ": cannot open (expected a file written by `star-rt train basis`)");
  std::vector<uint8_t> buf((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  if (buf.size() < kHeader + 8)
    return Status::error("aim basis: " + path + ": " + std::to_string(buf.size()) +
                         " bytes (expected at least " + std::to_string(kHeader + 8) + ")");
  if (std::memcmp(buf.data(), kMagic, 8) != 0)
    return Status::error("aim basis: " + path + ": bad magic (expected \"STARAIM1\")");
  if (uint32_t v = get<uint32_t>(buf, 8); v != kVersion)
    return Status::error("aim basis: " + path + ": version " + std::to_string(v) + " (expected 1)");
  AimBasis b;
  b.count = static_cast<int>(get<uint32_t>(buf, 12));
  b.patch = static_cast<int>(get<uint32_t>(buf, 16));
  b.channels = static_cast<int>(get<uint32_t>(buf, 20));
  b.downscale = get<float>(buf, 24);
  b.variance = get<float>(buf, 28);
  b.patches = get<uint32_t>(buf, 32);
  b.frames = get<uint32_t>(buf, 36);
  b.seed = get<uint64_t>(buf, 40);
  // Check the sizes before trusting them for the length arithmetic.
  AimBasis shape = b;
  shape.filters.assign(static_cast<size_t>(std::max(0, b.count)) * std::max(0, b.channels) *
                           std::max(0, b.patch) * std::max(0, b.patch), 0.f);
  if (Status s = shape.validate(); !s) return Status::error(path + ": " + s.message());
  const size_t n = shape.filters.size();
  const size_t expected = kHeader + 4 * n + 8;
  if (buf.size() != expected)
    return Status::error("aim basis: " + path + ": " + std::to_string(buf.size()) + " bytes (expected " +
                         std::to_string(expected) + " for K=" + std::to_string(b.count) + ", p=" +
                         std::to_string(b.patch) + ", C=" + std::to_string(b.channels) + ")");
  const uint64_t want = get<uint64_t>(buf, expected - 8);
  if (fnv1a(buf.data(), expected - 8) != want)
    return Status::error("aim basis: " + path + ": checksum mismatch (file corrupt)");
  b.filters.resize(n);
  std::memcpy(b.filters.data(), buf.data() + kHeader, 4 * n);
  for (float v : b.filters)
    if (!std::isfinite(v)) return Status::error("aim basis: " + path + ": non-finite filter weight");
  return b;
}

}  // namespace star::vision

#include <filesystem>

namespace star::vision {
std::string default_basis_path(const std::string& game) {
  const std::string rel = "data/models/" + game + "/aim_basis.bin";
  if (std::filesystem::exists(rel)) return rel;
  // This file is src/vision/aim_basis.cpp of the source tree (CMake passes absolute paths).
  const auto abs = std::filesystem::path(__FILE__).parent_path().parent_path().parent_path() / rel;
  if (std::filesystem::exists(abs)) return abs.string();
  return rel;
}
}  // namespace star::vision
