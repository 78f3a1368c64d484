// The one kinematics of the pose along q (kinematics.hpp): the tip-B branch by Newton's method
// and the derivatives by implicit differentiation.
#include "pose/kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "terrain/piece_geometry.hpp"

namespace footing::kinematics {
namespace {

constexpr int kNewtonIterations = 60;
constexpr double kPitchTol = 1e-14;  // Newton on the pitch stops below this step, rad
// Terrain fetched this far either side of a tip: straight pieces clipped to a wide window keep
// their slope exact to rounding, m.
constexpr double kTipWindow = 0.5;

// The terrain's jet at x within its x range (not at a vertex: the first piece there).
std::optional<Jet> jet_within(const Terrain& t, double x, std::vector<Piece>& scratch) {
  if (!(x >= t.x_min() && x <= t.x_max())) return std::nullopt;
  t.pieces(x - kTipWindow, x + kTipWindow, scratch);
  return graph_jet(t, scratch, x);
}

}  // namespace

PoseDerivatives along_q(const Jet& jet_A, const Partials& F, const Vec2& g, const Vec2& w) {
  PoseDerivatives d;
  std::tie(d.dpitch, d.d2pitch) = pitch_slopes(F);
  d.dfoot_A = {1.0, jet_A.dh};
  d.d2foot_A = {0.0, jet_A.d2h};
  d.dcom = d.dfoot_A + perp(g) * d.dpitch;
  d.d2com = d.d2foot_A + perp(g) * d.d2pitch - g * (d.dpitch * d.dpitch);
  d.dcontact_B = d.dfoot_A + perp(w) * d.dpitch;
  return d;
}

std::optional<Jet> graph_jet(const Terrain& t, std::span<const Piece> pieces, double x,
                             std::span<const detail::JetAt> known) {
  for (const Piece& pc : pieces) {
    if (piece::vertical(pc) || x < piece::x_lo(pc) || x > piece::x_hi(pc)) continue;
    for (const detail::JetAt& k : known)
      if (k.terrain == &t && k.x == x && k.piece == pc.index && pc.kind == PieceKind::smooth)
        return k.jet;
    return piece::jet_at(t, pc, x);
  }
  return std::nullopt;
}

std::optional<TipOnTerrain> tip_B_on_terrain(const Terrain& t, const Robot& r, double q,
                                             double pitch_guess, std::vector<Piece>& scratch) {
  const auto jA = jet_within(t, q, scratch);
  if (!jA) return std::nullopt;
  const Vec2 relB = r.tip_B(kFootB) - r.tip_B(kFootA);
  double beta = pitch_guess;
  bool converged = false;
  for (int i = 0; i < kNewtonIterations; ++i) {
    const Vec2 w = rotate(relB, beta);
    const auto jB = jet_within(t, q + w.x(), scratch);
    if (!jB) return std::nullopt;
    const double F = jA->h + w.y() - jB->h, Fb = w.x() + jB->dh * w.y();
    if (Fb == 0.0 || !std::isfinite(Fb)) return std::nullopt;
    const double step = F / Fb;
    beta -= step;
    // Converged when the step is at rounding level (F itself is only known to rounding).
    if (std::abs(step) <= kPitchTol * std::max(1.0, std::abs(beta)) ||
        (i >= 2 && std::abs(F) <= 1e-14 * (1 + std::abs(q) + r.tip_distance()))) {
      converged = true;
      break;
    }
  }
  if (!converged) return std::nullopt;
  TipOnTerrain tip;
  tip.pitch = beta;
  tip.jet_A = *jA;
  tip.w = rotate(relB, beta);
  const auto jB = jet_within(t, q + tip.w.x(), scratch);
  if (!jB) return std::nullopt;
  tip.jet_B = *jB;
  return tip;
}

}  // namespace footing::kinematics
