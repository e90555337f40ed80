#include "games/unicorn/art.h"

#include <cstring>

namespace star::unicorn {

namespace {
struct Table {
  uint8_t rgb[256][3] = {};
  void set(int i, uint32_t hex) {
    rgb[i][0] = static_cast<uint8_t>(hex >> 16);
    rgb[i][1] = static_cast<uint8_t>(hex >> 8);
    rgb[i][2] = static_cast<uint8_t>(hex);
  }
  Table() {
    // Sky: light blue at the top to lavender at the bottom.
    const int a[3] = {0x96, 0xc3, 0xfe}, b[3] = {0xdd, 0xd6, 0xfe};
    for (int i = 0; i < kSkySteps; ++i)
      for (int c = 0; c < 3; ++c) rgb[i][c] = static_cast<uint8_t>(a[c] + (b[c] - a[c]) * i / (kSkySteps - 1));
    set(kCloud, 0xffffff); set(kCloudShade, 0xf0eaff); set(kCloudDeep, 0xdcd2f8);
    set(kFarIsle, 0xc4b2ee); set(kFarIsleDark, 0xb09ce0); set(kFarIsleRim, 0xd8c8f6);
    const uint32_t bands[6] = {0xff4b5c, 0xff9f3a, 0xffe14d, 0x5ee36a, 0x4fa8ff, 0xa866ff};
    const uint32_t pale[6] = {0xf3c6dc, 0xf6dcc8, 0xf4f0c8, 0xcdeed8, 0xc4dcfc, 0xdacbfc};
    for (int i = 0; i < 6; ++i) { set(kRainbowFirst + i, bands[i]); set(kPaleRainbowFirst + i, pale[i]); }
    set(kGrass, 0x9b4bbf); set(kGrassDark, 0x6b3387); set(kGrassLight, 0xbb74da); set(kOutline, 0x3c1e50);
    set(kRock, 0x8e6060); set(kRockDark, 0x653f58); set(kRockLight, 0x997066); set(kRockDeep, 0x4e2f4c);
    set(kRockCrack, 0x5a3650);
    set(kChromeWhite, 0xffffff); set(kChromeLight, 0xdfe3f2); set(kChromeMid, 0xa9afc8); set(kChromeDark, 0x6c7190);
    set(kChromeOutline, 0x2e2b44); set(kEye, 0x14121e); set(kHorn, 0xffe27a); set(kHornDark, 0xd9a940);
    set(kHoof, 0x4a4660);
    set(kStarLight, 0xb8a4ff); set(kStarMid, 0x9a82fd); set(kStarDeep, 0x865cc5); set(kStarWhite, 0xeef0ff);
    set(kStarOutline, 0x4b2f86);
    set(kBlastWhite, 0xfffbe8); set(kBlastYellow, 0xffe070); set(kBlastOrange, 0xff705c); set(kBlastRed, 0xeb3c38);
    set(kBlastDeep, 0xc12832); set(kSmoke, 0x8a6f86);
    set(kFairyGlow, 0xfff6b0); set(kFairyCore, 0xffffff); set(kFairyWing, 0xffb8e6); set(kFairyHalo, 0xf8eefc);
    set(kDolphin, 0xc9d0e6); set(kDolphinDark, 0x8a86b8); set(kDolphinBelly, 0xf2f0ff); set(kDolphinGlow, 0x8cffc0);
    const uint32_t sparkle[4] = {0xffffff, 0xfff2a0, 0xffc8f0, 0xc8f4ff};
    for (int i = 0; i < kSparkleColours; ++i) set(kSparkleFirst + i, sparkle[i]);
    set(kWhite, 0xffffff); set(kInk, 0x2a1440); set(kBand, 0x460074); set(kBandLight, 0x7a2eb0); set(kGold, 0xffd24a);
  }
};
}  // namespace

const uint8_t (*palette())[3] {
  static const Table t;
  return t.rgb;
}

}  // namespace star::unicorn
