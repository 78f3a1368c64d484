// Named tolerances shared by every test. Tight on purpose: exactness is the product.
#pragma once

namespace footing::test {

inline constexpr double kGeometryTol = 1e-10;    ///< contact points, m (docs/model.md §3)
inline constexpr double kAngleTol = 1e-10;       ///< pitches and angles, rad
inline constexpr double kEquilibriumTol = 1e-9;  ///< force/moment residual relative to m·g
inline constexpr double kPenetrationTol =
    1e-9;  ///< a sampled robot point may be this far inside, m

inline constexpr double kStandEndTol = 1e-9;  ///< an end of footing::stand's intervals, m

}  // namespace footing::test
