#include "footing/analysis.hpp"

namespace footing {

Analysis analyze(const Model& model, Workspace& ws, double q, const AnalysisOptions& options) {
  Analysis a;
  a.pose = rest_pose(model, ws, q);
  if (a.pose.status != PoseStatus::ok) return a;
  if (options.derivatives) a.derivatives = pose_derivatives(model, ws, a.pose);
  if (a.derivatives) {
    a.dV = model.weight() * a.derivatives->dcom.y();
    a.d2V = model.weight() * a.derivatives->d2com.y();
  }
  a.statics = statics(model, a.pose, options.statics);
  return a;
}

}  // namespace footing
