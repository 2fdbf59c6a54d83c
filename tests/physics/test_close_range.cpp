// Close-range interactions in the SPH fluid (paper §II C): lubrication (eqs. 4-5, split
// semi-implicitly) and repulsion (eq. 6) together with the resolved SPH flow, against exact
// Stokes-flow resistances. docs/VALIDATION.md, "Close-range interactions", has the fuller
// tables (examples/validation/{squeeze,wall,lubrication}_*.toml) and the reasons for each
// tolerance.
//
// Driven beads move with their prescribed velocity, so the lubrication split never changes
// them: the force they feel is the SPH force (RigidBody::force after the gather; repulsion is
// switched off) plus the lubrication force of eqs. (4)-(5) at the current gap, computed here
// from lubrication_resistance() exactly as the split would use it. The SPH part does not
// depend on the lubrication cut-off s_c, so one run gives the total for any s_c.
//
// References:
//  - sphere approaching a plane wall: Brenner (1961), exact bispherical series;
//  - two equal spheres approaching each other: Brenner's free-surface series (equal to
//    X^A_11 - X^A_12 of Jeffrey & Onishi 1984 at gap s when the plane is at s/2);
//  - two equal spheres sliding past each other without rotating: Y^A_11 - Y^A_12 tabulated
//    by Townsend (2018/2023, Jeffrey & Onishi near field corrected, Wilson's Lamb-method mid
//    field); the X values of the same table check our series to 1e-6.
// Every reference is checked against its known limits in ReferenceSolutionsHaveTheirLimits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "magsph/interactions/lubrication.hpp"
#include "magsph/interactions/repulsion.hpp"
#include "magsph/run/simulation.hpp"
#include "measured.hpp"

namespace magsph {
namespace {

using testing_support::measured;
constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The paper's resolution and fluid (DESIGN.md §2): a = 1, dx = 0.3 (a/dx = 3.33), eta0 = 0.5.
constexpr double kRadius = 1.0;
constexpr double kDx = 0.3;
constexpr double kEta0 = 0.5;
// c_s = 3 keeps the time step at the viscous bound (0.0225 < 0.25 dx / c_s = 0.025) while the
// gap pressures of the squeeze runs, p ~ 3 eta0 a (2V) / (2 s^2), stay below 2% of rho0 c_s^2
// at s = dx.
constexpr double kSoundSpeed = 3.0;

// ---------------------------------------------------------------------------------------
// Exact references
// ---------------------------------------------------------------------------------------

/// Brenner (1961): F = 6 pi eta a V lambda for a sphere moving normal to a plane at centre
/// distance h = h_over_a a; a rigid wall, or a free surface (equivalently the mirror sphere
/// approaching at gap 2(h - a)). cosh(alpha) = h/a and
///   lambda = 4/3 sinh(alpha) sum_{n>=1} n(n+1)/((2n-1)(2n+3)) [N_n / D_n - 1],
/// with k = 2n + 1, for the wall
///   N = 2 sinh(k alpha) + k sinh(2 alpha),  D = 4 sinh^2((n + 1/2) alpha) - k^2 sinh^2 alpha,
/// and for the free surface
///   N = 4 cosh^2((n + 1/2) alpha) + k^2 sinh^2 alpha,  D = 2 sinh(k alpha) - k sinh(2 alpha).
double brenner_series(double h_over_a, bool free_surface) {
  const double al = std::acosh(h_over_a);
  const double sh = std::sinh(al);
  double sum = 0.0;
  for (int n = 1; n < 1000000; ++n) {
    const double k = 2.0 * n + 1.0;
    const double weight = n * (n + 1.0) / ((2.0 * n - 1.0) * (2.0 * n + 3.0));
    double ratio = 0.0;
    if (free_surface) {
      const double ch = std::cosh((n + 0.5) * al);
      ratio = (4.0 * ch * ch + k * k * sh * sh) / (2.0 * std::sinh(k * al) - k * std::sinh(2 * al));
    } else {
      const double s = std::sinh((n + 0.5) * al);
      ratio = (2.0 * std::sinh(k * al) + k * std::sinh(2 * al)) / (4.0 * s * s - k * k * sh * sh);
    }
    const double term = weight * (ratio - 1.0);
    sum += term;
    if (!std::isfinite(ratio) || (n > 5 && std::abs(term) < 1e-15 * std::abs(sum)))
      break;
  }
  return 4.0 / 3.0 * sh * sum;
}

/// Sphere approaching a rigid plane at gap s: F / (6 pi eta a V).
double wall_resistance(double gap) {
  return brenner_series(1.0 + gap / kRadius, false);
}
/// Two equal spheres approaching each other, each at speed V, gap s: F / (6 pi eta a V) =
/// X^A_11 - X^A_12.
double squeeze_resistance(double gap) {
  return brenner_series(1.0 + 0.5 * gap / kRadius, true);
}

/// Townsend's table for equal spheres (lambda = 1) at s' = r/a = 2 + s/a: the two-sphere
/// resistance functions X^A_11 - X^A_12 and Y^A_11 - Y^A_12 (F / (6 pi eta a V) for each
/// sphere when they move at +-V along, or across, the line of centres without rotating).
struct TableRow {
  double gap, x, y;
};
constexpr TableRow kTownsend[] = {
    {0.05, 6.67965088 + 6.03161686, 1.50311680 + 0.774182446},
    {0.10, 4.03209762 + 3.38119748, 1.39300628 + 0.659875260},
    {0.20, 2.64104859 + 1.98449420, 1.28803765 + 0.546750955},
    {0.30, 2.14662002 + 1.48451322, 1.23065676 + 0.481539733},
    {0.40, 1.88607530 + 1.21851553, 1.19255411 + 0.435937314},
    {0.50, 1.72266708 + 1.04975157, 1.16486469 + 0.401078913},
    {1.00, 1.36847960 + 0.670175041, 1.09210175 + 0.297175858},
    {2.00, 1.16947014 + 0.427211856, 1.04330302 + 0.204476858},
};

double tabulated_sliding_resistance(double gap) {
  for (const TableRow& r : kTownsend)
    if (std::abs(r.gap - gap) < 1e-9)
      return r.y;
  ADD_FAILURE() << "no tabulated Y^A at gap " << gap;
  return 1.0;
}

// ---------------------------------------------------------------------------------------
// Set-ups and measurements
// ---------------------------------------------------------------------------------------

SimulationParams close_range_params(BoxParams::Kind kind, double lx, double ly, double lz) {
  SimulationParams p;
  p.box.kind = kind;
  p.box.lx = lx, p.box.ly = ly, p.box.lz = lz;
  p.fluid.dx = kDx;
  p.fluid.rho0 = 1.0;
  p.fluid.eta0 = kEta0;
  p.fluid.sound_speed = kSoundSpeed;
  return p;
}

/// The lubrication law as BeadInteractions builds it, with cut-off \p cutoff_gap (in a).
LubricationLaw law_with_cutoff(const SimulationParams& p, double cutoff_gap) {
  return {p.fluid.eta0, cutoff_gap * kRadius, p.lubrication.min_gap * kRadius,
          p.lubrication.shifted};
}

/// One sample of a driven approach: the gap and the SPH force resisting the motion, in units
/// of 6 pi eta0 a V (per sphere).
struct Sample {
  double gap = 0.0, sph = 0.0;
};

/// Mean SPH resistance over the samples with |gap - s| <= half_width.
double sph_near(const std::vector<Sample>& samples, double s, double half_width) {
  double sum = 0.0;
  int n = 0;
  for (const Sample& x : samples)
    if (std::abs(x.gap - s) <= half_width)
      sum += x.sph, ++n;
  EXPECT_GT(n, 0) << "no sample near gap " << s;
  return n > 0 ? sum / n : std::numeric_limits<double>::quiet_NaN();
}

/// The comparison at one gap. The periodic (or walled) box changes the outer flow; we take
/// that change as additive and measure it at a reference gap s_ref > s_c, where the
/// lubrication is off: offset = SPH(s_ref) - exact(s_ref). Then
///   corrected total(s) = SPH(s) - offset + lubrication(s),   ratio = corrected / exact(s).
struct Comparison {
  double gap, sph, lubrication, exact, raw_ratio, ratio;
};

Comparison compare(double gap, double sph, double lubrication, double exact, double offset) {
  return {gap,
          sph,
          lubrication,
          exact,
          (sph + lubrication) / exact,
          (sph - offset + lubrication) / exact};
}

// ---------------------------------------------------------------------------------------
// The references themselves
// ---------------------------------------------------------------------------------------

TEST(CloseRange, ReferenceSolutionsHaveTheirLimits) {
  // Sphere-plane: lambda = a/s + (1/5) ln(a/s) + 0.971 + O(s ln s) near contact (Cox &
  // Brenner 1967), lambda = 1 + 9a/(8h) + (9a/(8h))^2 + O(h^-3) far away (Lorentz, Faxen).
  for (const double s : {1e-3, 1e-4}) {
    const double near = kRadius / s + 0.2 * std::log(kRadius / s);
    EXPECT_NEAR(wall_resistance(s) - near, 0.971, 0.01) << "s = " << s;
  }
  EXPECT_NEAR(wall_resistance(1e-4) * 1e-4, 1.0, 5e-4); // F s / (6 pi eta a^2 V) -> 1
  for (const double h : {50.0, 200.0}) {
    const double x = 9.0 / (8.0 * h);
    EXPECT_NEAR(wall_resistance(h - 1.0), 1.0 + x + x * x, 5.0 * x * x * x) << "h = " << h;
  }
  // Two spheres approaching: per unit relative velocity 2V the force is
  // 6 pi eta a^2 [1/(4s) + (9/40) ln(a/s) + O(1)] (Jeffrey & Onishi's leading terms, the ones
  // the code uses), so lambda - [a/(2s) + (9/20) ln(a/s)] tends to a constant.
  const double c3 = squeeze_resistance(1e-3) - (500.0 + 0.45 * std::log(1e3));
  const double c4 = squeeze_resistance(1e-4) - (5000.0 + 0.45 * std::log(1e4));
  measured("squeeze_series_constant_1e-3", c3);
  EXPECT_NEAR(c3, c4, 0.02);
  EXPECT_GT(c3, 1.0);
  EXPECT_LT(c3, 1.7);
  // Far apart, spheres approaching each other resist more: 1 + 3a/(2r) + O(r^-2). (Two spheres
  // moving the same way, Stimson & Jeffery's case, have 1 - 3a/(2r): the other sign.)
  for (const double r : {40.0, 160.0}) {
    const double lambda = squeeze_resistance(r - 2.0);
    EXPECT_NEAR(lambda, 1.0 + 1.5 / r, 3.0 / (r * r)) << "r = " << r;
  }
  // Our series against Townsend's independently computed table.
  for (const TableRow& row : kTownsend)
    EXPECT_NEAR(squeeze_resistance(row.gap) / row.x, 1.0, 2e-6) << "gap " << row.gap;
  // The tangential table against its near-contact law, (1/3) ln(a/s) + const: the step from
  // s = 0.1 to 0.05 is ln(2)/3 up to the O(s ln s) terms.
  EXPECT_NEAR(tabulated_sliding_resistance(0.05) - tabulated_sliding_resistance(0.1),
              std::log(2.0) / 3.0, 0.015);
}

// ---------------------------------------------------------------------------------------
// 1. Two free beads pushed together by a constant force
// ---------------------------------------------------------------------------------------

/// Beads of radius a on the x axis of a periodic box, pushed together by +-F = 1 from a gap of
/// 0.3a, with the default dt (the fluid's viscous bound) and the default semi-implicit
/// lubrication.
SimulationParams pushed_pair_params() {
  SimulationParams p = close_range_params(BoxParams::Kind::Periodic, 7.2, 5.4, 5.4);
  const double force = 1.0, s0 = 0.3, x0 = 3.6, half = kRadius + 0.5 * s0;
  BeadSpec b;
  b.radius = kRadius;
  b.center = {x0 - half, 2.7, 2.7};
  b.force = {force, 0.0, 0.0};
  p.beads.beads.push_back(b);
  b.center = {x0 + half, 2.7, 2.7};
  b.force = {-force, 0.0, 0.0};
  p.beads.beads.push_back(b);
  return p;
}

TEST(CloseRange, PushedPairSettlesWhereRepulsionBalancesThePush) {
  // At rest the fluid exerts nothing, so the gap settles where eq. (6) balances F:
  // F = F_rep tau / (e^(tau s) - 1), s_eq = ln(1 + F_rep tau / F) / tau = 3.10e-3 a at
  // F = 1 (the paper's F0 = 1.18 is of this size). The approach is lubrication-limited,
  // ds/dt ~ -4 F s / (6 pi eta0 a^2), e-folding in 2.4 time units.
  const SimulationParams p = pushed_pair_params();
  const double force = 1.0;
  Simulation sim(p);
  ASSERT_EQ(sim.derived().dt.limiting, "viscous");
  const double dt = sim.dt();

  const double tau = 1.0 / (p.repulsion.range * kRadius);
  const double s_eq = std::log1p(p.repulsion.strength * tau / force) / tau;
  const LubricationLaw law = law_with_cutoff(p, p.lubrication.cutoff_gap);
  const double mu = 0.5 * sim.bodies().bodies()[0].mass; // reduced mass of the pair

  struct Row {
    double t, gap, sph;
  };
  std::vector<Row> rows;
  double min_gap = kInf, max_speed = 0.0, max_sph_after_contact = 0.0;
  const auto steps = static_cast<std::int64_t>(std::ceil(30.0 / dt));
  for (std::int64_t k = 0; k <= steps; ++k) {
    if (k > 0)
      sim.step();
    const auto bodies = sim.bodies().bodies();
    const double gap =
        norm(sim.box().separation(bodies[1].position, bodies[0].position)) - 2.0 * kRadius;
    // The fluid's force resisting the approach (body force minus the repulsion).
    const double rep =
        repulsion_force(gap, {p.repulsion.strength, tau, p.repulsion.min_gap * kRadius, kInf});
    const double sph = 0.5 * (-bodies[0].force.x + bodies[1].force.x) - rep;
    ASSERT_TRUE(std::isfinite(gap) && std::isfinite(sph)) << "step " << k;
    rows.push_back({sim.time(), gap, sph});
    min_gap = std::min(min_gap, gap);
    max_speed = std::max({max_speed, norm(bodies[0].velocity), norm(bodies[1].velocity)});
    if (min_gap < 2.0 * s_eq)
      max_sph_after_contact = std::max(max_sph_after_contact, std::abs(sph));
  }

  // Approach speed against the quasi-steady balance F = F_sph + |f(s)| (-ds/dt), at gaps
  // where the split is accurate (c = dt |f| / (2 mu) << 1), and where it is not.
  auto approach_ratio = [&](double s, double& c) {
    std::size_t i = 1;
    while (i + 1 < rows.size() && rows[i].gap > s)
      ++i;
    const double dsdt = (rows[i + 1].gap - rows[i - 1].gap) / (rows[i + 1].t - rows[i - 1].t);
    const double f = -lubrication_resistance(kRadius, kRadius, rows[i].gap, law).normal;
    c = 0.5 * dt * f / mu;
    return dsdt / (-(force - rows[i].sph) / f);
  };
  double c = 0.0;
  const double ratio_01 = approach_ratio(0.1, c);
  measured("push_approach_speed_over_quasi_steady_at_0.1a", ratio_01);
  measured("push_split_factor_at_0.1a", (c * c + 2 * c + 2) / (2 + c));
  const double ratio_001 = approach_ratio(0.01, c);
  measured("push_approach_speed_over_quasi_steady_at_0.01a", ratio_001);
  measured("push_split_factor_at_0.01a", (c * c + 2 * c + 2) / (2 + c));
  EXPECT_NEAR(ratio_01, 1.0, 0.1); // lubrication-limited where dt resolves it

  // Settled: the mean gap over the last 2 time units, against s_eq.
  double sum = 0.0;
  int n = 0;
  for (const Row& r : rows)
    if (r.t > sim.time() - 2.0)
      sum += r.gap, ++n;
  const double settled = sum / n;
  measured("push_s_eq_expected", s_eq);
  measured("push_settled_gap_over_s_eq", settled / s_eq);
  measured("push_min_gap_over_s_eq", min_gap / s_eq);
  measured("push_max_bead_speed", max_speed);
  measured("push_max_sph_force_near_contact_over_F", max_sph_after_contact / force);
  // 2%: a residual SPH force of the disordered particles near the contact of a few per cent
  // of F shifts the balance by (dF/F) F / (tau F) ~ 1% of s_eq (the measured settled SPH force
  // is 1-2% of F).
  EXPECT_NEAR(settled / s_eq, 1.0, 0.02);
  // No overlap and no overshoot below the balance: the approach is overdamped.
  EXPECT_GT(min_gap, 0.9 * s_eq);
  // No blow-up: the beads never move faster than the free-draining speed F / (6 pi eta0 a).
  EXPECT_LT(max_speed, force / (6.0 * kPi * kEta0 * kRadius));
  // No burst at contact: fluid particles caught in the gap narrower than dx between the beads
  // are coupled to both beads more stiffly than the step resolves; without the no-slip bound
  // (fluid.no_slip_bound = false) their velocity flips sign from step to step and grows, and
  // the SPH force on the beads reaches 11-13 F (docs/VALIDATION.md, "Close-range
  // interactions"). With it the fluid's force after contact stays a small part of F, and
  // the watch on the beads' force sees no step-to-step alternation.
  EXPECT_LT(max_sph_after_contact, 0.5 * force);
  EXPECT_EQ(sim.force_alternation().episodes(), 0);
}

TEST(CloseRange, WithoutTheNoSlipBoundThePushedPairsForceAlternatesAndIsWatched) {
  // The pair above with fluid.no_slip_bound = false: from contact (t ~ 14) the caught
  // particles' velocity flips sign from step to step, and the watch on the beads' force
  // (force_alternation.hpp) counts it; before contact it sees nothing.
  SimulationParams p = pushed_pair_params();
  p.fluid.no_slip_bound = false;
  Simulation sim(p);
  while (sim.time() < 20.0)
    sim.step();
  measured("push_unbounded_alternation_episodes",
           static_cast<double>(sim.force_alternation().episodes()));
  measured("push_unbounded_alternation_first_time", sim.force_alternation().first_time());
  EXPECT_GE(sim.force_alternation().episodes(), 1);
  EXPECT_GT(sim.force_alternation().first_time(), 10.0);
}

// ---------------------------------------------------------------------------------------
// 2. and 3. Driven normal approach: a sphere toward a wall, two spheres toward each other
// ---------------------------------------------------------------------------------------

/// The lubrication cut-offs compared: the default s_c = 0.5a, and s_c = dx (0.3a), the gap
/// below which the SPH stops resolving the gap flow at this resolution (VALIDATION.md).
constexpr double kDefaultCutoff = 0.5;
constexpr double kResolutionCutoff = kDx / kRadius;

/// Runs a driven approach until the gap is \p end_gap; \p gap_of and \p sph_of read the
/// simulation (the SPH force resisting the motion, per sphere, in units of 6 pi eta0 a V).
template <class Gap, class Sph>
std::vector<Sample> drive(Simulation& sim, double end_gap, Gap gap_of, Sph sph_of) {
  std::vector<Sample> samples;
  for (;;) {
    const double gap = gap_of(sim);
    EXPECT_TRUE(std::isfinite(gap));
    samples.push_back({gap, sph_of(sim)});
    if (!(gap > end_gap))
      break;
    sim.step();
  }
  return samples;
}

/// Prints and returns the comparisons at \p gaps for both cut-offs.
struct ApproachResult {
  std::vector<Comparison> by_default, by_resolution;
  double offset = 0.0;
};

template <class Exact, class Lub>
ApproachResult compare_approach(const std::vector<Sample>& samples, const char* name,
                                const std::vector<double>& gaps, double s_ref, Exact exact,
                                Lub lubrication) {
  ApproachResult r;
  r.offset = sph_near(samples, s_ref, 0.02 * s_ref) - exact(s_ref);
  measured(std::string(name) + "_sph_at_s_ref", sph_near(samples, s_ref, 0.02 * s_ref));
  measured(std::string(name) + "_box_offset", r.offset);
  for (const double s : gaps) {
    const double sph = sph_near(samples, s, 0.05 * s);
    const double ex = exact(s);
    r.by_default.push_back(compare(s, sph, lubrication(s, kDefaultCutoff), ex, r.offset));
    r.by_resolution.push_back(compare(s, sph, lubrication(s, kResolutionCutoff), ex, r.offset));
    const std::string at = std::string(name) + "_s" + std::to_string(s).substr(0, 4);
    measured(at + "_exact", ex);
    measured(at + "_sph", sph);
    measured(at + "_lub_default", r.by_default.back().lubrication);
    measured(at + "_raw_ratio_default", r.by_default.back().raw_ratio);
    measured(at + "_ratio_default", r.by_default.back().ratio);
    measured(at + "_ratio_sc_dx", r.by_resolution.back().ratio);
  }
  return r;
}

/// The checks shared by the wall and the pair: \p near gaps are lubrication-dominated,
/// \p resolved gaps are above s_c (SPH only), \p between are the gaps 0.1a-0.4a where the
/// 15% target of the issue is not met at this resolution (VALIDATION.md, open item): there a
/// 35% band only catches gross breakage (a missing or doubled lubrication term moves the
/// ratio by more than 50% at 0.1a-0.2a).
void check_ratios(const std::vector<Comparison>& comparisons, const std::vector<double>& near,
                  const std::vector<double>& resolved, const char* what) {
  auto in = [](const std::vector<double>& list, double g) {
    return std::any_of(list.begin(), list.end(), [&](double x) { return std::abs(x - g) < 1e-9; });
  };
  for (const Comparison& c : comparisons) {
    if (in(near, c.gap) || in(resolved, c.gap)) {
      EXPECT_NEAR(c.ratio, 1.0, 0.15) << what << ", gap " << c.gap;
    } else {
      EXPECT_NEAR(c.ratio, 1.0, 0.35) << what << ", gap " << c.gap;
    }
  }
}

TEST(CloseRange, SphereDrivenTowardAWallFollowsBrenner) {
  // A sphere driven at V toward the bottom wall of a still walled box (5.4 x 5.4 x 4.8 a,
  // 9 072 particles), from a gap of 1.0a down to 0.02a, dt at the viscous bound. Total force
  // = SPH force on the bead + the sphere-plane lubrication f(s) V. Re = rho0 V a / eta0 =
  // 0.02. The box offset is measured at s_ref = 0.8a (t = 20, after the start-up transient).
  SimulationParams p = close_range_params(BoxParams::Kind::Walls, 5.4, 5.4, 4.8);
  p.repulsion.enabled = false; // hydrodynamics only (repulsion is 1e-4 of it at 0.02a anyway)
  const double v = 0.01, s0 = 1.0;
  BeadSpec b;
  b.radius = kRadius;
  b.center = {2.7, 2.7, kRadius + s0};
  b.motion = Motion::Driven;
  b.velocity = {0.0, 0.0, -v};
  p.beads.beads = {b};
  Simulation sim(p);
  ASSERT_EQ(sim.derived().dt.limiting, "viscous");
  const int bead = sim.first_bead_body();
  const double scale = 6.0 * kPi * kEta0 * kRadius * v;
  const std::vector<Sample> samples = drive(
      sim, 0.02,
      [&](const Simulation& s) { return s.bodies().bodies()[bead].position.z - kRadius; },
      [&](const Simulation& s) { return s.bodies().bodies()[bead].force.z / scale; });
  auto lubrication = [&](double s, double cutoff) {
    return -lubrication_resistance(kRadius, kInf, s, law_with_cutoff(p, cutoff)).normal * v / scale;
  };
  const std::vector<double> gaps{0.02, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
  const ApproachResult r =
      compare_approach(samples, "wall", gaps, 0.8, wall_resistance, lubrication);

  // F s / (6 pi eta0 a^2 V) -> 1 as s -> 0 (Brenner: 1.035 at 0.02a, 1.079 at 0.05a).
  const Comparison& c02 = r.by_default.front();
  const double fs = (c02.sph - r.offset + c02.lubrication) * 0.02;
  measured("wall_Fs_over_6pi_eta_a2_V_at_0.02a", fs);
  EXPECT_NEAR(fs, wall_resistance(0.02) * 0.02, 0.05); // 5%: the SPH part is 9% of the total
  check_ratios(r.by_default, {0.02, 0.05}, {0.5, 0.6}, "wall, default s_c = 0.5a");
  // This registry does not alternate at the default dt (wall_approach.toml's does, from
  // 0.446a: docs/VALIDATION.md, item 2).
  EXPECT_EQ(sim.force_alternation().episodes(), 0);
}

TEST(CloseRange, SqueezedPairFollowsTheTwoSphereResistance) {
  // Two spheres driven toward each other at +-V along x in a periodic box (9 x 6 x 6 a,
  // 12 000 particles), from a gap of 1.3a down to 0.05a. The force on each, SPH plus
  // lubrication f(s) 2V, against X^A_11 - X^A_12. Re = 0.02. Box offset at s_ref = 1.0a.
  SimulationParams p = close_range_params(BoxParams::Kind::Periodic, 9.0, 6.0, 6.0);
  p.repulsion.enabled = false;
  const double v = 0.01, s0 = 1.3, half = kRadius + 0.5 * s0;
  BeadSpec b;
  b.radius = kRadius;
  b.motion = Motion::Driven;
  b.center = {4.5 - half, 3.0, 3.0};
  b.velocity = {v, 0.0, 0.0};
  p.beads.beads.push_back(b);
  b.center = {4.5 + half, 3.0, 3.0};
  b.velocity = {-v, 0.0, 0.0};
  p.beads.beads.push_back(b);
  Simulation sim(p);
  ASSERT_EQ(sim.derived().dt.limiting, "viscous");
  const double scale = 6.0 * kPi * kEta0 * kRadius * v;
  const std::vector<Sample> samples = drive(
      sim, 0.05,
      [&](const Simulation& s) {
        const auto bodies = s.bodies().bodies();
        return norm(s.box().separation(bodies[1].position, bodies[0].position)) - 2.0 * kRadius;
      },
      [&](const Simulation& s) {
        const auto bodies = s.bodies().bodies();
        return 0.5 * (-bodies[0].force.x + bodies[1].force.x) / scale;
      });
  auto lubrication = [&](double s, double cutoff) {
    return -lubrication_resistance(kRadius, kRadius, s, law_with_cutoff(p, cutoff)).normal *
           (2.0 * v) / scale;
  };
  const std::vector<double> gaps{0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.7};
  const ApproachResult r =
      compare_approach(samples, "squeeze", gaps, 1.0, squeeze_resistance, lubrication);
  check_ratios(r.by_default, {0.05}, {0.5, 0.7}, "squeeze, default s_c = 0.5a");
  // With the lubrication cut off where the SPH stops resolving the gap, s_c = dx, the issue's
  // 15% holds at every gap from 0.05a to 0.5a (measured 0.92-1.08; docs/VALIDATION.md, open
  // item A: the paper's s_c = 0.5a counts the flow between dx and 0.5a twice).
  for (const Comparison& c : r.by_resolution)
    EXPECT_NEAR(c.ratio, 1.0, 0.15) << "squeeze, s_c = dx, gap " << c.gap;
  // No jump across the default cut-off: the ratio just inside and just outside s_c.
  const double below = sph_near(samples, 0.48, 0.01) + lubrication(0.48, kDefaultCutoff);
  const double above = sph_near(samples, 0.52, 0.01);
  const double jump =
      (below - r.offset) / squeeze_resistance(0.48) - (above - r.offset) / squeeze_resistance(0.52);
  measured("squeeze_ratio_jump_across_s_c", jump);
  EXPECT_LT(std::abs(jump), 0.05);
}

} // namespace
} // namespace magsph
