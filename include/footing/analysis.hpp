// The full analysis of one place of foot A: the pipeline pose → pose_derivatives → statics.
#pragma once

#include <optional>

#include "footing/pose.hpp"
#include "footing/statics.hpp"

namespace footing {

/// Everything footing reports at one q. Each field names the stage that fills it.
struct Analysis {
  Pose pose;  ///< stage rest_pose
  std::optional<PoseDerivatives>
      derivatives;                 ///< stage pose_derivatives (null: not differentiable)
  std::optional<Statics> statics;  ///< stage statics (null when there is no pose)
  std::optional<double> dV, d2V;   ///< V′ = m·g·y_G′ (N), V″ = m·g·y_G″ (N/m)
};

/// What to run beyond the rest pose (default: everything). A sweep or map that writes fewer
/// values asks for fewer; what is left out stays at its default in the Analysis (see
/// StaticsParts), so to_json, to_table and the diagrams take full analyses only.
struct AnalysisOptions {
  bool derivatives = true;  ///< stage pose_derivatives, and V′, V″
  StaticsOptions statics;   ///< the friction used, and which parts of the statics stage
};

/// Runs the pipeline at q with the robot's static friction (or `options.statics.mu`).
Analysis analyze(const Model& model, Workspace& ws, double q, const AnalysisOptions& options = {});

}  // namespace footing
