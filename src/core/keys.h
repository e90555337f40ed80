// The keys an agent or a person can hold. A KeySet is the set held during a tick.
#pragma once
#include <cstdint>

namespace star {

enum class Key : uint8_t { Jump = 1, Dash = 2, Down = 4 };

struct KeySet {
  uint8_t bits = 0;
  constexpr KeySet() = default;
  constexpr explicit KeySet(uint8_t b) : bits(b) {}
  constexpr static KeySet of(Key k) { return KeySet(static_cast<uint8_t>(k)); }
  constexpr bool has(Key k) const { return bits & static_cast<uint8_t>(k); }
  constexpr void set(Key k, bool down) {
    if (down) bits |= static_cast<uint8_t>(k); else bits &= ~static_cast<uint8_t>(k);
  }
  constexpr bool operator==(const KeySet&) const = default;
};

}  // namespace star
