// The floor: the hand model of bench/reference/numpy_vectorised.py written as tight C++, one pose
// at a time, against footing's library on the same q in the same process. Foot A at (q, h(q)), tip
// B assumed to be the second contact, found by Newton's method on the link angle; the statics in
// the reference's closed form; nothing certified (no other contact is looked for). It times both
// (medians of ROUNDS passes, one thread, CPU time), checks that they agree where the hand model
// holds, and prints one line per figure for bench/reference/compare.py to read.
//   hand_model SCENARIO.yaml FROM TO COUNT [ROUNDS]       (sinusoid and slope terrains)
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <limits>
#include <numbers>
#include <string>
#include <variant>
#include <vector>

#include "footing/analysis.hpp"
#include "footing/output.hpp"
#include "footing/scenario.hpp"
#include "footing/sweep.hpp"

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// What both Python references compute per pose (their FIELDS, mu_star once: one coefficient).
struct Row {
  double pitch, com_x, com_y, b_x, b_y;
  double n_a0, f_a0, n_b0, f_b0, mu_vertical;
  double mu_star, lambda_star, n_a, f_a, n_b, f_b;
  double lambda_lo, lambda_hi;
};

// A sinusoid A sin(k x + φ) + B, or a slope x tan θ (a = tan θ, k = 0).
struct Terrain {
  bool sinusoid;
  double a, k, phase, offset;
  double h(double x) const { return sinusoid ? a * std::sin(k * x + phase) + offset : a * x; }
  double dh(double x) const { return sinusoid ? a * k * std::cos(k * x + phase) : a; }
};

struct Robot {
  double spine, leg_a, leg_b, mass, gravity, com_x, com_y, mu, link, gamma;
};

// The roots of c2 x² + c1 x + c0 (NaN where none), as the reference's quadratic_roots.
std::array<double, 2> quadratic_roots(double c2, double c1, double c0) {
  const double disc = c1 * c1 - 4 * c2 * c0;
  const double root = disc >= 0 ? std::sqrt(disc) : kNaN;
  const double qq = -0.5 * (c1 + std::copysign(root, c1));
  return {c2 != 0 ? qq / c2 : kNaN, qq != 0 ? c0 / qq : kNaN};
}

[[gnu::noinline]] Row hand_pose(const Robot& r, const Terrain& t, double q) {
  const double L = r.link, xa = q, ya = t.h(q);
  double phi = std::atan2(t.h(xa + L) - ya, L);
  const auto step_at = [&](double p) {
    const double c = std::cos(p), s = std::sin(p), xb = xa + L * c;
    return (ya + L * s - t.h(xb)) / (L * c + t.dh(xb) * L * s);
  };
  for (int k = 0; k < 50; ++k) {
    const double step = step_at(phi);
    phi -= step;
    if (std::abs(step) <= 1e-14) break;
  }
  const double last = step_at(phi);
  phi = std::abs(last) <= 1e-12 ? phi - last : kNaN;
  Row o{};
  const double beta = phi - r.gamma, cb = std::cos(beta), sb = std::sin(beta);
  const double mx = xa - (cb * (-r.spine / 2) - sb * (-r.leg_a));
  const double my = ya - (sb * (-r.spine / 2) + cb * (-r.leg_a));
  const double xb = mx + cb * (r.spine / 2) - sb * (-r.leg_b);
  const double yb = my + sb * (r.spine / 2) + cb * (-r.leg_b);
  const double gx = mx + cb * r.com_x - sb * r.com_y, gy = my + sb * r.com_x + cb * r.com_y;
  o.pitch = beta, o.com_x = gx, o.com_y = gy, o.b_x = xb, o.b_y = yb;

  // Contact frames: outward normal n = (−h′, 1)/w, tangent t = (1, h′)/w.
  const double sa = t.dh(xa), sbl = t.dh(xb);
  const double wa = std::sqrt(1 + sa * sa), wb = std::sqrt(1 + sbl * sbl);
  const double na_x = -sa / wa, na_y = 1 / wa, ta_x = 1 / wa, ta_y = sa / wa;
  const double nb_x = -sbl / wb, nb_y = 1 / wb, tb_x = 1 / wb, tb_y = sbl / wb;
  const double weight = r.mass * r.gravity;
  const double ra = weight * (xb - gx) / (xb - xa), rb = weight - ra;
  const double na0 = ra * na_y, fa0 = ra * ta_y, nb0 = rb * nb_y, fb0 = rb * tb_y;
  o.n_a0 = na0, o.f_a0 = fa0, o.n_b0 = nb0, o.f_b0 = fb0;
  o.mu_vertical = na0 > 0 && nb0 > 0 ? std::max(std::abs(fa0) / na0, std::abs(fb0) / nb0) : kNaN;
  const double dx = xb - xa, dy = yb - ya, norm = std::sqrt(dx * dx + dy * dy);
  const double ux = dx / norm, uy = dy / norm;
  const double a_a = ux * ta_x + uy * ta_y, b_a = ux * na_x + uy * na_y;
  const double a_b = -(ux * tb_x + uy * tb_y), b_b = -(ux * nb_x + uy * nb_y);

  // μ*: the least of max(|f_A|/N_A, |f_B|/N_B) over its six candidate λ.
  std::array<double, 6> lam{-fa0 / a_a, -fb0 / a_b};
  for (int i = 0; i < 2; ++i) {
    const double sign = i == 0 ? 1.0 : -1.0;
    const auto roots = quadratic_roots(a_a * b_b - sign * a_b * b_a,
                                       fa0 * b_b + a_a * nb0 - sign * (fb0 * b_a + a_b * na0),
                                       fa0 * nb0 - sign * fb0 * na0);
    lam[2 + 2 * i] = roots[0], lam[3 + 2 * i] = roots[1];
  }
  double best = std::numeric_limits<double>::infinity(), at = kNaN;
  for (const double l : lam) {
    if (std::isnan(l)) continue;
    const double fa = fa0 + a_a * l, nfa = na0 + b_a * l, fb = fb0 + a_b * l, nfb = nb0 + b_b * l;
    const double g =
        std::max(nfa > 0 ? std::abs(fa) / nfa : HUGE_VAL, nfb > 0 ? std::abs(fb) / nfb : HUGE_VAL);
    if (g < best) best = g, at = l;
  }
  o.mu_star = std::isfinite(best) ? best : kNaN, o.lambda_star = at;
  o.n_a = na0 + b_a * at, o.f_a = fa0 + a_a * at, o.n_b = nb0 + b_b * at, o.f_b = fb0 + a_b * at;

  // [λ_lo, λ_hi] at μ: μ N_i ∓ f_i ≥ 0, each a half-line in λ.
  double lo = -HUGE_VAL, hi = HUGE_VAL;
  bool empty = false;
  const std::array<std::array<double, 4>, 2> cones{{{na0, fa0, b_a, a_a}, {nb0, fb0, b_b, a_b}}};
  for (const auto& [n0, f0, b, a] : cones)
    for (const double sign : {1.0, -1.0}) {
      const double alpha = r.mu * n0 - sign * f0, slope = r.mu * b - sign * a;
      if (slope > 0) lo = std::max(lo, -alpha / slope);
      if (slope < 0) hi = std::min(hi, -alpha / slope);
      empty |= slope == 0 && alpha < 0;
    }
  empty |= lo > hi;
  o.lambda_lo = empty || std::isinf(lo) ? kNaN : lo;
  o.lambda_hi = empty || std::isinf(hi) ? kNaN : hi;
  return o;
}

// A sink that keeps nothing: the library sweep's cost without writing.
class Discard : public footing::SweepSink {
 public:
  void write(const footing::SweepBlock& b, const std::string&) override { rows += b.rows; }
  long rows = 0;
};

// The process's CPU seconds of run(): one thread here, and on a machine shared with other work
// its own time, not theirs.
double seconds_of(auto&& run) {
  const auto now = [] {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  };
  const double t0 = now();
  run();
  return now() - t0;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

// The columns the references compute, as compare.py asks footing for them.
constexpr const char* kCompared =
    "q,status,contact_B_feature,body_contact,pitch,com_x,com_y,contact_B_x,contact_B_y,"
    "vertical_N_A,vertical_f_A,vertical_N_B,vertical_f_B,vertical_mu_required,mu_star_A,"
    "mu_star_B,lambda_at_mu_star,mu_star_N_A,mu_star_f_A,mu_star_N_B,mu_star_f_B,lambda_lo,"
    "lambda_hi";

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5 && argc != 6) {
    std::fprintf(stderr, "usage: hand_model SCENARIO.yaml FROM TO COUNT [ROUNDS]\n");
    return 2;
  }
  footing::ModelSpec spec;
  try {
    spec = footing::load_scenario(argv[1]).model;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hand_model: %s\n", e.what());
    return 2;
  }
  const footing::Model model = footing::compile(spec);
  const footing::Range range{std::atof(argv[2]), std::atof(argv[3]), std::atol(argv[4])};
  const int rounds = argc == 6 ? std::atoi(argv[5]) : 5;
  if (range.count < 2 || rounds < 1) {
    std::fprintf(stderr, "hand_model: COUNT must be at least 2 and ROUNDS at least 1\n");
    return 2;
  }
  const footing::RobotSpec& rs = spec.robot;
  if (rs.mu_static[0] != rs.mu_static[1]) {
    std::fprintf(stderr, "hand_model: the hand model takes one friction coefficient\n");
    return 2;
  }
  Terrain terrain{};
  if (const auto* s = std::get_if<footing::SinusoidSpec>(&spec.terrain))
    terrain = {true, s->amplitude, 2 * std::numbers::pi / s->period, s->phase, s->offset};
  else if (const auto* l = std::get_if<footing::SlopeSpec>(&spec.terrain))
    terrain = {false, std::tan(l->angle), 0, 0, 0};
  else {
    std::fprintf(stderr, "hand_model: the hand model is written for sinusoid and slope terrains\n");
    return 2;
  }
  const double d = rs.leg_lengths[1] - rs.leg_lengths[0];
  const Robot robot{rs.spine_length,
                    rs.leg_lengths[0],
                    rs.leg_lengths[1],
                    rs.mass,
                    model.gravity,
                    rs.com_offset[0],
                    rs.com_offset[1],
                    rs.mu_static[0],
                    std::hypot(rs.spine_length, d),
                    std::atan2(-d, rs.spine_length)};

  const long n = range.count;
  std::vector<Row> hand(static_cast<std::size_t>(n));
  std::vector<footing::Analysis> lib(static_cast<std::size_t>(n));
  const footing::SweepColumns columns = footing::parse_sweep_columns(kCompared);
  const footing::AnalysisOptions needs = footing::analysis_for_columns(columns);
  std::vector<double> t_hand, t_analyze, t_sweep;
  for (int r = 0; r < rounds; ++r) {
    t_hand.push_back(seconds_of([&] {
      for (long i = 0; i < n; ++i)
        hand[static_cast<std::size_t>(i)] = hand_pose(robot, terrain, range.at(i));
    }));
    t_analyze.push_back(seconds_of([&] {
      footing::Workspace ws;
      for (long i = 0; i < n; ++i)
        lib[static_cast<std::size_t>(i)] = footing::analyze(model, ws, range.at(i), needs);
    }));
    Discard sink;
    footing::SweepSpec what;
    what.q = range, what.columns = columns;
    footing::RunOptions one;
    one.threads = 1;
    t_sweep.push_back(seconds_of([&] { footing::sweep(model, what, one, sink); }));
  }

  // Agreement where the hand model holds: the pitch to 1e-10 rad, μ* to 1e-9.
  long valid = 0, disagree = 0;
  double worst_pitch = 0, worst_mu = 0;
  for (long i = 0; i < n; ++i) {
    const footing::Analysis& a = lib[static_cast<std::size_t>(i)];
    const footing::Pose& p = a.pose;
    if (p.status != footing::PoseStatus::ok || p.contacts[1].feature != footing::Feature::B_tip ||
        p.body_contact)
      continue;
    ++valid;
    const Row& h = hand[static_cast<std::size_t>(i)];
    const double dp = std::abs(h.pitch - p.pitch);
    const double dm = a.statics && a.statics->mu_star
                          ? std::abs(h.mu_star - (*a.statics->mu_star)[0])
                          : std::numeric_limits<double>::infinity();
    worst_pitch = std::max(worst_pitch, dp), worst_mu = std::max(worst_mu, dm);
    disagree += !(dp <= 1e-10 && dm <= 1e-9);
  }
  const auto ns = [&](const std::vector<double>& t) {
    return median(t) / static_cast<double>(n) * 1e9;
  };
  std::printf("poses %ld valid %ld disagree %ld max_pitch_diff %.3g max_mu_star_diff %.3g\n", n,
              valid, disagree, worst_pitch, worst_mu);
  std::printf("hand_model_ns %.2f\nfooting_analyze_ns %.2f\nfooting_sweep_ns %.2f\n", ns(t_hand),
              ns(t_analyze), ns(t_sweep));
  return disagree == 0 && valid > 0 ? 0 : 3;
}
