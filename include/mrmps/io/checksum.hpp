#pragma once
/// @file checksum.hpp
/// A 64-bit checksum of arrays of numbers that any split of the rows over ranks gives alike:
/// the sum (mod 2^64) over every element of a hash of (array name, global element index,
/// value bits). A checkpoint stores it; a restart recomputes it from the file.
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <vector>

#include "mrmps/numerics/particles.hpp"

namespace mrmps {

class Checksum {
 public:
  /// Add rows [0, n) of v, which are the global rows [first, first + n) of array `name`.
  template <class T>
  void add(const char* name, const std::vector<T>& v, std::size_t n, uint64_t first) {
    const uint64_t salt = name_hash(name);
    for (std::size_t i = 0; i < n; ++i) {
      if constexpr (std::is_same_v<T, Vec3>) {
        for (int c = 0; c < 3; ++c) add_element(salt, 3 * (first + i) + c, bits(v[i][c]));
      } else {
        add_element(salt, first + i, bits(v[i]));
      }
    }
  }
  /// Add one number (an attribute) under `name`.
  template <class T>
  void add_value(const char* name, T value) {
    add_element(name_hash(name), 0, bits(value));
  }
  uint64_t value() const { return sum_; }
  void combine(uint64_t other) { sum_ += other; }

 private:
  static uint64_t mix(uint64_t x) {  // splitmix64's finaliser
    x += 0x9E3779B97F4A7C15ULL;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
    return x ^ (x >> 31);
  }
  static uint64_t name_hash(const char* s) {  // FNV-1a
    uint64_t h = 0xCBF29CE484222325ULL;
    for (; *s; ++s) h = (h ^ static_cast<unsigned char>(*s)) * 0x100000001B3ULL;
    return h;
  }
  template <class T>
  static uint64_t bits(T v) {
    if constexpr (std::is_floating_point_v<T>) {
      uint64_t b;
      const double d = v;
      std::memcpy(&b, &d, sizeof b);
      return b;
    } else {
      return static_cast<uint64_t>(static_cast<int64_t>(v));
    }
  }
  void add_element(uint64_t salt, uint64_t index, uint64_t b) { sum_ += mix(b + mix(salt + index)); }
  uint64_t sum_ = 0;
};

}  // namespace mrmps
