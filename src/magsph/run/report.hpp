#pragma once
/// \file report.hpp
/// The human-readable account of a parameter set: every derived quantity with its unit, the
/// time step and the bound that limits it, the dimensionless groups and a run-time estimate.

#include <cstdint>
#include <string>

#include "magsph/core/params.hpp"
#include "magsph/setup/derived.hpp"

namespace magsph {

/// Particle-steps per second per thread assumed for the run-time estimate (measured by
/// `magsph bench` on the reference machine, docs/PERFORMANCE.md).
inline constexpr double kNominalRatePerThread = 1.5e6;

/// What a run will do, in units: the derived quantities and the estimated run time, of the
/// steps left after \p from_step when it resumes there.
std::string describe(const SimulationParams& p, const DerivedQuantities& q, int threads,
                     std::int64_t from_step = 0);

} // namespace magsph
