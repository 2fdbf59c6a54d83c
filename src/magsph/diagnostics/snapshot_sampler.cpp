#include "magsph/diagnostics/snapshot_sampler.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "magsph/io/hdf5_file.hpp"

namespace magsph {
namespace {

namespace fs = std::filesystem;
using Kind_ = XdmfWriter::AttributeKind;
using Type = XdmfWriter::NumberType;

bool has(const std::vector<std::string>& v, const char* name) {
  return std::find(v.begin(), v.end(), name) != v.end();
}

std::string file_name(std::int64_t step) {
  return fmt::format("snap_{:010d}.h5", step);
}

/// The step encoded in a snapshot file name, or -1.
std::int64_t step_of(const std::string& name) {
  if (name.size() != 18 || name.rfind("snap_", 0) != 0 || name.substr(15) != ".h5")
    return -1;
  try {
    return std::stoll(name.substr(5, 10));
  } catch (const std::exception&) {
    return -1;
  }
}

} // namespace

SnapshotSampler::SnapshotSampler(const Simulation& sim, const std::string& dir,
                                 std::optional<std::int64_t> resume_step)
    : dir_(dir), every_(sim.params().output.snapshot_every),
      fields_(sim.params().output.snapshot_fields), gzip_(sim.params().output.snapshot_compression),
      particles_index_("snapshots/particles.h5", "particles"),
      beads_index_("snapshots/beads.h5", "beads") {
  const fs::path folder = fs::path(dir_) / "snapshots";
  fs::create_directories(folder);
  std::vector<std::pair<std::int64_t, std::string>> kept;
  for (const auto& entry : fs::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    const std::int64_t step = step_of(name);
    if (step < 0)
      continue;
    if (!resume_step || step > *resume_step)
      fs::remove(entry.path()); // stale or after the checkpoint
    else
      kept.emplace_back(step, name);
  }
  std::sort(kept.begin(), kept.end());
  for (const auto& [step, name] : kept) {
    try {
      const Hdf5File f = Hdf5File::open_read((folder / name).string());
      add_to_index(name, f.read_attribute<double>("/", "time"),
                   static_cast<std::size_t>(f.read_attribute<std::int64_t>("/", "particles")),
                   static_cast<std::size_t>(f.read_attribute<std::int64_t>("/", "beads")));
    } catch (const IoError&) {
      fs::remove(folder / name); // cut short by a kill: that snapshot is lost, not the index
    }
  }
}

void SnapshotSampler::add_to_index(const std::string& file, double time, std::size_t particles,
                                   std::size_t beads) {
  XdmfWriter::Snapshot p;
  p.time = time;
  p.file = "snapshots/" + file;
  p.group = "/particles";
  p.points = particles;
  p.geometry = "x";
  if (has(fields_, "velocity"))
    p.attributes.push_back({"velocity", "v", Kind_::Vector, Type::Float64});
  if (has(fields_, "density"))
    p.attributes.push_back({"density", "rho", Kind_::Scalar, Type::Float64});
  if (has(fields_, "pressure"))
    p.attributes.push_back({"pressure", "p", Kind_::Scalar, Type::Float64});
  if (has(fields_, "kind"))
    p.attributes.push_back({"kind", "kind", Kind_::Scalar, Type::UInt8});
  if (has(fields_, "surface"))
    p.attributes.push_back({"surface", "surface", Kind_::Scalar, Type::Int32});
  particles_index_.add(p);
  particles_index_.write((fs::path(dir_) / "particles.xdmf").string());
  if (beads == 0)
    return;
  XdmfWriter::Snapshot b;
  b.time = time;
  b.file = "snapshots/" + file;
  b.group = "/beads";
  b.points = beads;
  b.geometry = "position";
  b.attributes = {{"orientation", "orientation", Kind_::Quaternion, Type::Float64},
                  {"velocity", "velocity", Kind_::Vector, Type::Float64},
                  {"angular_velocity", "angular_velocity", Kind_::Vector, Type::Float64},
                  {"force", "force", Kind_::Vector, Type::Float64},
                  {"torque", "torque", Kind_::Vector, Type::Float64}};
  beads_index_.add(b);
  beads_index_.write((fs::path(dir_) / "beads.xdmf").string());
}

void SnapshotSampler::sample(const Simulation& sim) {
  if (every_ > 0 && sim.step_index() % every_ == 0)
    write(sim);
}

void SnapshotSampler::write(const Simulation& sim) {
  const auto& s = sim.particles();
  const std::string name = file_name(sim.step_index());
  const fs::path path = fs::path(dir_) / "snapshots" / name;
  const fs::path tmp = path.string() + ".tmp";
  const Hdf5DatasetOptions opt{.gzip_level = gzip_, .shuffle = gzip_ > 0};
  const auto bodies = sim.bodies().bodies();
  const std::size_t first = static_cast<std::size_t>(sim.first_bead_body());
  const std::size_t beads = bodies.size() - first;
  {
    Hdf5File f = Hdf5File::create(tmp.string());
    f.write_attribute("/", "step", sim.step_index());
    f.write_attribute("/", "time", sim.time());
    f.write_attribute("/", "particles", static_cast<std::int64_t>(s.size()));
    f.write_attribute("/", "beads", static_cast<std::int64_t>(beads));
    f.write_attribute("/", "dx", sim.params().fluid.dx);
    f.write_attribute("/", "lx", sim.params().box.lx);
    f.write_attribute("/", "ly", sim.params().box.ly);
    f.write_attribute("/", "lz", sim.params().box.lz);
    f.write_attribute("/", "shear_rate", sim.params().flow.shear_rate);
    f.write_dataset("/particles/x", std::span<const Vec3>(s.x), opt);
    if (has(fields_, "velocity"))
      f.write_dataset("/particles/v", std::span<const Vec3>(s.v), opt);
    if (has(fields_, "density")) {
      std::vector<double> rho(s.size());
      for (std::size_t i = 0; i < s.size(); ++i)
        rho[i] = sim.derived().mass * s.d[i];
      f.write_dataset("/particles/rho", std::span<const double>(rho), opt);
    }
    if (has(fields_, "pressure")) {
      std::vector<double> p(s.size());
      for (std::size_t i = 0; i < s.size(); ++i)
        p[i] = sim.fluid().pressure(s.d[i]);
      f.write_dataset("/particles/p", std::span<const double>(p), opt);
    }
    if (has(fields_, "kind")) {
      std::vector<std::uint8_t> kind(s.size());
      for (std::size_t i = 0; i < s.size(); ++i)
        kind[i] = static_cast<std::uint8_t>(s.kind[i]);
      f.write_dataset("/particles/kind", std::span<const std::uint8_t>(kind), opt);
    }
    if (has(fields_, "surface"))
      f.write_dataset("/particles/surface", std::span<const std::int32_t>(s.surface), opt);
    f.write_dataset("/particles/id", std::span<const std::int64_t>(s.id), opt);
    std::vector<Vec3> pos, vel, omega, force, torque;
    std::vector<Quat4> q;
    for (std::size_t b = first; b < bodies.size(); ++b) {
      const RigidBody& r = bodies[b];
      pos.push_back(r.position), vel.push_back(r.velocity), omega.push_back(r.angular_velocity);
      force.push_back(r.force), torque.push_back(r.torque);
      q.push_back({r.orientation.w(), r.orientation.x(), r.orientation.y(), r.orientation.z()});
    }
    f.create_group("/beads");
    if (beads > 0) {
      f.write_dataset("/beads/position", std::span<const Vec3>(pos));
      f.write_dataset("/beads/orientation", std::span<const Quat4>(q));
      f.write_dataset("/beads/velocity", std::span<const Vec3>(vel));
      f.write_dataset("/beads/angular_velocity", std::span<const Vec3>(omega));
      f.write_dataset("/beads/force", std::span<const Vec3>(force));
      f.write_dataset("/beads/torque", std::span<const Vec3>(torque));
    }
    f.close();
  }
  fs::rename(tmp, path);
  add_to_index(name, sim.time(), s.size(), beads);
}

} // namespace magsph
