// Spec → compile → immutable model (STYLE.md): what every algorithm reads and never changes.
#pragma once

#include <memory>

#include "footing/robot.hpp"
#include "footing/terrain.hpp"

namespace footing {

/// Everything a scenario describes.
struct ModelSpec {
  RobotSpec robot;
  TerrainSpec terrain = SlopeSpec{};
  double gravity = 9.81;  ///< g, m/s², > 0
};

/// The compiled scenario: shared read-only across threads.
struct Model {
  Robot robot;
  std::shared_ptr<const Terrain> terrain;
  double gravity = 9.81;
  double weight() const { return robot.mass() * gravity; }  ///< m·g, N
};

/// Validates every field (throws SpecError naming it) and returns the model.
Model compile(const ModelSpec& spec);

}  // namespace footing
