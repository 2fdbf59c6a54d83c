// Every field survives a snapshot and a checkpoint unchanged, and a run resumed from a
// checkpoint on two threads cuts the pair passes' rows where the run that wrote it did.
#include <gtest/gtest.h>

#include <filesystem>

#include "magsph/diagnostics/snapshot_sampler.hpp"
#include "magsph/io/checkpoint.hpp"
#include "magsph/io/hdf5_file.hpp"
#include "magsph/neighbour/verlet_list.hpp"
#include "support/temp_dir.hpp"

namespace magsph {
namespace {

namespace fs = std::filesystem;

SimulationParams small_case() {
  SimulationParams p;
  p.box.kind = BoxParams::Kind::Walls;
  p.box.lx = p.box.ly = p.box.lz = 3.6;
  p.fluid.dx = 0.3;
  p.flow.shear_rate = 0.2;
  p.flow.initial = FlowParams::Initial::Shear;
  BeadSpec b;
  b.center = {1.8, 1.8, 1.8};
  p.beads.beads = {b};
  p.output.snapshot_every = 5;
  return p;
}

TEST(OutputRoundTrip, SnapshotHoldsEveryField) {
  const testing_support::TempDir temp;
  const fs::path& dir = temp.path();
  Simulation sim(small_case());
  sim.advance(5);
  SnapshotSampler snap(sim, dir.string());
  snap.sample(sim);
  const Hdf5File f = Hdf5File::open_read((dir / "snapshots" / "snap_0000000005.h5").string());
  const auto& s = sim.particles();
  EXPECT_EQ(f.read_attribute<std::int64_t>("/", "step"), 5);
  EXPECT_EQ(f.read_attribute<double>("/", "time"), sim.time());
  const auto x = f.read_dataset<Vec3>("/particles/x");
  const auto v = f.read_dataset<Vec3>("/particles/v");
  const auto rho = f.read_dataset<double>("/particles/rho");
  const auto p = f.read_dataset<double>("/particles/p");
  const auto kind = f.read_dataset<std::uint8_t>("/particles/kind");
  const auto surface = f.read_dataset<std::int32_t>("/particles/surface");
  ASSERT_EQ(x.size(), s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    ASSERT_EQ(x[i].x, s.x[i].x);
    ASSERT_EQ(v[i].z, s.v[i].z);
    ASSERT_EQ(rho[i], sim.derived().mass * s.d[i]);
    ASSERT_EQ(p[i], sim.fluid().pressure(s.d[i]));
    ASSERT_EQ(kind[i], static_cast<std::uint8_t>(s.kind[i]));
    ASSERT_EQ(surface[i], s.surface[i]);
  }
  const RigidBody& bead = sim.bodies().bodies()[sim.first_bead_body()];
  EXPECT_EQ(f.read_dataset<Vec3>("/beads/position")[0].z, bead.position.z);
  EXPECT_EQ(f.read_dataset<Vec3>("/beads/angular_velocity")[0].y, bead.angular_velocity.y);
  EXPECT_EQ(f.read_dataset<Vec3>("/beads/torque")[0].y, bead.torque.y);
  EXPECT_EQ(f.read_dataset<Quat4>("/beads/orientation")[0][0], bead.orientation.w());
  EXPECT_TRUE(fs::exists(dir / "particles.xdmf"));
  EXPECT_TRUE(fs::exists(dir / "beads.xdmf"));
}

TEST(OutputRoundTrip, CheckpointRestoresTheDynamicStateExactly) {
  const testing_support::TempDir temp;
  const fs::path& dir = temp.path();
  Simulation sim(small_case());
  sim.advance(7);
  write_checkpoint(sim, dir.string(), "config text");
  const LoadedCheckpoint c = read_checkpoint(dir.string());
  EXPECT_EQ(c.config, "config text");
  const DynamicState a = sim.dynamic_state(), &b = c.state;
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.time, b.time);
  ASSERT_EQ(a.x.size(), b.x.size());
  for (std::size_t i = 0; i < a.x.size(); ++i) {
    ASSERT_EQ(a.x[i].y, b.x[i].y);
    ASSERT_EQ(a.v[i].x, b.v[i].x);
    ASSERT_EQ(a.a[i].z, b.a[i].z);
  }
  ASSERT_EQ(a.bodies.size(), b.bodies.size());
  for (std::size_t k = 0; k < a.bodies.size(); ++k) {
    EXPECT_EQ(a.bodies[k].position.x, b.bodies[k].position.x);
    EXPECT_EQ(a.bodies[k].angular_momentum.y, b.bodies[k].angular_momentum.y);
    EXPECT_EQ(a.bodies[k].force.x, b.bodies[k].force.x);
    EXPECT_EQ(a.bodies[k].orientation, b.bodies[k].orientation);
  }
  // A second simulation restored from it continues identically.
  Simulation copy(small_case());
  copy.restore(b);
  sim.advance(3);
  copy.advance(3);
  for (std::size_t i = 0; i < sim.particles().size(); ++i)
    ASSERT_EQ(sim.particles().v[i].x, copy.particles().v[i].x);
}

TEST(OutputRoundTrip, ACheckpointOnTwoThreadsKeepsTheRunsRowSplit) {
  // The split is set from the list at the start (and at each reorder, here none); the list is
  // rebuilt as the walls move, and a list built at the checkpoint splits elsewhere. The resumed
  // run must cut its rows where the uninterrupted one does, or its threads' sums differ.
  const testing_support::TempDir temp;
  SimulationParams p = small_case();
  p.flow.shear_rate = 0.5;
  p.threads = 2;
  p.neighbour.reorder_every = 0;
  Simulation sim(p);
  sim.advance(300);
  ASSERT_GT(sim.neighbours().builds(), 2) << "the list was rebuilt since the split was set";
  write_checkpoint(sim, temp.path().string(), "config text");
  const DynamicState saved = read_checkpoint(temp.path().string()).state;
  ASSERT_EQ(saved.row_split.size(), 3U);
  EXPECT_EQ(saved.row_split, sim.dynamic_state().row_split);
  VerletList fresh(sim.box(), sim.derived().r_cut, p.neighbour.skin_over_dx * p.fluid.dx);
  fresh.build(sim.particles().x, 2, sim.particles().kind);
  const std::vector<std::size_t> fresh_split = fresh.balanced_split(2);
  EXPECT_NE(fresh_split[1], static_cast<std::size_t>(saved.row_split[1]))
      << "the test needs a split that a list built at the checkpoint would not give";

  Simulation copy(p);
  copy.restore(saved);
  sim.advance(10);
  copy.advance(10);
  for (std::size_t i = 0; i < sim.particles().size(); ++i) {
    ASSERT_EQ(sim.particles().v[i].x, copy.particles().v[i].x) << i;
    ASSERT_EQ(sim.particles().x[i].z, copy.particles().x[i].z) << i;
  }
}

} // namespace
} // namespace magsph
