// The patch CNN in LibTorch: the only file of the project that includes torch.
// File format (classifier.bin), little-endian:
//   "STARCNN1" | u32 json_bytes | json (config + note) | float32 parameters in the
//   order conv1.w conv1.b conv2.w conv2.b fc.w fc.b | u64 fnv1a of all bytes before it.
// Our own format rather than torch::save: it loads without knowing the shape in
// advance, and every way a file can be wrong gives one clear message.
#include "vision/classify.h"

#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>

#include "core/hash.h"
#include "core/rng.h"

namespace star::vision {
namespace {

constexpr char kMagic[8] = {'S', 'T', 'A', 'R', 'C', 'N', 'N', '1'};

struct NetImpl : torch::nn::Module {
  explicit NetImpl(const PatchNetConfig& c)
      : conv1(register_module("conv1", torch::nn::Conv2d(torch::nn::Conv2dOptions(1, c.conv1_maps, c.conv1_kernel)))),
        conv2(register_module("conv2",
                              torch::nn::Conv2d(torch::nn::Conv2dOptions(c.conv1_maps, c.conv2_maps, c.conv2_kernel)))),
        fc(register_module("fc", torch::nn::Linear(c.features(), static_cast<int64_t>(c.class_names.size())))),
        pool(c.pool) {}
  // Returns logits. ReLU rather than the toolbox's sigmoid: same shape of net,
  // trains in a few epochs of Adam instead of 400 of plain SGD.
  torch::Tensor forward(torch::Tensor x) {
    x = torch::avg_pool2d(torch::relu(conv1->forward(x)), pool);
    x = torch::avg_pool2d(torch::relu(conv2->forward(x)), pool);
    return fc->forward(x.flatten(1));
  }
  torch::nn::Conv2d conv1;
  torch::nn::Conv2d conv2;
  torch::nn::Linear fc;
  int64_t pool;
};
TORCH_MODULE(Net);

std::vector<torch::Tensor> ordered_params(Net& net) {
  return {net->conv1->weight, net->conv1->bias, net->conv2->weight, net->conv2->bias, net->fc->weight, net->fc->bias};
}

std::vector<float> to_vector(const torch::Tensor& t) {
  auto c = t.detach().contiguous();
  return std::vector<float>(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
}

nlohmann::json config_json(const PatchNetConfig& c) {
  return {{"class_names", c.class_names}, {"other_class", c.other_class}, {"patch_size", c.patch_size},
          {"conv1_maps", c.conv1_maps},   {"conv1_kernel", c.conv1_kernel}, {"conv2_maps", c.conv2_maps},
          {"conv2_kernel", c.conv2_kernel}, {"pool", c.pool},              {"input", "grey"}};
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
  return s;
}

}  // namespace

Status PatchNetConfig::validate() const {
  if (class_names.size() < 2 || class_names.size() > 64)
    return Status::error("classifier classes: " + std::to_string(class_names.size()) + " (expected 2..64)");
  if (other_class < 0 || other_class >= static_cast<int>(class_names.size()))
    return Status::error("classifier other_class: " + std::to_string(other_class) + " (expected 0.." +
                         std::to_string(class_names.size() - 1) + ")");
  if (patch_size < 4 || patch_size > 256) return Status::error("classifier patch_size: " + std::to_string(patch_size) + " (expected 4..256)");
  if (conv1_maps < 1 || conv2_maps < 1 || conv1_maps > 256 || conv2_maps > 256)
    return Status::error("classifier maps: " + std::to_string(conv1_maps) + "/" + std::to_string(conv2_maps) + " (expected 1..256)");
  if (pool < 1 || conv1_kernel < 1 || conv2_kernel < 1) return Status::error("classifier kernel/pool sizes must be >= 1");
  if (conv1_size() < 1 || conv1_size() % pool)
    return Status::error("classifier conv1 map size: " + std::to_string(conv1_size()) + " (expected a positive multiple of the pool " +
                         std::to_string(pool) + ")");
  if (conv2_size() < 1 || conv2_size() % pool)
    return Status::error("classifier conv2 map size: " + std::to_string(conv2_size()) + " (expected a positive multiple of the pool " +
                         std::to_string(pool) + ")");
  return Status::ok();
}

std::string default_classifier_path(const std::string& game) {
  const std::string rel = "data/models/" + game + "/classifier.bin";
  if (std::filesystem::exists(rel)) return rel;
  // This file is src/vision/classify.cpp of the source tree (CMake passes absolute paths).
  auto root = std::filesystem::path(__FILE__).parent_path().parent_path().parent_path();
  auto abs = root / rel;
  if (std::filesystem::exists(abs)) return abs.string();
  return rel;
}

cv::Point patch_origin(cv::Point2f centre, int size, int w, int h) {
  int x0 = static_cast<int>(std::lround(centre.x)) - size / 2;
  int y0 = static_cast<int>(std::lround(centre.y)) - size / 2;
  return {std::clamp(x0, 0, std::max(0, w - size)), std::clamp(y0, 0, std::max(0, h - size))};
}

void cut_grey_patch(const cv::Mat& image, cv::Point2f centre, int size, uint8_t* out) {
  cv::Point o = patch_origin(centre, size, image.cols, image.rows);
  const int ch = image.channels();
  for (int r = 0; r < size; ++r) {
    const uint8_t* src = image.ptr<uint8_t>(o.y + r) + static_cast<size_t>(o.x) * ch;
    uint8_t* dst = out + static_cast<size_t>(r) * size;
    if (ch == 1) std::memcpy(dst, src, size);
    else
      for (int c = 0; c < size; ++c) dst[c] = grey_of(src + c * ch);
  }
}

struct CnnPatchClassifier::Impl {
  PatchNetConfig config;
  Net net{nullptr};
  torch::Tensor input;               // [capacity, 1, P, P], reused across frames
  std::vector<uint8_t> grey;         // one patch, reused
};

CnnPatchClassifier::CnnPatchClassifier(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
CnnPatchClassifier::~CnnPatchClassifier() = default;

Result<std::unique_ptr<CnnPatchClassifier>> CnnPatchClassifier::create(const PatchNetConfig& config, uint64_t seed) {
  if (Status s = config.validate(); !s) return s;
  try {
    torch::set_num_threads(1);  // the one-thread budget of the agent
    torch::manual_seed(seed);
    auto impl = std::make_unique<Impl>();
    impl->config = config;
    impl->net = Net(config);
    impl->net->eval();
    impl->grey.resize(static_cast<size_t>(config.patch_size) * config.patch_size);
    return std::unique_ptr<CnnPatchClassifier>(new CnnPatchClassifier(std::move(impl)));
  } catch (const c10::Error& e) {
    return Status::error(std::string("classifier: torch error creating the net: ") + e.what_without_backtrace());
  }
}

const std::vector<std::string>& CnnPatchClassifier::class_names() const { return impl_->config.class_names; }
int CnnPatchClassifier::other_class() const { return impl_->config.other_class; }
int CnnPatchClassifier::patch_size() const { return impl_->config.patch_size; }
const PatchNetConfig& CnnPatchClassifier::config() const { return impl_->config; }

PatchNetWeights CnnPatchClassifier::weights() const {
  auto p = ordered_params(impl_->net);
  return {to_vector(p[0]), to_vector(p[1]), to_vector(p[2]), to_vector(p[3]), to_vector(p[4]), to_vector(p[5])};
}

namespace {
// Runs the net on input[0..n) and writes argmax class and its softmax probability.
void forward_into(Net& net, const torch::Tensor& input, size_t n, int* classes, float* confidences) {
  torch::NoGradGuard no_grad;
  auto probs = torch::softmax(net->forward(input.narrow(0, 0, static_cast<int64_t>(n))), 1);
  auto [best, idx] = probs.max(1);
  const float* b = best.data_ptr<float>();
  const int64_t* k = idx.data_ptr<int64_t>();
  for (size_t i = 0; i < n; ++i) {
    classes[i] = static_cast<int>(k[i]);
    confidences[i] = b[i];
  }
}

void ensure_capacity(torch::Tensor& input, size_t n, int p) {
  if (!input.defined() || static_cast<size_t>(input.size(0)) < n)
    input = torch::empty({static_cast<int64_t>(std::max<size_t>(n, 64)), 1, p, p}, torch::kFloat32);
}

// Network input from a grey byte: [-0.5, 0.5).
inline float to_input(uint8_t g) { return g * (1.0f / 255.0f) - 0.5f; }
}  // namespace

void CnnPatchClassifier::classify(const cv::Mat& image, const std::vector<cv::Point2f>& centres,
                                  std::vector<int>& classes, std::vector<float>& confidences) {
  const size_t n = centres.size();
  classes.resize(n);
  confidences.resize(n);
  if (n == 0) return;
  const int p = impl_->config.patch_size;
  ensure_capacity(impl_->input, n, p);
  float* dst = impl_->input.data_ptr<float>();
  const size_t area = static_cast<size_t>(p) * p;
  uint8_t* g = impl_->grey.data();
  for (size_t i = 0; i < n; ++i) {
    cut_grey_patch(image, centres[i], p, g);
    float* d = dst + i * area;
    for (size_t j = 0; j < area; ++j) d[j] = to_input(g[j]);
  }
  forward_into(impl_->net, impl_->input, n, classes.data(), confidences.data());
}

void CnnPatchClassifier::classify_patches(const uint8_t* patches, size_t n, int* classes, float* confidences,
                                          size_t batch) {
  const int p = impl_->config.patch_size;
  const size_t area = static_cast<size_t>(p) * p;
  batch = std::max<size_t>(1, batch);
  for (size_t start = 0; start < n; start += batch) {
    size_t m = std::min(batch, n - start);
    ensure_capacity(impl_->input, m, p);
    float* dst = impl_->input.data_ptr<float>();
    const uint8_t* src = patches + start * area;
    for (size_t j = 0; j < m * area; ++j) dst[j] = to_input(src[j]);
    forward_into(impl_->net, impl_->input, m, classes + start, confidences + start);
  }
}

Result<TrainReport> CnnPatchClassifier::train(const PatchSet& train_set, const PatchSet& heldout,
                                              const TrainOptions& o) {
  const PatchNetConfig& c = impl_->config;
  const int k = static_cast<int>(c.class_names.size());
  for (const PatchSet* s : {&train_set, &heldout}) {
    if (s->size() && s->patch_size != c.patch_size)
      return Status::error("training patches: size " + std::to_string(s->patch_size) + " (expected " +
                           std::to_string(c.patch_size) + ")");
    if (s->pixels.size() != s->size() * c.patch_size * c.patch_size)
      return Status::error("training patches: " + std::to_string(s->pixels.size()) + " pixel bytes for " +
                           std::to_string(s->size()) + " patches (inconsistent set)");
    for (uint8_t l : s->labels)
      if (l >= k) return Status::error("training patches: label " + std::to_string(l) + " (expected < " + std::to_string(k) + ")");
  }
  if (train_set.size() == 0) return Status::error("training patches: empty training set");
  if (o.epochs < 1 || o.batch_size < 1) return Status::error("training: epochs and batch size must be >= 1");
  auto t0 = std::chrono::steady_clock::now();
  TrainReport rep;
  try {
    torch::set_num_threads(1);  // deterministic and within the shared budget
    torch::manual_seed(o.seed);
    // Re-initialise so that the result depends only on the seed and the data.
    impl_->net = Net(c);
    Net& net = impl_->net;
    torch::optim::Adam opt(net->parameters(), torch::optim::AdamOptions(o.learning_rate));
    const int p = c.patch_size;
    const size_t area = static_cast<size_t>(p) * p;
    const size_t n = train_set.size();
    std::vector<size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    Rng rng(o.seed);
    auto x = torch::empty({o.batch_size, 1, p, p}, torch::kFloat32);
    auto y = torch::empty({o.batch_size}, torch::kInt64);
    for (int e = 0; e < o.epochs; ++e) {
      net->train();
      if (o.lr_final_fraction != 1.0 && o.epochs > 1) {
        const double f = o.lr_final_fraction, c = 0.5 * (1 + std::cos(M_PI * e / (o.epochs - 1)));
        static_cast<torch::optim::AdamOptions&>(opt.param_groups()[0].options()).lr(o.learning_rate * (f + (1 - f) * c));
      }
      for (size_t i = n; i > 1; --i) std::swap(order[i - 1], order[rng.next_u64() % i]);  // Fisher-Yates
      double loss_sum = 0;
      size_t batches = 0;
      for (size_t start = 0; start < n; start += o.batch_size) {
        size_t m = std::min<size_t>(o.batch_size, n - start);
        float* xd = x.data_ptr<float>();
        int64_t* yd = y.data_ptr<int64_t>();
        for (size_t b = 0; b < m; ++b) {
          const uint8_t* src = train_set.patch(order[start + b]);
          for (size_t j = 0; j < area; ++j) xd[b * area + j] = to_input(src[j]);
          yd[b] = train_set.labels[order[start + b]];
        }
        opt.zero_grad();
        auto loss = torch::nn::functional::cross_entropy(net->forward(x.narrow(0, 0, m)), y.narrow(0, 0, m));
        loss.backward();
        opt.step();
        loss_sum += loss.item<double>();
        ++batches;
        if (o.progress) o.progress(e, o.epochs, start + m, n, loss_sum / batches);
      }
      rep.final_loss = loss_sum / std::max<size_t>(1, batches);
    }
    net->eval();
  } catch (const c10::Error& e) {
    return Status::error(std::string("training: torch error: ") + e.what_without_backtrace());
  }
  auto accuracy = [&](const PatchSet& s, std::vector<std::vector<int>>* confusion) {
    if (s.size() == 0) return 0.0;
    std::vector<int> cls(s.size());
    std::vector<float> conf(s.size());
    classify_patches(s.pixels.data(), s.size(), cls.data(), conf.data());
    size_t right = 0;
    for (size_t i = 0; i < s.size(); ++i) {
      right += cls[i] == s.labels[i];
      if (confusion) (*confusion)[s.labels[i]][cls[i]]++;
    }
    return static_cast<double>(right) / s.size();
  };
  rep.confusion.assign(k, std::vector<int>(k, 0));
  rep.train_accuracy = accuracy(train_set, nullptr);
  rep.heldout_accuracy = accuracy(heldout, &rep.confusion);
  for (int t = 0; t < k; ++t) {
    int total = std::accumulate(rep.confusion[t].begin(), rep.confusion[t].end(), 0);
    rep.heldout_class_count.push_back(total);
    rep.heldout_class_accuracy.push_back(total ? static_cast<double>(rep.confusion[t][t]) / total : 0.0);
  }
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rep;
}

Status CnnPatchClassifier::save(const std::string& path, const std::string& note) const {
  nlohmann::json j = config_json(impl_->config);
  if (!note.empty()) j["note"] = note;
  const std::string text = j.dump();
  std::string bytes(kMagic, sizeof kMagic);
  uint32_t len = static_cast<uint32_t>(text.size());
  bytes.append(reinterpret_cast<const char*>(&len), 4);
  bytes += text;
  for (auto& t : ordered_params(impl_->net)) {
    auto v = to_vector(t);
    bytes.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(float));
  }
  uint64_t h = fnv1a(bytes.data(), bytes.size());
  bytes.append(reinterpret_cast<const char*>(&h), 8);
  std::error_code ec;
  auto parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  std::ofstream f(path, std::ios::binary);
  if (!f) return Status::error("classifier: cannot write " + path);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!f) return Status::error("classifier: write failed: " + path);
  return Status::ok();
}

Result<std::unique_ptr<CnnPatchClassifier>> CnnPatchClassifier::load(const std::string& path,
                                                                     const std::vector<std::string>& expected) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return Status::error("classifier: cannot open " + path + " (expected a file written by star-rt train classifier)");
  std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  auto bad = [&](const std::string& why) { return Status::error("classifier " + path + ": " + why); };
  if (bytes.size() < sizeof kMagic + 4 + 8 || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    return bad("not a STAR-RT classifier file (bad magic)");
  uint64_t stored;
  std::memcpy(&stored, bytes.data() + bytes.size() - 8, 8);
  if (fnv1a(bytes.data(), bytes.size() - 8) != stored) return bad("corrupt (checksum mismatch)");
  uint32_t len;
  std::memcpy(&len, bytes.data() + sizeof kMagic, 4);
  size_t off = sizeof kMagic + 4;
  if (len > bytes.size() - off - 8) return bad("corrupt (header length " + std::to_string(len) + ")");
  PatchNetConfig c;
  try {
    auto j = nlohmann::json::parse(bytes.substr(off, len));
    c.class_names = j.at("class_names").get<std::vector<std::string>>();
    c.other_class = j.at("other_class").get<int>();
    c.patch_size = j.at("patch_size").get<int>();
    c.conv1_maps = j.at("conv1_maps").get<int>();
    c.conv1_kernel = j.at("conv1_kernel").get<int>();
    c.conv2_maps = j.at("conv2_maps").get<int>();
    c.conv2_kernel = j.at("conv2_kernel").get<int>();
    c.pool = j.at("pool").get<int>();
  } catch (const std::exception& e) {
    return bad(std::string("bad header (") + e.what() + ")");
  }
  if (Status s = c.validate(); !s) return bad(s.message());
  if (!expected.empty() && c.class_names != expected)
    return bad(std::to_string(c.class_names.size()) + " classes (" + join(c.class_names) + "), expected " +
               std::to_string(expected.size()) + " (" + join(expected) + ")");
  off += len;
  auto made = create(c, 0);
  if (!made) return made.status();
  auto clf = std::move(made.value());
  auto params = ordered_params(clf->impl_->net);
  size_t need = 0;
  for (auto& t : params) need += static_cast<size_t>(t.numel()) * sizeof(float);
  if (bytes.size() - off - 8 != need)
    return bad("weights are " + std::to_string(bytes.size() - off - 8) + " bytes, expected " + std::to_string(need) +
               " for the declared shape");
  torch::NoGradGuard no_grad;
  for (auto& t : params) {
    std::memcpy(t.data_ptr<float>(), bytes.data() + off, t.numel() * sizeof(float));
    off += t.numel() * sizeof(float);
  }
  for (auto& t : params)
    if (!torch::isfinite(t).all().item<bool>()) return bad("weights contain NaN or infinity");
  return clf;
}

Result<std::unique_ptr<PatchClassifier>> load_patch_classifier(const std::string& path) {
  auto r = CnnPatchClassifier::load(path);
  if (!r) return r.status();
  return std::unique_ptr<PatchClassifier>(std::move(r.value()));
}

}  // namespace star::vision
