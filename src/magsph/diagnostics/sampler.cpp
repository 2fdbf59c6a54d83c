#include "magsph/diagnostics/sampler.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "magsph/diagnostics/chain_sampler.hpp"
#include "magsph/diagnostics/fluid_measures.hpp"
#include "magsph/diagnostics/stress_planes.hpp"

namespace magsph {
namespace {

std::vector<CsvSeries::Column> series_columns(bool walls) {
  std::vector<CsvSeries::Column> c{{"step", ""},
                                   {"time", "T"},
                                   {"kinetic_energy", "M L^2 T^-2"},
                                   {"max_density_deviation", ""},
                                   {"superficial_vx", "L T^-1"}};
  if (walls) {
    c.push_back({"fx_bottom", "M L T^-2"});
    c.push_back({"fx_top", "M L T^-2"});
    c.push_back({"eta_over_eta0", ""});
  }
  return c;
}

std::vector<CsvSeries::Column> profile_columns(const Simulation& sim, int bins) {
  std::vector<CsvSeries::Column> c{{"step", ""}, {"time", "T"}};
  const VelocityProfile prof = velocity_profile(sim, bins);
  for (int b = 0; b < bins; ++b)
    c.push_back({fmt::format("vx@z={:.6g}", prof.z[b]), "L T^-1"});
  return c;
}

/// open_series(), except that a file the run directory lacks (written by an older version, or
/// turned on at the resume) is started afresh rather than resumed.
CsvSeries open_series_or_start(const std::string& path, std::vector<CsvSeries::Column> columns,
                               std::optional<std::int64_t> resume_step) {
  return open_series(path, std::move(columns),
                     std::filesystem::exists(path) ? resume_step : std::nullopt);
}

} // namespace

CsvSeries open_series(const std::string& path, std::vector<CsvSeries::Column> columns,
                      std::optional<std::int64_t> resume_step) {
  return resume_step ? CsvSeries::resume(path, std::move(columns), *resume_step)
                     : CsvSeries(path, std::move(columns));
}

FluidSeriesSampler::FluidSeriesSampler(const Simulation& sim, const std::string& path,
                                       std::optional<std::int64_t> resume_step)
    : walls_(sim.params().box.kind == BoxParams::Kind::Walls),
      csv_(open_series(path, series_columns(walls_), resume_step)) {}

void FluidSeriesSampler::sample(const Simulation& sim) {
  std::vector<double> row{static_cast<double>(sim.step_index()), sim.time(), kinetic_energy(sim),
                          max_density_deviation(sim), superficial_velocity(sim).x};
  if (walls_) {
    const WallShear w = wall_shear(sim);
    row.insert(row.end(), {w.force_bottom.x, w.force_top.x, w.eta_over_eta0});
  }
  csv_.write(row);
}

ProfileSampler::ProfileSampler(const Simulation& sim, const std::string& path, int bins,
                               std::optional<std::int64_t> resume_step)
    : bins_(bins), csv_(open_series(path, profile_columns(sim, bins), resume_step)) {}

void ProfileSampler::sample(const Simulation& sim) {
  const VelocityProfile prof = velocity_profile(sim, bins_);
  std::vector<double> row{static_cast<double>(sim.step_index()), sim.time()};
  row.insert(row.end(), prof.vx.begin(), prof.vx.end());
  csv_.write(row);
}

StressPlanesSampler::StressPlanesSampler(const Simulation& sim, const std::string& path, int planes,
                                         std::optional<std::int64_t> resume_step,
                                         const std::string& profile_path)
    : planes_(planes), csv_(open_series_or_start(path,
                                                 {{"step", ""},
                                                  {"time", "T"},
                                                  {"planes", ""},
                                                  {"pressure_part", ""},
                                                  {"viscous_part", ""},
                                                  {"total", ""}},
                                                 resume_step)) {
  if (profile_path.empty())
    return;
  std::vector<CsvSeries::Column> c{{"step", ""}, {"time", "T"}};
  for (const char* part : {"pressure", "viscous"})
    for (int k = 0; k < planes; ++k)
      c.push_back({fmt::format("{}@z={:.6g}", part, plane_height(sim, k, planes)), ""});
  profile_.emplace(open_series_or_start(profile_path, std::move(c), resume_step));
}

void StressPlanesSampler::sample(const Simulation& sim) {
  const PlaneStress s = plane_stress(sim, planes_);
  csv_.write({static_cast<double>(sim.step_index()), sim.time(), static_cast<double>(s.planes),
              s.pressure, s.viscous, s.pressure + s.viscous});
  if (profile_) {
    std::vector<double> row{static_cast<double>(sim.step_index()), sim.time()};
    row.insert(row.end(), s.pressure_at.begin(), s.pressure_at.end());
    row.insert(row.end(), s.viscous_at.begin(), s.viscous_at.end());
    profile_->write(row);
  }
}

BeadSampler::BeadSampler(const Simulation&, const std::string& path,
                         std::optional<std::int64_t> resume_step)
    : csv_(open_series(path,
                       {{"step", ""},
                        {"time", "T"},
                        {"body", ""},
                        {"x", "L"},
                        {"y", "L"},
                        {"z", "L"},
                        {"vx", "L T^-1"},
                        {"vy", "L T^-1"},
                        {"vz", "L T^-1"},
                        {"wx", "T^-1"},
                        {"wy", "T^-1"},
                        {"wz", "T^-1"},
                        {"fx", "M L T^-2"},
                        {"fy", "M L T^-2"},
                        {"fz", "M L T^-2"},
                        {"tx", "M L^2 T^-2"},
                        {"ty", "M L^2 T^-2"},
                        {"tz", "M L^2 T^-2"}},
                       resume_step)) {}

void BeadSampler::sample(const Simulation& sim) {
  const auto bodies = sim.bodies().bodies();
  for (int b = sim.first_bead_body(); b < static_cast<int>(bodies.size()); ++b) {
    const RigidBody& r = bodies[b];
    csv_.write({static_cast<double>(sim.step_index()), sim.time(),
                static_cast<double>(b - sim.first_bead_body()), r.position.x, r.position.y,
                r.position.z, r.velocity.x, r.velocity.y, r.velocity.z, r.angular_velocity.x,
                r.angular_velocity.y, r.angular_velocity.z, r.force.x, r.force.y, r.force.z,
                r.torque.x, r.torque.y, r.torque.z});
  }
}

std::vector<std::unique_ptr<Sampler>> default_samplers(const Simulation& sim,
                                                       const std::string& dir,
                                                       std::optional<std::int64_t> resume_step) {
  std::vector<std::unique_ptr<Sampler>> out;
  out.push_back(std::make_unique<FluidSeriesSampler>(sim, dir + "/series.csv", resume_step));
  const SimulationParams& p = sim.params();
  out.push_back(std::make_unique<ProfileSampler>(sim, dir + "/profile.csv", p.output.profile_bins,
                                                 resume_step));
  if (writes_stress_planes(p))
    out.push_back(std::make_unique<StressPlanesSampler>(
        sim, dir + "/stress_planes.csv", p.output.stress_planes, resume_step,
        p.output.stress_profile ? dir + "/stress_profile.csv" : ""));
  if (!p.beads.beads.empty())
    out.push_back(std::make_unique<BeadSampler>(sim, dir + "/beads.csv", resume_step));
  for (const BeadSpec& b : p.beads.beads)
    if (b.chain >= 0) {
      out.push_back(std::make_unique<ChainSampler>(sim, dir, resume_step));
      break;
    }
  return out;
}

} // namespace magsph
