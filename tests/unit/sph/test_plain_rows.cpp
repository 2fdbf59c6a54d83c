// Rows far from the periodic faces skip the minimum image (far_from_periodic_faces in
// fluid_pair_term.hpp): farther than the list radius from each. The passes with the usual skin,
// where the middle rows do, equal to the bit the passes with a skin so wide that the list radius is
// half the box, where no row may (the skin's extra pairs add exact zeros, in row order). And a
// position that is not wrapped into the box makes every row keep the minimum image. Density,
// forces, the continuity rate and the concentration gradient; periodic and between walls; 1 and 2
// threads.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "magsph/neighbour/thread_scratch.hpp"
#include "magsph/neighbour/verlet_list.hpp"
#include "magsph/run/simulation.hpp"
#include "support/sheared_box.hpp"

namespace magsph {
namespace {

/// 12 dx a side: the rows of the middle 2 dx skip the minimum image.
SimulationParams disordered(BoxParams::Kind kind) {
  return testing_support::disordered_box(kind, 3.0, 3.0, 3.0);
}

struct Passes {
  std::vector<double> d, rate;
  std::vector<Vec3> a, gradient;
};

/// Both passes on \p s with a list of the given skin, built from the positions \p list_x
/// (wrapped ones: the list's binning needs them), s.x by default.
Passes passes(const Simulation& sim, ParticleStore s, double skin, int threads,
              std::span<const Vec3> list_x = {}) {
  VerletList list(sim.box(), sim.derived().r_cut, skin);
  list.build(list_x.empty() ? std::span<const Vec3>(s.x) : list_x, threads, s.kind);
  ThreadScratch scratch, gradient_scratch;
  scratch.resize(threads, s.size());
  gradient_scratch.resize(threads, s.size());
  Passes out;
  sim.fluid().compute_density(list, s, scratch);
  out.d = s.d;
  out.rate.resize(s.size());
  sim.fluid().compute_forces(list, sim.surfaces(), s, scratch, nullptr, out.rate);
  out.a = s.a;
  out.gradient.resize(s.size());
  const SphFluid::ConcentrationOutput g{out.gradient, &gradient_scratch};
  sim.fluid().compute_forces(list, sim.surfaces(), s, scratch, &g);
  return out;
}

TEST(PlainRows, GiveThePassesOfTheMinimumImageToTheBit) {
  for (const auto kind : {BoxParams::Kind::Periodic, BoxParams::Kind::Walls})
    for (const int threads : {1, 2}) {
      const Simulation sim(disordered(kind));
      const ParticleStore& s = sim.particles();
      const double skin = 0.1 * sim.params().fluid.dx;
      const double radius = sim.derived().r_cut + skin, middle = 0.5 * sim.box().length().x;
      std::size_t far = 0;
      for (std::size_t i = 0; i < s.size(); ++i)
        far += s.kind[i] == Kind::Fluid && std::abs(s.x[i].x - middle) < middle - radius &&
               std::abs(s.x[i].y - middle) < middle - radius;
      ASSERT_GT(far, 20U) << "some rows skip the minimum image";
      const Passes plain = passes(sim, s, skin, threads);
      const Passes full = passes(sim, s, middle - sim.derived().r_cut, threads);
      for (std::size_t i = 0; i < s.size(); ++i) {
        ASSERT_EQ(plain.d[i], full.d[i]) << i;
        ASSERT_EQ(plain.rate[i], full.rate[i]) << i;
        for (int k = 0; k < 3; ++k) {
          ASSERT_EQ(plain.a[i][k], full.a[i][k]) << i;
          ASSERT_EQ(plain.gradient[i][k], full.gradient[i][k]) << i;
        }
      }
    }
}

TEST(PlainRows, AreNotTakenWhenAPositionIsNotWrapped) {
  // One particle moved by a box length: the same point, but outside [0, L). With every row on
  // the minimum image the pass sees the same pairs, up to the rounding of x + L - L. On two
  // threads the moved particle lies in the first thread's rows or in the second's: each
  // thread's check must reach every row.
  const Simulation sim(disordered(BoxParams::Kind::Periodic));
  const std::size_t n = sim.particles().size();
  const double skin = 0.1 * sim.params().fluid.dx;
  const Vec3 centre = sim.box().length() * 0.5;
  for (const int threads : {1, 2})
    for (const std::size_t half : {0, 1}) {
      SCOPED_TRACE(testing::Message() << threads << " threads, moved in half " << half);
      ParticleStore moved = sim.particles();
      // The particle nearest the centre in this half of the slots, among the rows that would
      // skip the minimum image.
      const std::size_t first = half * n / 2, last = (half + 1) * n / 2;
      std::size_t m = first;
      for (std::size_t i = first; i < last; ++i)
        if (norm2(moved.x[i] - centre) < norm2(moved.x[m] - centre))
          m = i;
      ASSERT_LT(norm(moved.x[m] - centre), 0.25 * centre.x) << "a middle row in each half";
      moved.x[m].x += sim.box().length().x;
      const Passes wrapped = passes(sim, sim.particles(), skin, threads);
      const Passes unwrapped = passes(sim, moved, skin, threads, sim.particles().x);
      for (std::size_t i = 0; i < n; ++i) {
        ASSERT_NEAR(wrapped.d[i], unwrapped.d[i], 1e-12 * wrapped.d[i]) << i;
        for (int k = 0; k < 3; ++k)
          ASSERT_NEAR(wrapped.a[i][k], unwrapped.a[i][k], 1e-9) << i;
      }
    }
}

} // namespace
} // namespace magsph
