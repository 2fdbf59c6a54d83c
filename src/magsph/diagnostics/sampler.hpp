#pragma once
/// \file sampler.hpp
/// Diagnostics are observers on a schedule, not code inside the stepper: the runner calls
/// each sampler every `every` steps (and at the start and the end of a run).

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "magsph/io/csv_series.hpp"
#include "magsph/run/simulation.hpp"

namespace magsph {

class Sampler {
public:
  virtual ~Sampler() = default;
  virtual void sample(const Simulation& sim) = 0;
};

/// series.csv: step, time, kinetic energy, largest density deviation and, with walls, the
/// tangential wall forces and eta(t)/eta0 of eq. (11).
class FluidSeriesSampler final : public Sampler {
public:
  FluidSeriesSampler(const Simulation& sim, const std::string& path,
                     std::optional<std::int64_t> resume_step = std::nullopt);
  void sample(const Simulation& sim) override;

private:
  bool walls_;
  CsvSeries csv_;
};

/// profile.csv: step, time, then the mean v_x of the fluid in each z bin (column vx_k names
/// the bin centre z_k in its unit; the bin centres are listed in the header).
class ProfileSampler final : public Sampler {
public:
  ProfileSampler(const Simulation& sim, const std::string& path, int bins,
                 std::optional<std::int64_t> resume_step = std::nullopt);
  void sample(const Simulation& sim) override;

private:
  int bins_;
  CsvSeries csv_;
};

/// stress_planes.csv (walls with shear): step, time, the planes used, and the fluid's shear
/// stress across planes of constant z split into its pressure and viscous parts and their sum,
/// in units of eta0 gamma_dot (diagnostics/stress_planes.hpp). A resumed run that has no such
/// file (written by an older version) starts one at the resume step.
class StressPlanesSampler final : public Sampler {
public:
  /// With \p profile_path, also stress_profile.csv: step, time, then each plane's pressure
  /// and viscous parts (`pressure@z=...`, `viscous@z=...`), NaN at a plane not used.
  StressPlanesSampler(const Simulation& sim, const std::string& path, int planes,
                      std::optional<std::int64_t> resume_step = std::nullopt,
                      const std::string& profile_path = "");
  void sample(const Simulation& sim) override;

private:
  int planes_;
  CsvSeries csv_;
  std::optional<CsvSeries> profile_;
};

/// beads.csv: one row per bead body (a bead, or a rigid group of beads) per sample: step,
/// time, body, centre of mass, velocity, angular velocity, force and torque from the fluid
/// (eq. 3; torque about the centre of mass).
class BeadSampler final : public Sampler {
public:
  BeadSampler(const Simulation& sim, const std::string& path,
              std::optional<std::int64_t> resume_step = std::nullopt);
  void sample(const Simulation& sim) override;

private:
  CsvSeries csv_;
};

/// Opens a series: fresh, or, when \p resume_step is set, resumed after that step.
CsvSeries open_series(const std::string& path, std::vector<CsvSeries::Column> columns,
                      std::optional<std::int64_t> resume_step);

/// The samplers of a standard run, writing into \p dir; with \p resume_step they continue
/// the series of an interrupted run after that step.
std::vector<std::unique_ptr<Sampler>>
default_samplers(const Simulation& sim, const std::string& dir,
                 std::optional<std::int64_t> resume_step = std::nullopt);

} // namespace magsph
