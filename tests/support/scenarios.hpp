// Scenarios for the pose tests: models from a terrain and a robot, a readable description, and
// the property tests' random terrains, robots and q.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <type_traits>
#include <variant>

#include "footing/model.hpp"

namespace footing::test {

inline Model make_model(const TerrainSpec& terrain, const RobotSpec& robot) {
  ModelSpec ms;
  ms.robot = robot;
  ms.terrain = terrain;
  return compile(ms);
}

inline RobotSpec robot(double Ls, double L1, double L2, Vec2 com = Vec2::Zero()) {
  RobotSpec r;
  r.spine_length = Ls;
  r.leg_lengths = {L1, L2};
  r.com_offset = {com.x(), com.y()};
  return r;
}

inline std::string describe_scenario(const TerrainSpec& t, const RobotSpec& r, double q) {
  std::ostringstream o;
  o.precision(17);
  std::visit(
      [&](const auto& s) {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, FlatSpec>) o << "flat";
        if constexpr (std::is_same_v<S, SlopeSpec>) o << "slope(" << s.angle << ")";
        if constexpr (std::is_same_v<S, ZigzagSpec>)
          o << "zigzag(" << s.angle << ", " << s.half_base << ", " << s.gap << ")";
        if constexpr (std::is_same_v<S, ZigzagFourierSpec>)
          o << "zigzag_fourier(" << s.angle << ", " << s.half_base << ", " << s.gap << ", "
            << s.harmonics << ")";
        if constexpr (std::is_same_v<S, SinusoidSpec>)
          o << "sinusoid(" << s.amplitude << ", " << s.period << ", " << s.phase << ", " << s.offset
            << ")";
        if constexpr (std::is_same_v<S, CylindersSpec>) {
          o << "cylinders(" << s.radius << ", " << s.gap << ", [";
          for (const Disc& d : s.discs) o << "(" << d.centre << ", " << d.radius << ")";
          o << "])";
        }
        if constexpr (std::is_same_v<S, PolylineSpec>) {
          o << "polyline[";
          for (const Vec2& p : s.points) o << "(" << p.x() << ", " << p.y() << ")";
          o << "]";
        }
      },
      t);
  o << " robot(Ls=" << r.spine_length << ", L1=" << r.leg_lengths[0] << ", L2=" << r.leg_lengths[1]
    << ", com=[" << r.com_offset[0] << ", " << r.com_offset[1] << "]) q=" << q;
  return o.str();
}

// ---------------------------------------------------------------------------------------------
// Property tests over random terrains, robots and q. Counts scale with FOOTING_PROPERTY_SCALE
// (default 1: a few thousand poses in all, under a minute in Release).

inline double property_scale() {
  const char* s = std::getenv("FOOTING_PROPERTY_SCALE");
  const double v = s ? std::atof(s) : 1.0;
  return v > 0 ? v : 1.0;
}

enum class RandomKind { flat, slope, zigzag, zigzag_fourier, sinusoid, cylinders, discs, polyline };

inline std::string to_string(RandomKind k) {
  switch (k) {
    case RandomKind::flat:
      return "flat";
    case RandomKind::slope:
      return "slope";
    case RandomKind::zigzag:
      return "zigzag";
    case RandomKind::zigzag_fourier:
      return "zigzag_fourier";
    case RandomKind::sinusoid:
      return "sinusoid";
    case RandomKind::cylinders:
      return "cylinders";
    case RandomKind::discs:
      return "discs";
    case RandomKind::polyline:
      return "polyline";
  }
  return "?";
}

struct RandomScenario {
  TerrainSpec terrain;
  RobotSpec robot;
  double q;
};

inline RandomScenario random_scenario(RandomKind kind, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const auto U = [&](double a, double b) { return a + (b - a) * u01(rng); };
  RandomScenario sc;
  sc.robot = robot(U(0.1, 0.4), U(0.02, 0.25), U(0.02, 0.25), Vec2(U(-0.05, 0.05), U(-0.05, 0.05)));
  sc.q = U(-0.5, 0.5);
  const auto gap = [&](double hi) { return u01(rng) < 0.25 ? 0.0 : U(0.0, hi); };
  switch (kind) {
    case RandomKind::flat:
      sc.terrain = FlatSpec{};
      break;
    case RandomKind::slope:
      sc.terrain = SlopeSpec{U(-1.2, 1.2)};
      break;
    case RandomKind::zigzag:
      sc.terrain = ZigzagSpec{U(0.1, 1.3), U(0.02, 0.3), gap(0.3)};
      break;
    case RandomKind::zigzag_fourier:
      sc.terrain = ZigzagFourierSpec{U(0.1, 1.0), U(0.03, 0.3), gap(0.3),
                                     std::uniform_int_distribution<int>(1, 20)(rng)};
      break;
    case RandomKind::sinusoid:
      sc.terrain =
          SinusoidSpec{U(0.0, 0.1), U(0.1, 1.0), U(0.0, 2 * std::numbers::pi), U(-0.1, 0.1)};
      break;
    case RandomKind::cylinders:
      sc.terrain = CylindersSpec{U(0.01, 0.15), gap(0.3), {}};
      break;
    case RandomKind::discs: {
      CylindersSpec c;
      double x = U(-0.7, -0.3);
      const int n = std::uniform_int_distribution<int>(1, 6)(rng);
      for (int i = 0; i < n; ++i) {
        const double r = U(0.01, 0.15);
        const double centre = x + gap(0.2) + r;
        c.discs.push_back({centre, r});
        x = centre + r;
      }
      std::shuffle(c.discs.begin(), c.discs.end(), rng);
      sc.terrain = c;
      sc.q = U(-0.8, x + 0.1);
      break;
    }
    case RandomKind::polyline: {
      PolylineSpec pl;
      pl.points.clear();
      double x = -0.6, y = U(-0.1, 0.1);
      pl.points.push_back({x, y});
      const int n = std::uniform_int_distribution<int>(2, 14)(rng);
      bool vertical = false;
      for (int i = 0; i < n; ++i) {
        if (!vertical && i > 0 && u01(rng) < 0.2) {
          // A vertical face up or down.
          y += (u01(rng) < 0.5 ? -1 : 1) * U(0.01, 0.12);
          vertical = true;
        } else {
          x += U(0.01, 0.2);
          y += U(-0.1, 0.1);
          vertical = false;
        }
        pl.points.push_back({x, y});
      }
      if (vertical) pl.points.push_back({x + U(0.01, 0.2), y});
      sc.q = U(pl.points.front().x() - 0.05, pl.points.back().x() + 0.05);
      sc.terrain = pl;
      break;
    }
  }
  return sc;
}

}  // namespace footing::test
