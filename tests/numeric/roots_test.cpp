// Certified root isolation (src/numeric/roots.*): every root of functions whose roots are known in
// closed form, simple and double, with the global bound alone and with Taylor's local bound; the
// guard; and the certified dip test. The local bound must cost fewer evaluations, never a root, and
// Halley's steps stop once their error bound says the root is found.
#include "numeric/roots.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

namespace footing::numeric {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kRootTol = 1e-14;       // a simple root, relative to max(1, |x|)
constexpr double kDoubleRootTol = 1e-7;  // a double root is defined only to about √ε

// sin(kx) − c on [a, b]: the roots (asin c + 2πn)/k and (π − asin c + 2πn)/k, in order.
std::vector<double> sine_roots(double k, double c, double a, double b) {
  std::vector<double> out;
  const double s = std::asin(c);
  for (double n = std::floor(k * a / (2 * kPi)) - 1; 2 * kPi * n / k <= b + 1; ++n)
    for (double r : {(s + 2 * kPi * n) / k, (kPi - s + 2 * kPi * n) / k})
      if (r >= a && r <= b) out.push_back(r);
  std::sort(out.begin(), out.end());
  return out;
}

struct Counted {
  double k, c;
  bool curvature;  // report f″
  mutable long calls = 0;
  ValueSlope operator()(double x) const {
    ++calls;
    ValueSlope v{std::sin(k * x) - c, k * std::cos(k * x)};
    if (curvature) v.d2f = -k * k * std::sin(k * x);
    return v;
  }
};

TEST(IsolateRoots, FindsEveryRootOfAShiftedSine) {
  for (double k : {1.0, 7.3, 60.0})
    for (double c : {0.0, 0.3, -0.77, 0.999})
      for (bool local : {false, true}) {
        const double a = -1.3, b = 2.9;
        const Counted f{k, c, local};
        const Certificate cert{k * k, local ? k * k * k : kInf};
        std::vector<double> got;
        isolate_roots(f, a, b, cert, 1e-9, got);
        const auto want = sine_roots(k, c, a, b);
        ASSERT_EQ(got.size(), want.size()) << "k = " << k << ", c = " << c << ", local " << local;
        for (std::size_t i = 0; i < want.size(); ++i)
          EXPECT_NEAR(got[i], want[i], kRootTol * std::max(1.0, std::abs(want[i])))
              << "k = " << k << ", c = " << c << ", root " << i;
      }
}

TEST(IsolateRoots, TaylorsLocalBoundCostsFewerEvaluations) {
  // A fast sine, barely crossing: the global bound k² forces small cells everywhere.
  const double k = 200.0, c = 0.995, a = 0.0, b = 1.0;
  const Counted global{k, c, false}, local{k, c, true};
  std::vector<double> r_global, r_local;
  isolate_roots(global, a, b, {k * k}, 1e-9, r_global);
  isolate_roots(local, a, b, {k * k, k * k * k}, 1e-9, r_local);
  ASSERT_EQ(r_global.size(), sine_roots(k, c, a, b).size());
  ASSERT_EQ(r_local.size(), r_global.size());
  EXPECT_LT(local.calls, global.calls);
}

// The evaluations of a search that decides every cell by its centre alone, for a function with no
// root in [a, b] (|f″| ≤ m2, |f‴| ≤ m3): the centre, then both halves unless the centre's value
// outweighs what f can change over the cell, or f′ cannot vanish there (f monotone: its ends,
// of one sign, decide it). The ends of [a, b] are not counted.
long centre_only_evaluations(const Counted& f, double a, double b, double m2, double m3) {
  const double w = 0.5 * (b - a), c = a + w;
  const ValueSlope v = f(c);
  const double d2 = std::abs(v.d2f);
  const double value = std::min(0.5 * m2 * w * w, (0.5 * d2 + m3 * w / 6) * w * w);
  const double slope = std::min(m2 * w, (d2 + 0.5 * m3 * w) * w);
  if (std::abs(v.f) > std::abs(v.df) * w + value || std::abs(v.df) > slope) return 1;
  return 1 + centre_only_evaluations(f, a, c, m2, m3) + centre_only_evaluations(f, c, b, m2, m3);
}

TEST(IsolateRoots, EachEndDecidesTheHalfNearerIt) {
  // sin(kx) − c with c just above 1: no root, and cells must be small near every crest. A cell's
  // ends decide its halves as its centre decides it whole: a search that lets them evaluates f at
  // fewer centres (about 0.85–0.9× here), and never at more.
  for (double k : {50.0, 200.0})
    for (double c : {1.001, 1.0001}) {
      const Counted f{k, c, true}, reference{k, c, true};
      std::vector<double> got;
      isolate_roots(f, 0.0, 1.0, {k * k, k * k * k}, 1e-9, got);
      EXPECT_TRUE(got.empty()) << "k = " << k << ", c = " << c;
      const long centres = centre_only_evaluations(reference, 0.0, 1.0, k * k, k * k * k);
      EXPECT_LE(static_cast<double>(f.calls), 0.93 * static_cast<double>(2 + centres))
          << "k = " << k << ", c = " << c << ": " << centres << " centres";
    }
}

TEST(IsolateRoots, HalleyStopsWhenItsErrorBoundIsBelowRounding) {
  // One root in a cell: f at its ends and centre, then Halley's steps. From the centre the first
  // step leaves an error near (|f‴/(6f′)| + (f″/(2f′))²)·e³, the second one far below rounding:
  // the bound says so, and f is not evaluated again to find a negligible third step.
  for (double k : {1.0, 7.3, 60.0})
    for (double c : {0.0, 0.3, -0.77, 0.5}) {
      const double root = std::asin(c) / k;
      const Counted f{k, c, true};
      std::vector<double> got;
      isolate_roots(f, root - 0.3 / k, root + 0.2 / k, {k * k, k * k * k}, 1e-9, got);
      ASSERT_EQ(got.size(), 1u) << "k = " << k << ", c = " << c;
      EXPECT_NEAR(got[0], root, 4e-16 * std::max(std::abs(root), 1 / k))
          << "k = " << k << ", c = " << c;
      EXPECT_LE(f.calls, 5) << "k = " << k << ", c = " << c;
    }
}

TEST(IsolateRoots, FindsADoubleRoot) {
  // sin²(x − r) touches zero at r + nπ without crossing it: tangencies. f″ = 2cos 2(x − r),
  // f‴ = −4 sin 2(x − r).
  for (double r : {0.4, 1.234567, -2.0})
    for (bool local : {false, true}) {
      const auto f = [r, local](double x) {
        const double s = std::sin(x - r), c = std::cos(x - r);
        ValueSlope v{s * s, 2 * s * c};
        if (local) v.d2f = 2 * (c * c - s * s);
        return v;
      };
      std::vector<double> got;
      isolate_roots(f, -3.0, 3.0, {2.0, local ? 4.0 : kInf}, 1e-9, got);
      std::vector<double> want;
      for (double n = -2; n <= 2; ++n)
        if (std::abs(r + n * kPi) <= 3.0) want.push_back(r + n * kPi);
      ASSERT_EQ(got.size(), want.size()) << "r = " << r;
      for (std::size_t i = 0; i < want.size(); ++i)
        EXPECT_NEAR(got[i], want[i], kDoubleRootTol) << "r = " << r;
    }
}

TEST(IsolateRoots, KeepsEveryRootWhereTheGuardIsNotPositive) {
  // sin x on [0.5, 13]: roots π, 2π, 3π, 4π; the guard cos x is ≤ 0 at the odd multiples of π.
  for (bool local : {false, true}) {
    const auto f = [local](double x) {
      ValueSlope v{std::sin(x), std::cos(x)};
      v.guard[0] = std::cos(x);
      if (local) v.dguard[0] = -std::sin(x);
      return v;
    };
    std::vector<double> got;
    isolate_roots(f, 0.5, 13.0, {1.0, kInf, {1.0, 0.0}, {1.0, kInf}}, 1e-9, got);
    for (double want : {kPi, 3 * kPi}) {
      const bool found = std::any_of(
          got.begin(), got.end(), [&](double x) { return std::abs(x - want) < kRootTol * want; });
      EXPECT_TRUE(found) << "root " << want << " with the guard's " << (local ? "local" : "global")
                         << " bound";
    }
    // Only roots: |sin x| within a few ulps of x.
    for (double x : got) EXPECT_LE(std::abs(std::sin(x)), 4e-16 * x) << x;
  }
}

TEST(IsolateRoots, WithinKeepsTheWholeSearchsCellsAndBitsAndEvaluatesLess) {
  // sin(kx) − c on [−1.3, 2.9], with the roots wanted only in a window: each root in it is found
  // with the bits the whole search gives it (the same cells, so the same bracket), every root
  // found is one of the whole search's, and cells wholly outside cost no evaluation.
  const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  int with_roots = 0;
  for (double k : {7.3, 60.0})
    for (double c : {0.3, -0.77})
      for (const auto& [lo, hi] :
           {std::pair{0.21, 0.83}, std::pair{-1.3, -0.9}, std::pair{2.0, 5.0}}) {
        const double a = -1.3, b = 2.9;
        const Counted whole_f{k, c, true}, within_f{k, c, true};
        const Certificate cert{k * k, k * k * k};
        std::vector<double> whole, within;
        isolate_roots(whole_f, a, b, cert, 1e-9, whole);
        isolate_roots(within_f, a, b, cert, 1e-9, within, {lo, hi});
        const auto want = sine_roots(k, c, std::max(lo, a), std::min(hi, b));
        with_roots += want.empty() ? 0 : 1;
        for (double r : want) {
          const auto near = [&](const std::vector<double>& v) {
            return std::find_if(v.begin(), v.end(), [&](double x) {
              return std::abs(x - r) < kRootTol * std::max(1.0, std::abs(r));
            });
          };
          const auto in_whole = near(whole), in_within = near(within);
          ASSERT_NE(in_whole, whole.end()) << r;
          ASSERT_NE(in_within, within.end())
              << "root " << r << " in [" << lo << ", " << hi << "] kept";
          EXPECT_EQ(bits(*in_within), bits(*in_whole))
              << "root " << r << ": the same bracket, the same bits";
        }
        for (double x : within)
          EXPECT_TRUE(std::any_of(whole.begin(), whole.end(), [&](double y) {
            return bits(x) == bits(y);
          })) << x;
        EXPECT_LT(within_f.calls, whole_f.calls)
            << "k = " << k << ", c = " << c << ", [" << lo << ", " << hi << "]";
      }
  EXPECT_GE(with_roots, 10) << "of 12 windows, these hold roots";
  // A window beside [a, b] costs nothing, not even the ends.
  const Counted beside{7.3, 0.3, true};
  std::vector<double> none;
  isolate_roots(beside, 0.0, 1.0, {7.3 * 7.3, 7.3 * 7.3 * 7.3}, 1e-9, none, {1.5, 2.0});
  EXPECT_TRUE(none.empty());
  EXPECT_EQ(beside.calls, 0);
}

TEST(DipsBelow, EachEndDecidesTheHalfNearerIt) {
  // sin(kx) − c stays above −1 − c − δ by δ at every trough: no dip, and cells must be small near
  // every trough. f − threshold is sin(kx) + 1 + δ, the reference's function.
  for (double k : {50.0, 200.0})
    for (double delta : {1e-3, 1e-4}) {
      const double c = 0.3;
      const Counted f{k, c, true}, reference{k, -1 - delta, true};
      EXPECT_FALSE(dips_below(f, 0.0, 1.0, {k * k, k * k * k}, -1 - c - delta, 1e-9))
          << "k = " << k;
      const long centres = centre_only_evaluations(reference, 0.0, 1.0, k * k, k * k * k);
      EXPECT_LE(static_cast<double>(f.calls), 0.93 * static_cast<double>(2 + centres))
          << "k = " << k << ", delta = " << delta << ": " << centres << " centres";
    }
}

TEST(DipsBelow, DecidesAMinimumJustAboveOrBelowTheThreshold) {
  // 1 + cos x − ε on [0, 2π] has its least value −ε at π.
  for (double eps : {1e-6, -1e-6, 1e-3, -1e-3})
    for (bool local : {false, true}) {
      const auto f = [eps, local](double x) {
        ValueSlope v{1 + std::cos(x) - eps, -std::sin(x)};
        if (local) v.d2f = -std::cos(x);
        return v;
      };
      EXPECT_EQ(dips_below(f, 0.0, 2 * kPi, {1.0, local ? 1.0 : kInf}, 0.0, 1e-12), eps > 0)
          << "eps = " << eps << ", local " << local;
    }
}

TEST(ClearOf, DecidesTheLeastOfAbsFJustAboveOrBelowTheMargin) {
  // |sin x + 1.5| on [0, 10] is least, 0.5, at 3π/2; |sin x − 0.2·(x − 3)| crosses zero.
  for (bool local : {false, true}) {
    const auto lifted = [local](double x) {
      ValueSlope v{std::sin(x) + 1.5, std::cos(x)};
      if (local) v.d2f = -std::sin(x);
      return v;
    };
    const Certificate cert{1.0, local ? 1.0 : kInf};
    for (double d : {1e-3, 1e-6}) {
      EXPECT_TRUE(clear_of(lifted, 0.0, 10.0, cert, 0.5 - d, 1e-12))
          << "local " << local << ", margin 0.5 − " << d;
      EXPECT_FALSE(clear_of(lifted, 0.0, 10.0, cert, 0.5 + d, 1e-12))
          << "local " << local << ", margin 0.5 + " << d;
    }
    const auto crossing = [local](double x) {
      ValueSlope v{std::sin(x) - 0.2 * (x - 3), std::cos(x) - 0.2};
      if (local) v.d2f = -std::sin(x);
      return v;
    };
    EXPECT_FALSE(clear_of(crossing, 0.0, 10.0, cert, 1e-9, 1e-12)) << "local " << local;
    // An empty interval has nothing to show; an end that is NaN shows nothing.
    EXPECT_TRUE(clear_of(crossing, 1.0, 0.0, cert, 1e-9, 1e-12));
    EXPECT_FALSE(
        clear_of(lifted, std::numeric_limits<double>::quiet_NaN(), 10.0, cert, 0.1, 1e-12));
  }
}

TEST(ClearOf, AGuardExcludesWhereItIsPositive) {
  // f = x on [−1, 1] is within 0.1 of zero only on |x| < 0.1, where the guard 0.25 − x² is
  // positive; with the margin 0.6, |f| ≤ 0.6 at x = 0.55, where the guard is negative.
  const auto f = [](double x) {
    ValueSlope v{x, 1.0, 0.0};
    v.guard[1] = 0.25 - x * x;
    v.dguard[1] = -2 * x;
    return v;
  };
  const Certificate cert{0.0, 0.0, {0.0, 2.0}, {kInf, 2.0}};
  EXPECT_TRUE(clear_of(f, -1.0, 1.0, cert, 0.1, 1e-12));
  EXPECT_FALSE(clear_of(f, -1.0, 1.0, cert, 0.6, 1e-12));
}

TEST(ClearOf, NeverClaimsWhatDenseSamplesContradict) {
  // Random sums of three sines shifted by about their amplitude (some cross zero, some do not),
  // random margins about their least |f|: whenever clear_of says |f| > margin, no sample of
  // 20 001 on [0, 1] may be within the margin; and where the samples' least |f| is clearly above
  // it (by 1 %, far above the sampling's error), clear_of must say so.
  std::mt19937_64 rng(20261218);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int cleared = 0, refused = 0;
  for (int trial = 0; trial < 400; ++trial) {
    double amp[3], freq[3], phase[3], m2 = 0, m3 = 0, sum = 0;
    for (int i = 0; i < 3; ++i) {
      amp[i] = unit(rng), freq[i] = 1 + 40 * unit(rng), phase[i] = 2 * kPi * unit(rng);
      m2 += amp[i] * freq[i] * freq[i], m3 += amp[i] * freq[i] * freq[i] * freq[i], sum += amp[i];
    }
    const double offset = (unit(rng) < 0.5 ? -1 : 1) * sum * (0.8 + 0.4 * unit(rng));
    const auto f = [&](double x) {
      ValueSlope v{offset, 0.0, 0.0};
      for (int i = 0; i < 3; ++i) {
        const double u = freq[i] * x + phase[i];
        v.f += amp[i] * std::sin(u), v.df += amp[i] * freq[i] * std::cos(u),
            v.d2f -= amp[i] * freq[i] * freq[i] * std::sin(u);
      }
      return v;
    };
    double least = kInf;
    for (int i = 0; i <= 20000; ++i) least = std::min(least, std::abs(f(i / 20000.0).f));
    const double margin = least * (0.5 + unit(rng));
    const bool clear = clear_of(f, 0.0, 1.0, {m2, m3}, margin, 1e-12);
    if (clear) {
      ++cleared;
      EXPECT_GT(least, margin) << "trial " << trial;
    } else {
      ++refused;
      if (least > 1e-3) {
        EXPECT_GT(margin, least / 1.01) << "trial " << trial << ": least |f| " << least;
      }
    }
  }
  EXPECT_GT(cleared, 50);
  EXPECT_GT(refused, 50);
}

}  // namespace
}  // namespace footing::numeric
