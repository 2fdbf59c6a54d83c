#include "magsph/run/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <functional>

#include <map>

#include "magsph/magnetics/magnetic_groups.hpp"
#include "magsph/run/runner.hpp"
#include "magsph/setup/bead_builder.hpp"

namespace magsph {
namespace {

/// Warn when omega_H is above this fraction of a chain's critical frequency.
constexpr double kCloseToCritical = 0.8;

/// Close-range interactions and the magnetic field, with the dimensionless groups of
/// DESIGN.md §2.
void describe_beads(
    const SimulationParams& p, std::string& s,
    const std::function<void(std::string_view, std::string, std::string_view)>& line) {
  auto num = [](double v) { return fmt::format("{:.6g}", v); };
  const LubricationParams& l = p.lubrication;
  const RepulsionParams& r = p.repulsion;
  const double a = p.beads.beads.front().radius;
  s += "close-range interactions (gaps in units of the smaller radius a)\n";
  line("lubrication",
       l.enabled
           ? fmt::format("s_c = {} a, s_min = {} a, {}{}, {} splitting (tol {}, <= {} "
                         "sweeps)",
                         num(l.cutoff_gap), num(l.min_gap), l.shifted ? "shifted" : "unshifted",
                         l.walls ? ", bead-wall too" : "",
                         l.implicit ? "semi-implicit" : "explicit", num(l.tolerance), l.max_sweeps)
           : "off",
       "");
  line("repulsion",
       r.enabled
           ? fmt::format("F_rep = {} [M L T^-2], tau^-1 = {} a, floor {} a{}", num(r.strength),
                         num(r.range), num(r.min_gap), r.walls ? ", bead-wall too" : "")
           : "off",
       "");
  const MagneticParams& m = p.magnetics;
  if (m.field == MagneticParams::Field::None || m.f0 <= 0.0)
    return;
  const double eta0 = p.fluid.eta0;
  const double shear = p.flow.shear_rate;
  s += "magnetics\n";
  line("field", field_name(m.field), "");
  if (m.field == MagneticParams::Field::Rotating)
    line("plane and sense", fmt::format("{}, {}-rotating", m.plane, m.sense > 0 ? "co" : "counter"),
         "");
  line("F0", num(m.f0), "M L T^-2");
  if (m.field != MagneticParams::Field::Static) {
    line("omega_H", num(m.omega), "T^-1");
    if (m.omega > 0.0)
      line("field period 2 pi / omega_H", num(2.0 * 3.141592653589793 / m.omega), "T");
  }
  line("shear rate gamma_dot", num(shear), "T^-1");
  line("Mason number Mn", num(mason_number(eta0, a, shear, m.f0)), "");
  if (m.omega > 0.0) {
    line("rotational Mason number Mn_r", num(rotational_mason_number(eta0, a, m.omega, m.f0)), "");
    line("gamma_dot / omega_H", num(shear / m.omega), "");
  }
  std::map<int, int> chains; // chain id -> beads
  for (const BeadSpec& b : p.beads.beads)
    if (b.chain >= 0)
      ++chains[b.chain];
  int k = 0;
  for (const auto& [id, n] : chains) {
    if (n < 2)
      continue;
    const double wc = critical_frequency(n, m.f0, eta0, a);
    std::string note;
    if (m.field == MagneticParams::Field::Rotating && m.omega > kCloseToCritical * wc)
      note = fmt::format("  WARNING: omega_H = {} omega_c: the chain may slip or break",
                         num(m.omega / wc));
    line(fmt::format("chain {} ({} beads): omega_c", k, n),
         fmt::format("{} [T^-1] (free-draining), omega_H / omega_c = {}, Re = {}{}", num(wc),
                     num(m.omega / wc), num(chain_reynolds_number(p.fluid.rho0, eta0, a, n, shear)),
                     note),
         "");
    ++k;
  }
}

} // namespace

std::string describe(const SimulationParams& p, const DerivedQuantities& q, int threads,
                     std::int64_t from_step) {
  const bool walls = p.box.kind == BoxParams::Kind::Walls;
  const auto total = q.fluid_particles + q.boundary_particles;
  std::string s;
  auto line = [&](std::string_view name, std::string value, std::string_view unit = "") {
    s +=
        fmt::format("  {:<34} {}{}\n", name, value, unit.empty() ? "" : fmt::format(" [{}]", unit));
  };
  auto num = [](double v) { return fmt::format("{:.6g}", v); };
  s += "geometry\n";
  line("box",
       fmt::format("{} x {} x {} ({})", num(p.box.lx), num(p.box.ly), num(p.box.lz),
                   walls ? "walls at z = 0 and z = Lz" : "periodic"),
       "L");
  line("lattice spacing dx", num(p.fluid.dx), "L");
  line("fluid lattice", fmt::format("{} x {} x {}", q.nx, q.ny, q.nz));
  if (walls)
    line("wall layers (each wall)", fmt::format("{}", q.wall_layers));
  line("fluid particles", fmt::format("{}", q.fluid_particles));
  line("boundary particles", fmt::format("{}", q.boundary_particles));
  line("total particles", fmt::format("{}", total));
  if (!p.beads.beads.empty()) {
    std::size_t rigid = 0;
    for (const BeadSpec& b : p.beads.beads)
      rigid += b.rigid_group >= 0;
    line("beads", fmt::format("{} ({} in rigid groups)", p.beads.beads.size(), rigid));
    line("bead radius a (first bead)", num(p.beads.beads.front().radius), "L");
    line("a / dx", num(p.beads.beads.front().radius / p.fluid.dx));
    line("solid volume fraction phi", num(solid_volume_fraction(p)));
    const double a = p.beads.beads.front().radius;
    line("bead boundary particles (approx.)",
         fmt::format("{:.0f}", static_cast<double>(p.beads.beads.size()) * 4.18879 * a * a * a /
                                   (p.fluid.dx * p.fluid.dx * p.fluid.dx)));
  }
  if (!p.beads.beads.empty())
    describe_beads(p, s, line);
  s += "fluid\n";
  line("smoothing length h", num(q.h), "L");
  line("kernel support r_cut = 3h", num(q.r_cut), "L");
  line("particle mass m", num(q.mass), "M");
  line("sound speed c_s", num(q.sound_speed) + (p.fluid.sound_speed ? "" : " (derived)"), "L T^-1");
  line("EOS p0 = rho0 c_s^2 / gamma", num(q.p0), "M L^-1 T^-2");
  line("lattice shear moment", num(q.lattice_shear_moment));
  line("viscous coefficient factor", num(q.viscosity_factor));
  if (p.fluid.isotropic_viscosity)
    line("viscous isotropy weight w", num(q.isotropy_weight));
  if (p.fluid.shifting > 0.0)
    line("particle shifting D_s = A h^2 / dt", num(q.shifting_diffusivity), "L^2 T^-1");
  s += "flow\n";
  if (walls)
    line("wall speed U = gamma_dot Lz / 2", num(q.wall_speed), "L T^-1");
  if (q.poiseuille_max > 0)
    line("Poiseuille u_max = g Lz^2/(8 nu)", num(q.poiseuille_max), "L T^-1");
  line("reference velocity", num(q.reference_velocity), "L T^-1");
  line("Mach number", num(q.mach));
  line("viscous compressibility eta0 U/(rho0 h c_s^2)", num(q.viscous_compressibility));
  line("Reynolds number (gap)", num(q.reynolds_gap));
  line("viscous time Lz^2 / nu", num(q.viscous_time), "T");
  s += "time step\n";
  line("sound bound 0.25 h / c_s", num(q.dt.sound), "T");
  line("viscous bound 0.125 rho0 h^2 / eta0", num(q.dt.viscous), "T");
  line("force bound 0.25 sqrt(h / |g|)", num(q.dt.force), "T");
  line("dt", fmt::format("{} (limited by: {})", num(q.dt.chosen), q.dt.limiting), "T");
  line("end time", num(p.time.end_time), "T");
  line("steps", fmt::format("{}", q.steps));
  const double particle_steps = static_cast<double>(total) * static_cast<double>(q.steps);
  line("particle-steps", num(particle_steps));
  line("threads", fmt::format("{}", threads));
  const double left = static_cast<double>(total) *
                      static_cast<double>(std::max<std::int64_t>(0, q.steps - from_step));
  line(from_step > 0 ? "estimated run time left" : "estimated run time",
       fmt::format("{} ({}at {:.3g} particle-steps/s per thread, the reference machine's; "
                   "`magsph bench` times this one)",
                   format_duration(left / (kNominalRatePerThread * threads)),
                   from_step > 0 ? fmt::format("from step {}, ", from_step) : "",
                   kNominalRatePerThread));
  const OutputParams& out = p.output;
  std::string when;
  if (out.checkpoint_every > 0)
    when = fmt::format("every {} steps", out.checkpoint_every);
  if (out.checkpoint_minutes > 0.0)
    when += fmt::format("{}every {} wall minutes", when.empty() ? "" : " and ",
                        num(out.checkpoint_minutes));
  line("checkpoints", (when.empty() ? "" : when + "; ") + "at the end and on SIGINT/SIGTERM");
  return s;
}

} // namespace magsph
