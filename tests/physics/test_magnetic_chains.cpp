// Magnetic beads in the SPH fluid (paper §III-IV): two beads joining in a static field, the lag
// of a free-bead chain in a rotating field, a rigid chain tumbling in shear, and a chain in a
// field that co- or counter-rotates with the shear. Coarse resolutions (a/dx = 2) keep each
// test under a minute on one thread; docs/VALIDATION.md ("Magnetic chains") has the fuller
// runs and what the coarse resolution costs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "chain_setup.hpp"
#include "magsph/diagnostics/chain_sampler.hpp"
#include "magsph/magnetics/chain_analysis.hpp"
#include "magsph/magnetics/field_protocol.hpp"
#include "magsph/magnetics/magnetic_groups.hpp"
#include "magsph/run/simulation.hpp"
#include "measured.hpp"
#include "support/temp_dir.hpp"

namespace magsph {
namespace {

using testing_support::chain_in_quick_cell;
using testing_support::measured;
using testing_support::stiff_free_sound_speed;
using testing_support::straight_chain;

constexpr double kPi = std::numbers::pi;

/// Centres of the bead spheres, in the order they were listed.
std::vector<Vec3> bead_centres(const Simulation& sim) {
  std::vector<Vec3> c;
  for (const BeadSphere& s : sim.interactions().spheres())
    c.push_back(sim.surfaces()[s.surface].origin);
  return c;
}

/// Smallest surface gap between consecutive beads (a = 1).
double smallest_neighbour_gap(const Simulation& sim) {
  const std::vector<Vec3> c = bead_centres(sim);
  double gap = 1e300;
  for (std::size_t k = 0; k + 1 < c.size(); ++k)
    gap = std::min(gap, norm(sim.box().separation(c[k + 1], c[k])) - 2.0);
  return gap;
}

/// The gap s at which the repulsion of eq. (6), F_rep tau / (e^(tau s) - 1), balances the
/// attraction 2 F0 / (2 + s)^4 of two aligned beads (a = 1), by bisection.
double balance_gap(double f0, double f_rep, double tau) {
  double lo = 1e-8, hi = 0.5;
  for (int k = 0; k < 200; ++k) {
    const double s = 0.5 * (lo + hi);
    const double net = 2.0 * f0 / std::pow(2.0 + s, 4) - f_rep * tau / std::expm1(tau * s);
    (net > 0.0 ? hi : lo) = s;
  }
  return 0.5 * (lo + hi);
}

TEST(MagneticChains, TwoBeadsInAStaticFieldJoinAlongItAtTheRepulsionGap) {
  // Two free beads 0.5a apart, their line of centres 15 degrees off a static field along x:
  // the dipole torque turns the pair into the field and the attraction closes the gap until
  // the repulsion of eq. (6) balances 2 F0 / (R/a)^4 (aligned contact). Lubrication slows the
  // approach but sets no force at rest, so the end gap is the balance of the two laws.
  // The sound speed is the stiff 2 eta0 / (rho0 h) = 4 of the other tests. The EOS's
  // background pressure 0.0104 rho0 c_s^2 (rho_ref = 0.99 rho0) pushes on the beads everywhere
  // but in the dry neck between them; the beads push each other with it there
  // (fluid.body_background_pressure, docs/MODEL.md). Without that the pair is glued by 16% of
  // its attraction and the gap comes out 4.5% short (0.955).
  SimulationParams p;
  p.box.kind = BoxParams::Kind::Periodic;
  p.box.lx = 10.0;
  p.box.ly = p.box.lz = 5.0;
  p.fluid.dx = 0.5; // a/dx = 2
  p.fluid.eta0 = 1.0;
  p.fluid.sound_speed = 4.0;
  p.threads = 1;
  p.magnetics.field = MagneticParams::Field::Static;
  p.magnetics.direction = {1.0, 0.0, 0.0};
  p.magnetics.f0 = 8.0;
  const double tilt = 15.0 * kPi / 180.0;
  p.beads.beads = straight_chain(2, {5.0, 2.5, 2.5}, {std::cos(tilt), 0.0, std::sin(tilt)}, 2.5);
  Simulation sim(p);

  const double end_time = 120.0;
  double smallest = 1e300;
  while (sim.time() < end_time) {
    sim.step();
    smallest = std::min(smallest, smallest_neighbour_gap(sim));
  }
  const std::vector<Vec3> c = bead_centres(sim);
  const Vec3 r = sim.box().separation(c[1], c[0]);
  const double gap = norm(r) - 2.0;
  const double angle = std::atan2(std::hypot(r.y, r.z), std::abs(r.x));
  const double expected =
      balance_gap(p.magnetics.f0, p.repulsion.strength, 1.0 / p.repulsion.range);
  measured("static_pair_gap", gap);
  measured("static_pair_gap_expected", expected);
  measured("static_pair_gap_over_expected", gap / expected);
  measured("static_pair_smallest_gap", smallest);
  measured("static_pair_angle_to_field_deg", angle * 180.0 / kPi);
  // The gap is logarithmic in the force: ds/s = (dF/F) / (tau s) with tau s ~ 3.1, so 1% in
  // the gap is 3% of the attraction (the SPH pressure left in the neck decays as the fluid
  // relaxes; 0.05% at t = 120).
  EXPECT_NEAR(gap / expected, 1.0, 0.01);
  EXPECT_GT(smallest, 0.0);
  EXPECT_GT(smallest, 0.9 * expected); // no overshoot into the repulsion wall
  // Turning into the field is slow (the dipole torque F0 sin(2 psi)/8 against the rotational
  // drag of the pair, lubrication included, e-folds in ~50 T), so only most of the way.
  EXPECT_LT(angle, 0.2 * tilt);
}

/// The chain's orientation in the xz plane, unwrapped over turns, measured about +y (the
/// vorticity axis) whatever the field's sense: rotation_axes("xz", +1) = (x, -z).
class ChainAngle {
public:
  double operator()(const Simulation& sim) {
    const ChainShape shape = analyse_chain(bead_centres(sim), 1.0, sim.box());
    return unwrap_.update(angle_in_plane(shape.axis, u_, w_));
  }

private:
  Vec3 u_{1.0, 0.0, 0.0}, w_{0.0, 0.0, -1.0};
  AngleUnwrapper unwrap_;
};

/// A chain of n free beads (gaps 0.004a, near the balance of repulsion and attraction) along x
/// at the centre of a periodic box at rest, in a field of F0 = 16 rotating about +y at omega
/// from the phase \p phase (a = 1, eta0 = rho0 = 1, a/dx = 2).
SimulationParams chain_in_rotating_field(int n, Vec3 box, double omega, double phase) {
  SimulationParams p;
  p.box.kind = BoxParams::Kind::Periodic;
  p.box.lx = box.x;
  p.box.ly = box.y;
  p.box.lz = box.z;
  p.fluid.dx = 0.5;
  p.fluid.eta0 = 1.0;
  stiff_free_sound_speed(p);
  p.threads = 1;
  p.magnetics.field = MagneticParams::Field::Rotating;
  p.magnetics.f0 = 16.0;
  p.magnetics.omega = omega;
  p.magnetics.phase = phase;
  p.magnetics.plane = "xz";
  p.magnetics.sense = +1;
  p.beads.beads = straight_chain(n, box * 0.5, {1.0, 0.0, 0.0}, 2.004);
  return p;
}

struct LagRun {
  double lag = 0.0;         ///< mean lag field angle - theta over the window [rad]
  double sin2lag = 0.0;     ///< mean sin(2 lag) over the window
  double spread = 0.0;      ///< (max - min) / mean of the lag over the window
  double rate = 0.0;        ///< mean d theta / dt over the window [T^-1]
  double largest_lag = 0.0; ///< over the whole run [rad]
  double largest_gap = 0.0; ///< largest neighbour gap over the whole run [a]
  double end_time = 0.0;
};

/// Advances until the chain's angle passes theta_to (or until t_max, or until the lag passes
/// stop_lag) and averages the lag over theta in [theta_from, theta_to]: runs at different
/// omega_H are compared at the same orientations of the chain in the box (the periodic images
/// make the drag depend on the orientation).
LagRun follow_field(const SimulationParams& p, double theta_from, double theta_to, double t_max,
                    double stop_lag = 1e300) {
  Simulation sim(p);
  ChainAngle angle;
  LagRun r;
  double lag_min = 1e300, lag_max = -1e300, lag_sum = 0.0, sin_sum = 0.0;
  double t_first = 0.0, theta_first = 0.0, t_last = 0.0, theta_last = 0.0;
  int samples = 0;
  constexpr int kEvery = 8;
  double theta = angle(sim);
  while (theta < theta_to && sim.time() < t_max) {
    sim.advance(kEvery);
    theta = angle(sim);
    const double lag = p.magnetics.omega * sim.time() + p.magnetics.phase - theta;
    r.largest_lag = std::max(r.largest_lag, lag);
    const std::vector<Vec3> c = bead_centres(sim);
    for (std::size_t k = 0; k + 1 < c.size(); ++k)
      r.largest_gap = std::max(r.largest_gap, norm(sim.box().separation(c[k + 1], c[k])) - 2.0);
    if (lag > stop_lag)
      break;
    if (theta < theta_from || theta > theta_to)
      continue;
    if (samples == 0)
      t_first = sim.time(), theta_first = theta;
    t_last = sim.time(), theta_last = theta;
    lag_min = std::min(lag_min, lag);
    lag_max = std::max(lag_max, lag);
    lag_sum += lag;
    sin_sum += std::sin(2.0 * lag);
    ++samples;
  }
  r.end_time = sim.time();
  if (samples > 1) {
    r.lag = lag_sum / samples;
    r.sin2lag = sin_sum / samples;
    r.spread = (lag_max - lag_min) / r.lag;
    r.rate = (theta_last - theta_first) / (t_last - t_first);
  }
  return r;
}

// N = 3 at a/dx = 2 in a 10 x 5 x 10 periodic box: the CI-sized version of the lag table in
// docs/VALIDATION.md. Free-draining omega_c = F0 a^4 S_3 / (zeta_r (2a)^3) = 0.01879.
constexpr int kLagBeads = 3;
const Vec3 kLagBox{10.0, 5.0, 10.0};

TEST(MagneticChains, FreeChainFollowsARotatingFieldWithSin2LagLinearInOmega) {
  // Below the critical frequency the chain turns with the field at omega_H, a constant lag
  // behind it, with the magnetic torque F0 a^4 S_N sin(2 lag) / d^3 balancing the rotational
  // drag zeta_r omega_H: sin(2 lag) = omega_H / omega_c, linear in omega_H. The field starts
  // near the expected lag (phase) so the transient is short.
  const double omega_fd = critical_frequency(kLagBeads, 16.0, 1.0, 1.0);
  const double guess = 0.9 * omega_fd; // the lag table's omega_c at this resolution
  std::vector<double> omegas{0.25 * omega_fd, 0.5 * omega_fd};
  std::vector<LagRun> runs;
  for (const double w : omegas) {
    const double phase = 0.5 * std::asin(w / guess);
    runs.push_back(
        follow_field(chain_in_rotating_field(kLagBeads, kLagBox, w, phase), 0.15, 0.45, 400.0));
  }
  double ww = 0.0, ws = 0.0;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const LagRun& r = runs[k];
    const std::string tag = "lag_n3_omega" + std::to_string(k + 1);
    measured(tag + "_over_omega_c_fd", omegas[k] / omega_fd);
    measured(tag + "_lag", r.lag);
    measured(tag + "_sin2lag", r.sin2lag);
    measured(tag + "_lag_spread", r.spread);
    measured(tag + "_rate_over_omega", r.rate / omegas[k]);
    // Constant lag, the chain turning at omega_H: in the SPH runs the lag creeps up by 1-4%
    // per radian turned (docs/VALIDATION.md; the cause is not identified), so 4% over the
    // window; a lag drift of 4% of 0.15 rad over the 0.3 rad window is a 2% change of rate.
    EXPECT_LT(r.spread, 0.04) << tag;
    EXPECT_NEAR(r.rate / omegas[k], 1.0, 0.02) << tag;
    EXPECT_LT(r.largest_gap, 0.05) << tag; // it stays a chain
    ww += omegas[k] * omegas[k];
    ws += omegas[k] * r.sin2lag;
  }
  // Linear through the origin: sin(2 lag) / omega_H the same at both frequencies.
  const double linearity = (runs[1].sin2lag / omegas[1]) / (runs[0].sin2lag / omegas[0]);
  measured("lag_n3_linearity", linearity);
  EXPECT_NEAR(linearity, 1.0, 0.05);
  const double omega_c = ww / ws; // least squares: sin(2 lag) = omega_H / omega_c
  measured("lag_n3_omega_c", omega_c);
  measured("lag_n3_omega_c_over_free_draining", omega_c / omega_fd);
  // Against the free-draining estimate: hydrodynamic interactions lower the drag, the paper's
  // tangential lubrication and the periodic images raise it (docs); a factor outside
  // [0.7, 1.3] would be a wrong torque or drag, not these.
  EXPECT_GT(omega_c / omega_fd, 0.7);
  EXPECT_LT(omega_c / omega_fd, 1.3);
}

TEST(MagneticChains, FreeChainAboveTheCriticalFrequencyCannotFollowTheField) {
  // At 1.5 omega_c (free-draining) no lag satisfies sin(2 lag) = omega_H / omega_c: the lag
  // grows past pi/4, where the magnetic torque is largest, and the chain slips (or breaks up
  // once the beads lie more than 54.7 degrees off the field, where the dipoles repel).
  const double omega_fd = critical_frequency(kLagBeads, 16.0, 1.0, 1.0);
  const double omega = 1.5 * omega_fd;
  const LagRun r = follow_field(chain_in_rotating_field(kLagBeads, kLagBox, omega, 0.4), 1e9, 1e9,
                                150.0, 0.5 * kPi);
  measured("slip_n3_largest_lag", r.largest_lag);
  measured("slip_n3_largest_gap", r.largest_gap);
  measured("slip_n3_time_to_half_pi", r.end_time);
  EXPECT_GT(r.largest_lag, 0.5 * kPi); // far past pi/4: no synchronous rotation
}

/// A 3-bead chain along x at the centre of a 10 x 5 x 10 Couette cell (walls at z = 0, 10),
/// eta0 = rho0 = 1, a/dx = 2, started in the undisturbed shear.
SimulationParams chain_in_couette(double shear_rate, bool rigid) {
  SimulationParams p = chain_in_quick_cell(1.0, shear_rate, rigid ? 2.0 : 2.004);
  if (rigid)
    for (BeadSpec& b : p.beads.beads)
      b.rigid_group = 0;
  return p;
}

/// Mean rotation rate about +y [T^-1] over t in [t_from, t_to], from the chain's angle.
double mean_rotation_rate(const SimulationParams& p, double t_from, double t_to) {
  Simulation sim(p);
  ChainAngle angle;
  double theta_from = angle(sim), t_start = 0.0;
  while (sim.time() < t_from) {
    sim.advance(8);
    theta_from = angle(sim);
    t_start = sim.time();
  }
  double theta = theta_from;
  while (sim.time() < t_to) {
    sim.advance(8);
    theta = angle(sim);
  }
  return (theta - theta_from) / (sim.time() - t_start);
}

TEST(MagneticChains, RigidChainWithoutFieldTumblesSlowlyWithTheVorticity) {
  // A rigid rod in simple shear turns about the vorticity (+y) on a Jeffery orbit, fastest
  // when it lies along the gradient (gamma_dot r^2 / (r^2 + 1)) and slowest along the flow
  // (gamma_dot / (r^2 + 1)), which is where it starts: for any aspect ratio r_e between 1.5
  // and 5 that slow rate lies in [0.04, 0.31] gamma_dot, well below the gamma_dot / 2 of a
  // sphere. Re = gamma_dot (2aN)^2 / nu = 0.72. The full orbit: docs/VALIDATION.md.
  const double shear_rate = 0.02;
  const double rate = mean_rotation_rate(chain_in_couette(shear_rate, true), 10.0, 70.0);
  measured("tumbling_n3_rate_over_shear_rate", rate / shear_rate);
  EXPECT_GT(rate, 0.04 * shear_rate); // with the vorticity
  EXPECT_LT(rate, 0.31 * shear_rate); // a rod, not a sphere
}

TEST(MagneticChains, FieldRotatingWithTheShearSpeedsTheChainUpAndAgainstItReversesIt) {
  // A free 3-bead chain in shear (gamma_dot = omega_H = 0.45 omega_c, free-draining) and a
  // field rotating at omega_H = 2 (gamma_dot / 2) about +y (co) or -y (counter). The magnetic
  // torque is strong enough to hold the chain in step with the field either way: with the
  // shear it turns at omega_H, faster than gamma_dot / 2 (and 3.7 times as fast as a rigid
  // chain tumbles); against the shear it turns backwards. The field starts 0.2 rad ahead.
  const double shear_rate = 0.0085;
  SimulationParams p = chain_in_couette(shear_rate, false);
  p.magnetics.field = MagneticParams::Field::Rotating;
  p.magnetics.f0 = 16.0;
  p.magnetics.omega = shear_rate;
  p.magnetics.phase = 0.2;
  p.magnetics.plane = "xz";
  p.magnetics.sense = +1;
  const double co = mean_rotation_rate(p, 20.0, 80.0);
  p.magnetics.sense = -1;
  const double counter = mean_rotation_rate(p, 20.0, 80.0);
  measured("corotating_rate_over_omega_h", co / p.magnetics.omega);
  measured("corotating_rate_over_half_shear_rate", co / (0.5 * shear_rate));
  measured("counterrotating_rate_over_omega_h", counter / p.magnetics.omega);
  EXPECT_GT(co, 0.5 * shear_rate);
  // In step with the field: the shear torque, which depends on the orientation, moves the
  // lag, so the rate over a fraction of a turn is omega_H within a few per cent.
  EXPECT_NEAR(co / p.magnetics.omega, 1.0, 0.1);
  EXPECT_LT(counter, 0.0);                      // reversed
  EXPECT_GT(counter, -1.1 * p.magnetics.omega); // and no faster than the field
}

TEST(MagneticChains, ChainsCsvLagIsFieldAngleMinusThetaWhicheverWayTheBeadsAreListed) {
  // chains.csv's sign convention: lag = field angle - theta, positive when the chain trails the
  // field, theta measured in the field's plane and sense. The axis is headless: a chain along
  // x listed from +x to -x must give the same lag as one listed from -x to +x (not lag - pi).
  for (const double direction : {+1.0, -1.0}) {
    SimulationParams p = chain_in_rotating_field(3, kLagBox, 0.01, 0.3);
    p.beads.beads = straight_chain(3, kLagBox * 0.5, {direction, 0.0, 0.0}, 2.004);
    const Simulation sim(p);
    testing_support::TempDir dir;
    {
      ChainSampler sampler(sim, dir.path().string());
      sampler.sample(sim);
    }
    std::istringstream csv(testing_support::read_text(dir.path() / "chains.csv"));
    std::string header, row, cell;
    std::getline(csv, header);
    std::getline(csv, row);
    std::istringstream cells(row);
    std::vector<double> v;
    while (std::getline(cells, cell, ','))
      v.push_back(std::stod(cell));
    ASSERT_GE(v.size(), 6u) << row;
    EXPECT_NEAR(v[4], 0.3, 1e-12) << "field angle, direction " << direction;
    EXPECT_NEAR(v[5], 0.3, 1e-9) << "lag, direction " << direction; // the chain lies along x
  }
}

} // namespace
} // namespace magsph
