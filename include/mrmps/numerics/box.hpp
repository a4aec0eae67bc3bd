#pragma once
/// @file box.hpp
/// Axis-aligned boxes: the tank, fluid regions, obstacles, resolution zones.
#include "mrmps/numerics/particles.hpp"

namespace mrmps {

/// An axis-aligned box (faces included).
struct Box {
  Vec3 min = Vec3::Zero(), max = Vec3::Zero();
  bool contains(const Vec3& x) const {
    return (x.array() >= min.array()).all() && (x.array() <= max.array()).all();
  }
};

}  // namespace mrmps
