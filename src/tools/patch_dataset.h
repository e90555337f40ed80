// The labelled patch set on disk: DIR/patches.bin (compact binary) plus
// DIR/manifest.json (counts, for people and scripts). Written by
// `star-rt collect patches`, read by `star-rt train classifier`.
//   patches.bin: "STARPAT1" | u32 patch_size | u32 classes | u64 n | u8 labels[n] |
//                u32 groups[n] (game seed) | u8 pixels[n][patch_size^2] (grey) | u64 fnv1a of all before
#pragma once
#include <string>

#include "core/json.h"
#include "core/status.h"
#include "vision/classify.h"

namespace star::tools {

// `manifest` is written as given, with "patches", "patch_size" and "file" added.
Status write_patch_dataset(const std::string& dir, const vision::PatchSet& set, int classes, Json manifest);
Result<vision::PatchSet> read_patch_dataset(const std::string& dir);

// Splits by group (game seed), never by patch: a group goes to the held-out set
// when its hash falls in the lowest `heldout_fraction` (deterministic in `seed`).
void split_by_group(const vision::PatchSet& all, double heldout_fraction, uint64_t seed, vision::PatchSet& train,
                    vision::PatchSet& heldout);

}  // namespace star::tools
