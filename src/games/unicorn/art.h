// The look of `unicorn`: one 256-entry palette (our own colours, sampled
// only as far as the fact sheet lists hues: sky #96c3fe to #ddd6fe, violet
// grass, brown rock, lavender crystal stars, red-orange explosions) and the
// canvas indices the renderer and the effects use.
#pragma once
#include <cstdint>

namespace star::unicorn {

inline constexpr int kSkySteps = 48;  // indices 0..47: the sky, top to bottom
enum Colour : uint8_t {
  kCloud = 48, kCloudShade, kCloudDeep,
  kFarIsle, kFarIsleDark, kFarIsleRim,
  kRainbowFirst = 54,  // 6 bands: red, orange, yellow, green, blue, violet
  kPaleRainbowFirst = 60,  // the same, washed into the sky (background arc)
  kGrass = 66, kGrassDark, kGrassLight, kOutline,
  kRock, kRockDark, kRockLight, kRockDeep, kRockCrack,
  kChromeWhite = 80, kChromeLight, kChromeMid, kChromeDark, kChromeOutline, kEye, kHorn, kHornDark, kHoof,
  kStarLight = 90, kStarMid, kStarDeep, kStarWhite, kStarOutline,
  kBlastWhite = 96, kBlastYellow, kBlastOrange, kBlastRed, kBlastDeep, kSmoke,
  kFairyGlow = 104, kFairyCore, kFairyWing, kFairyHalo,
  kDolphin = 110, kDolphinDark, kDolphinBelly, kDolphinGlow,
  kSparkleFirst = 116,  // 4 sparkle colours
  kWhite = 122, kInk, kBand, kBandLight, kGold,
  kColours = 128,
};
inline constexpr int kSparkleColours = 4;

// RGB of each index 0..kColours-1 (built once, art.cpp).
const uint8_t (*palette())[3];

}  // namespace star::unicorn
