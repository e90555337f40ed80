// `star-rt train classifier`: trains the patch CNN on a collected patch set,
// holding out whole game seeds, and saves it where the agent loads it by default.
#pragma once
#include <cstdint>
#include <string>

#include "core/json.h"
#include "core/status.h"

namespace star::tools {

struct TrainClassifierOptions {
  std::string game = "rooftop";
  std::string data_dir;          // default: out/patches/<game> (ignored by git)
  std::string out_path;          // default: data/models/<game>/classifier.bin
  int epochs = 20;
  int batch_size = 64;
  double learning_rate = 2e-3;
  double heldout_fraction = 0.2; // share of game seeds held out
  uint64_t seed = 1;
  // The net's width (vision::PatchNetConfig): feature maps of each convolution.
  int conv1_maps = 6, conv2_maps = 12;
  // Cosine decay of the learning rate to this share of it by the last epoch (1 = constant).
  double lr_final_fraction = 1.0;
  bool progress = true;          // progress bar on stderr
};

// Trains, saves, and returns the figures (accuracies, per-class, confusion, time).
Result<Json> train_classifier(const TrainClassifierOptions& options);

}  // namespace star::tools
