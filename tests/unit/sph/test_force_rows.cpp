// The force pass's fluid rows, in AVX-512 lanes where built (the last block of fewer than eight
// pairs on padded indices) or in the portable loop, give the portable pair terms summed and
// scattered in row order, bit for bit: a disordered periodic fluid whose rows end in blocks of
// every length, with and without the continuity rate. And the passes on several threads, each
// taking its own rows and a helper's private array reduced from its first row on, give the
// one-thread results to round-off, again on a second call.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "magsph/neighbour/thread_scratch.hpp"
#include "magsph/neighbour/verlet_list.hpp"
#include "magsph/run/simulation.hpp"
#include "magsph/sph/fluid_pair_term.hpp"
#include "support/sheared_box.hpp"

namespace magsph {
namespace {

struct Pass {
  std::vector<Vec3> a;
  std::vector<double> rate;
};

/// What the pass must give, written out: row i's pair terms in row order, each one's opposite
/// scattered to j as it comes, then the row's sum added to i.
Pass row_order_reference(const SphFluid& fluid, const Box& box, const VerletList& list,
                         const ParticleStore& s, bool with_rate) {
  const double rc2 = fluid.kernel().cutoff() * fluid.kernel().cutoff();
  const FluidPairConstants c{
      box, fluid.kernel(), 5.0 * fluid.params().eta0, 1.0 / fluid.params().mass, 1e-30 * rc2, 0.0};
  Pass out{std::vector<Vec3>(s.size()), std::vector<double>(s.size(), 0.0)};
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double inv_di2 = s.factors[i].inv_d2, p_over_di2 = s.factors[i].p_over_d2;
    double fx = 0.0, fy = 0.0, fz = 0.0, ri = 0.0;
    for (const std::uint32_t j : list.row(i)) {
      const Vec3 d = s.x[i] - s.x[j], u = s.v[i] - s.v[j];
      const Vec3 g = fluid_pair_term<false>(c, d, u, inv_di2 + s.factors[j].inv_d2,
                                            p_over_di2 + s.factors[j].p_over_d2);
      fx += g.x, fy += g.y, fz += g.z;
      out.a[j].x -= g.x, out.a[j].y -= g.y, out.a[j].z -= g.z;
      if (with_rate) {
        const double r = continuity_pair_term(c, d, u);
        ri += r;
        out.rate[j] += r;
      }
    }
    out.a[i].x += fx, out.a[i].y += fy, out.a[i].z += fz;
    out.rate[i] += ri;
  }
  return out;
}

TEST(ForceRows, EqualThePortablePairTermsSummedInRowOrder) {
  const Simulation sim(testing_support::disordered_box(BoxParams::Kind::Periodic, 2.0, 2.0, 2.5));
  ParticleStore s = sim.particles();
  for (std::size_t i = 0; i < s.size(); ++i) // a velocity field with every pair moving
    s.v[i] = Vec3{std::sin(3.0 * s.x[i].z), std::cos(2.0 * s.x[i].x), 0.3 * s.x[i].y};
  const VerletList list = testing_support::fresh_list(sim, s, 1);
  // Rows ending in a block of every length 1..8.
  std::array<std::size_t, 8> tails{};
  for (std::size_t i = 0; i < s.size(); ++i)
    if (const std::size_t m = list.fluid_count(i); m > 0)
      ++tails[m % 8];
  for (std::size_t r = 0; r < 8; ++r)
    EXPECT_GT(tails[r], 0U) << "no row of length " << r << " mod 8";

  ThreadScratch scratch;
  scratch.resize(1, s.size());
  sim.fluid().compute_density(list, s, scratch);
  for (const bool with_rate : {false, true}) {
    std::vector<double> rate(s.size());
    ParticleStore pass = s;
    sim.fluid().compute_forces(list, sim.surfaces(), pass, scratch, nullptr,
                               with_rate ? std::span<double>(rate) : std::span<double>());
    const Pass want = row_order_reference(sim.fluid(), sim.box(), list, s, with_rate);
    std::size_t moving = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      ASSERT_EQ(pass.a[i].x, want.a[i].x) << i;
      ASSERT_EQ(pass.a[i].y, want.a[i].y) << i;
      ASSERT_EQ(pass.a[i].z, want.a[i].z) << i;
      if (with_rate) {
        ASSERT_EQ(rate[i], want.rate[i]) << i;
      }
      moving += norm2(want.a[i]) > 0.0;
    }
    EXPECT_EQ(moving, s.size());
  }
}

/// The density, force (with the rate, and with the concentration gradient) and boundary-density
/// passes of \p s on \p threads threads, each pass called twice; the rows cut evenly or by
/// the list's balanced split.
struct Passes {
  std::vector<double> d, boundary_d, rate;
  std::vector<Vec3> a_rate, a_gradient, gradient;
};
Passes run_passes(const Simulation& sim, const VerletList& list, ParticleStore s, int threads,
                  bool balanced = false) {
  ThreadScratch scratch, gradient_scratch;
  scratch.resize(threads, s.size());
  if (balanced)
    scratch.set_split(list.balanced_split(threads));
  gradient_scratch.resize(threads, s.size());
  Passes out{{}, {}, std::vector<double>(s.size()), {}, {}, std::vector<Vec3>(s.size())};
  const SphFluid& fluid = sim.fluid();
  const SphFluid::ConcentrationOutput gradient{out.gradient, &gradient_scratch};
  for (int call = 0; call < 2; ++call) {
    fluid.compute_density(list, s, scratch);
    out.d = s.d;
    fluid.compute_forces(list, sim.surfaces(), s, scratch, nullptr, out.rate);
    out.a_rate = s.a;
    fluid.compute_forces(list, sim.surfaces(), s, scratch, &gradient);
    out.a_gradient = s.a;
    for (std::size_t i = 0; i < s.size(); ++i) // the fluid's d as continuity would leave it
      s.d[i] *= 1.01;
    fluid.compute_boundary_density(list, s, scratch);
    out.boundary_d = s.d;
  }
  return out;
}

void expect_close(const std::vector<double>& got, const std::vector<double>& want,
                  const char* what) {
  double scale = 0.0;
  for (const double w : want)
    scale = std::max(scale, std::abs(w));
  ASSERT_GT(scale, 0.0) << what;
  for (std::size_t i = 0; i < want.size(); ++i)
    ASSERT_NEAR(got[i], want[i], 1e-12 * scale) << what << " " << i;
}
void expect_close(const std::vector<Vec3>& got, const std::vector<Vec3>& want, const char* what) {
  for (int k = 0; k < 3; ++k) {
    std::vector<double> g, w;
    for (std::size_t i = 0; i < want.size(); ++i)
      g.push_back(got[i][k]), w.push_back(want[i][k]);
    expect_close(g, w, what);
  }
}

TEST(ForceRows, PassesOnSeveralThreadsGiveTheOneThreadResultsCallAfterCall) {
  // Between walls: fluid and boundary rows, every kind of pair; 3 threads cut the rows unevenly.
  const Simulation sim(testing_support::disordered_box(BoxParams::Kind::Walls, 2.0, 2.0, 2.5));
  ParticleStore s = sim.particles();
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.kind[i] == Kind::Fluid)
      s.v[i] = Vec3{std::sin(3.0 * s.x[i].z), std::cos(2.0 * s.x[i].x), 0.3 * s.x[i].y};
  const VerletList list = testing_support::fresh_list(sim, s, 1);
  const Passes one = run_passes(sim, list, s, 1);
  for (const int threads : {2, 3})
    for (const bool balanced : {false, true}) {
      SCOPED_TRACE(testing::Message() << threads << " threads, balanced " << balanced);
      const Passes several = run_passes(sim, list, s, threads, balanced);
      expect_close(several.d, one.d, "d");
      expect_close(several.boundary_d, one.boundary_d, "boundary d");
      expect_close(several.rate, one.rate, "dd/dt");
      expect_close(several.a_rate, one.a_rate, "a (with dd/dt)");
      expect_close(several.a_gradient, one.a_gradient, "a (with grad C)");
      expect_close(several.gradient, one.gradient, "grad C");
    }
}

} // namespace
} // namespace magsph
