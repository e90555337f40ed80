#include "tools/train_classifier.h"

#include <cstdio>

#include "run/collect.h"
#include "tools/patch_dataset.h"
#include "vision/classify.h"

namespace star::tools {

namespace {
// One line on stderr, redrawn in place: [#####.....] epoch 3/20  45% loss 0.123
void draw_bar(int epoch, int epochs, size_t done, size_t total, double loss) {
  const int width = 30;
  double f = total ? static_cast<double>(done) / total : 1.0;
  int fill = static_cast<int>(f * width);
  std::fprintf(stderr, "\r[%.*s%.*s] epoch %d/%d %3d%% loss %.4f", fill, "##############################", width - fill,
               "..............................", epoch + 1, epochs, static_cast<int>(f * 100), loss);
  if (done == total) std::fprintf(stderr, "\n");
  std::fflush(stderr);
}
}  // namespace

Result<Json> train_classifier(const TrainClassifierOptions& o) {
  auto classes = run::classifier_classes(o.game);
  if (!classes) return classes.status();
  if (o.epochs < 1) return Status::error("--epochs: " + std::to_string(o.epochs) + " (expected >= 1)");
  if (o.heldout_fraction <= 0 || o.heldout_fraction >= 1)
    return Status::error("held-out fraction: " + std::to_string(o.heldout_fraction) + " (expected 0 < f < 1)");
  const std::string dir = o.data_dir.empty() ? "out/patches/" + o.game : o.data_dir;
  const std::string out = o.out_path.empty() ? "data/models/" + o.game + "/classifier.bin" : o.out_path;
  // Several directories (comma-separated) are merged: collections run in parallel on seed ranges.
  Result<vision::PatchSet> all = vision::PatchSet{};
  for (size_t start = 0; start <= dir.size();) {
    size_t end = dir.find(',', start);
    if (end == std::string::npos) end = dir.size();
    auto part = read_patch_dataset(dir.substr(start, end - start));
    if (!part) return part.status();
    if (all->size() && part->patch_size != all->patch_size)
      return Status::error("patch sets " + dir + ": patch sizes differ");
    all->patch_size = part->patch_size;
    all->pixels.insert(all->pixels.end(), part->pixels.begin(), part->pixels.end());
    all->labels.insert(all->labels.end(), part->labels.begin(), part->labels.end());
    all->groups.insert(all->groups.end(), part->groups.begin(), part->groups.end());
    start = end + 1;
  }
  vision::PatchSet train, held;
  split_by_group(all.value(), o.heldout_fraction, o.seed, train, held);
  if (train.size() == 0 || held.size() == 0)
    return Status::error("patch set " + dir + ": " + std::to_string(train.size()) + " training and " +
                         std::to_string(held.size()) + " held-out patches (expected both > 0: collect more seeds)");
  vision::PatchNetConfig config;
  config.class_names = classes.value();
  config.other_class = static_cast<int>(config.class_names.size()) - 1;
  config.patch_size = all->patch_size;
  config.conv1_maps = o.conv1_maps;
  config.conv2_maps = o.conv2_maps;
  if (Status v = config.validate(); !v) return v;
  auto net = vision::CnnPatchClassifier::create(config, o.seed);
  if (!net) return net.status();
  vision::TrainOptions t;
  t.epochs = o.epochs;
  t.batch_size = o.batch_size;
  t.learning_rate = o.learning_rate;
  t.seed = o.seed;
  t.lr_final_fraction = o.lr_final_fraction;
  if (o.progress) t.progress = draw_bar;
  auto rep = net.value()->train(train, held, t);
  if (!rep) return rep.status();
  Json note = {{"data", dir}, {"epochs", o.epochs}, {"seed", o.seed}, {"conv1_maps", o.conv1_maps}, {"conv2_maps", o.conv2_maps},
               {"lr_final", o.lr_final_fraction}, {"heldout_accuracy", rep->heldout_accuracy}};
  if (Status s = net.value()->save(out, note.dump()); !s) return s;
  Json j;
  j["model"] = out;
  j["train_patches"] = train.size();
  j["heldout_patches"] = held.size();
  j["epochs"] = o.epochs;
  j["seed"] = o.seed;
  j["train_accuracy"] = rep->train_accuracy;
  j["heldout_accuracy"] = rep->heldout_accuracy;
  Json per_class, counts;
  for (size_t c = 0; c < config.class_names.size(); ++c) {
    per_class[config.class_names[c]] = rep->heldout_class_accuracy[c];
    counts[config.class_names[c]] = rep->heldout_class_count[c];
  }
  j["heldout_class_accuracy"] = per_class;
  j["heldout_class_count"] = counts;
  j["confusion"] = rep->confusion;
  j["final_loss"] = rep->final_loss;
  j["seconds"] = rep->seconds;
  return j;
}

}  // namespace star::tools
