#include "magsph/run/simulation.hpp"

#include <fmt/format.h>

#include "magsph/core/error.hpp"
#include "magsph/neighbour/spatial_order.hpp"
#include "magsph/setup/fluid_factory.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace magsph {
namespace {

int resolve_threads(int requested) {
  return requested > 0 ? requested : omp_get_max_threads();
}

} // namespace

Simulation::Simulation(const SimulationParams& params)
    : Simulation(params, build_lattice(params, derive(params))) {}

Simulation::Simulation(const SimulationParams& params, InitialState state)
    : params_(params), derived_(derive(params)), box_(state.box),
      store_(std::move(state.particles)), surfaces_(std::move(state.surfaces)),
      bodies_(std::move(state.bodies)),
      first_bead_body_(params.box.kind == BoxParams::Kind::Walls ? 2 : 0),
      interactions_(params_, surfaces_, bodies_), fluid_(make_sph_fluid(box_, params_, derived_)),
      list_(box_, derived_.r_cut, params_.neighbour.skin_over_dx * params_.fluid.dx),
      dt_(derived_.dt.chosen) {
  for (auto& x : store_.x)
    x = box_.wrap(x);
  bodies_.place(store_, surfaces_, box_);
  scratch_.resize(resolve_threads(params_.threads), store_.size());
  if (continuity())
    rate_.resize(store_.size());
  // The bound visits the fluid particles beside a bead (no_slip_bound.hpp): none without beads.
  if (params_.fluid.no_slip_bound &&
      std::any_of(surfaces_.begin(), surfaces_.end(),
                  [](const BodyGeometry& b) { return b.shape == BodyGeometry::Shape::Sphere; }))
    no_slip_.resize(scratch_.threads(), store_.size());
  if (params_.fluid.shifting > 0.0) {
    shift_.resize(store_.size());
    shift_scratch_.resize(scratch_.threads(), store_.size());
  }
  build_list_and_split();
  compute_forces(time_);
  if (continuity())
    advance_density();
}

bool Simulation::continuity() const noexcept {
  return params_.fluid.density == FluidParams::Density::Continuity;
}

void Simulation::compute_forces(double t) {
  // By continuity the fluid's densities are state: only the first pass sums them.
  if (continuity() && density_integrated_)
    fluid_.compute_boundary_density(list_, store_, scratch_);
  else
    fluid_.compute_density(list_, store_, scratch_);
  // With shifting, grad C comes out of the same pass, from the positions and densities that
  // shift_fluid() moves the fluid by at the end of the step (nothing moves them in between).
  const SphFluid::ConcentrationOutput gradient{shift_, &shift_scratch_};
  if (!no_slip_.factors().empty())
    no_slip_bounded_ +=
        static_cast<std::int64_t>(fluid_.no_slip_bound(list_, surfaces_, store_, dt_, no_slip_));
  fluid_.compute_forces(list_, surfaces_, store_, scratch_,
                        params_.fluid.shifting > 0.0 ? &gradient : nullptr, rate_,
                        no_slip_.factors());
  const Vec3 g = params_.flow.body_force;
  if (norm2(g) > 0.0) {
    const std::size_t n = store_.size();
#pragma omp parallel for schedule(static) num_threads(scratch_.threads())
    for (std::size_t i = 0; i < n; ++i)
      if (store_.kind[i] == Kind::Fluid)
        store_.a[i] += g;
  }
  bodies_.gather(store_, derived_.mass);
  const auto& all = bodies_.bodies();
  if (all.size() > static_cast<std::size_t>(first_bead_body_)) { // the fluid's force alone
    bead_forces_.resize(all.size() - static_cast<std::size_t>(first_bead_body_));
    for (std::size_t b = 0; b < bead_forces_.size(); ++b)
      bead_forces_[b] = all[static_cast<std::size_t>(first_bead_body_) + b].force;
    alternation_.observe(bead_forces_, t);
  }
  interactions_.add_forces(t, surfaces_, bodies_, box_);
}

void Simulation::advance_density() {
  // Leapfrog, as velocity Verlet's two half kicks of d amount to: the pass at x(n) took
  // d(n - 1/2) and gave dd/dt(n), so d(n + 1/2) = d(n - 1/2) + dt dd/dt(n), in step()'s final
  // kick; the first pass, at x(0) with the summed d(0), takes half a step, here.
  const double step = 0.5 * dt_;
  const std::size_t n = store_.size();
  double* d = store_.d.data();
  const double* rate = rate_.data();
  const Kind* kind = store_.kind.data();
#pragma omp parallel for schedule(static) num_threads(scratch_.threads())
  for (std::size_t i = 0; i < n; ++i)
    if (kind[i] == Kind::Fluid)
      d[i] += step * rate[i];
  density_integrated_ = true;
}

void Simulation::lubricate(double dt) {
  if (interactions_.lubricating())
    interactions_.lubricate(dt, surfaces_, bodies_, box_);
}

void Simulation::step() {
  // At fixed step numbers, before any array pointer is taken: a resumed run reorders where the
  // uninterrupted one did, and the arrays keep their order through the step.
  const std::int64_t reorder_every = params_.neighbour.reorder_every;
  if (reorder_every > 0 && step_ > 0 && step_ % reorder_every == 0)
    reorder();
  const std::size_t n = store_.size();
  const double h = 0.5 * dt_;
  Vec3* x = store_.x.data();
  Vec3* v = store_.v.data();
  const Vec3* a = store_.a.data();
  const Kind* kind = store_.kind.data();
  // The list's skin is charged twice (VerletList::stale): with the particles' whole motion,
  // and with what they move beyond the walls' shear u (none without walls), |v - u(x)|, plus
  // the shear's rate for the pairs' relative motion.
  const ReferenceShear shear = reference_shear();
  // Kick and drift: v(n+1/2) = v + dt/2 a(n), x += dt v(n+1/2). The forces are then evaluated
  // with v(n+1/2) (Groot-Warren lambda = 1/2): a predictor v + dt a(n) would halve the stable
  // viscous time step (docs/MODEL.md, "Time integration"). Without walls u = 0 and the rate is
  // 0: the deviation is the whole motion and the normal speed unused, so that loop skips both.
  const auto kick_and_drift = [&]<bool Walls>() {
    double vmax2 = 0.0, deviation2 = 0.0, normal_speed = 0.0;
#pragma omp parallel for schedule(static) reduction(max                                            \
                                                    : vmax2, deviation2, normal_speed)             \
    num_threads(scratch_.threads())
    for (std::size_t i = 0; i < n; ++i) {
      if (kind[i] != Kind::Fluid)
        continue;
      v[i] += h * a[i];
      x[i] = box_.wrap(x[i] + dt_ * v[i]);
      vmax2 = std::max(vmax2, norm2(v[i]));
      if constexpr (Walls) {
        deviation2 = std::max(deviation2, norm2(v[i] - shear.velocity(x[i])));
        normal_speed = std::max(normal_speed, std::abs(dot(v[i], shear.normal)));
      }
    }
    return std::array{vmax2, Walls ? deviation2 : vmax2, normal_speed};
  };
  const auto [vmax2, deviation2, normal_speed] = shear.from_walls
                                                     ? kick_and_drift.template operator()<true>()
                                                     : kick_and_drift.template operator()<false>();
  // Rigid bodies the same way; their particles follow the rigid motion exactly. Each half
  // kick is followed by the lubrication over that half step, solved semi-implicitly with the
  // kicked velocities (paper §II C): kick-then-solve gives the exact terminal velocity F/|f|
  // of a pair pushed by a force F against the resistance f, solve-then-kick does not.
  bodies_.kick(h);
  lubricate(h);
  bodies_.drift(dt_, box_);
  bodies_.place(store_, surfaces_, box_);

  // Over the drift a fluid particle's x.n moves by |v.n| dt, and u(x) with it by at most
  // rate |v.n| dt (reference_shear.hpp); the walls that define u move with it exactly.
  const double fluid_moved = std::sqrt(deviation2) * dt_ + shear.rate * normal_speed * dt_ * dt_;
  const std::size_t off_reference =
      shear.from_walls ? static_cast<std::size_t>(first_bead_body_) : 0;
  list_.note_motion(std::max(std::sqrt(vmax2) * dt_, bodies_.max_displacement(dt_)),
                    std::max(fluid_moved, bodies_.max_displacement(dt_, shear, off_reference)),
                    shear.rate * dt_);
  if (list_.stale())
    list_.build(store_.x, scratch_.threads(), store_.kind);

  compute_forces(time_ + dt_);

  // Final kick: v(n+1) = v(n+1/2) + dt/2 a(n+1), and by continuity the density's leapfrog step
  // d(n + 3/2) = d(n + 1/2) + dt dd/dt(n+1) in the same loop (advance_density); bodies from the
  // gathered force and torque.
  double* d = continuity() ? store_.d.data() : nullptr;
  const double* rate = rate_.data();
#pragma omp parallel for schedule(static) num_threads(scratch_.threads())
  for (std::size_t i = 0; i < n; ++i)
    if (kind[i] == Kind::Fluid) {
      if (d)
        d[i] += dt_ * rate[i];
      v[i] += h * a[i];
    }
  bodies_.kick(h);
  lubricate(h);
  bodies_.place(store_, surfaces_, box_);
  if (params_.fluid.shifting > 0.0)
    shift_fluid();

  time_ += dt_;
  ++step_;
}

ReferenceShear Simulation::reference_shear() const noexcept {
  if (params_.box.kind != BoxParams::Kind::Walls)
    return {};
  return ReferenceShear::between(surfaces_[kBottomWall], surfaces_[kTopWall]);
}

void Simulation::shift_fluid() {
  // At the end of the step, from the densities of this step's force evaluation: the forces
  // a(n+1) kept for the next kick were taken a shift earlier, an O(A h^2 |grad C| / h) difference.
  // The particles keep their velocities, so momentum is exactly conserved (docs/MODEL.md, "Particle
  // shifting").
  const std::size_t n = store_.size();
  const double factor = -params_.fluid.shifting * derived_.h * derived_.h;
  Vec3* x = store_.x.data();
  const Vec3* g = shift_.data();
  const Kind* kind = store_.kind.data();
  double max2 = 0.0;
#pragma omp parallel for schedule(static) reduction(max : max2) num_threads(scratch_.threads())
  for (std::size_t i = 0; i < n; ++i) {
    if (kind[i] != Kind::Fluid)
      continue;
    const Vec3 dr = g[i] * factor;
    x[i] = box_.wrap(x[i] + dr);
    max2 = std::max(max2, norm2(dr));
  }
  list_.note_displacement(std::sqrt(max2));
}

void Simulation::reorder() {
  apply_order(spatial_order(box_, store_.x, 0.5 * derived_.r_cut));
  build_list_and_split();
}

void Simulation::build_list_and_split() {
  list_.build(store_.x, scratch_.threads(), store_.kind);
  scratch_.set_split(list_.balanced_split(scratch_.threads()));
}

void Simulation::apply_order(std::span<const std::uint32_t> order) {
  std::vector<std::uint32_t> new_slot(order.size());
  for (std::size_t s = 0; s < order.size(); ++s)
    new_slot[order[s]] = static_cast<std::uint32_t>(s);
  store_.permute(order);
  bodies_.renumber(new_slot);
}

void Simulation::advance(std::int64_t n) {
  for (std::int64_t k = 0; k < n; ++k)
    step();
}

DynamicState Simulation::dynamic_state() const {
  DynamicState s;
  s.time = time_;
  s.step = step_;
  s.x = store_.x, s.v = store_.v, s.a = store_.a;
  s.id = store_.id;
  if (continuity())
    s.d = store_.d;
  s.row_split.assign(scratch_.split().begin(), scratch_.split().end());
  for (const RigidBody& b : bodies_.bodies()) {
    const Eigen::Quaterniond& q = b.orientation;
    s.bodies.push_back({b.position,
                        b.velocity,
                        b.angular_velocity,
                        b.angular_momentum,
                        b.force,
                        b.torque,
                        {q.w(), q.x(), q.y(), q.z()}});
  }
  return s;
}

void Simulation::restore(const DynamicState& s) {
  if (s.x.size() != store_.size() || s.v.size() != store_.size() || s.a.size() != store_.size() ||
      (!s.id.empty() && s.id.size() != store_.size()) || s.bodies.size() != bodies_.size())
    throw SetupError(fmt::format("restore: the state has {} particles and {} bodies, the "
                                 "simulation {} and {}",
                                 s.x.size(), s.bodies.size(), store_.size(), bodies_.size()));
  if (continuity() && s.d.size() != store_.size())
    throw SetupError(fmt::format("restore: fluid.density = \"continuity\" needs the state's {} "
                                 "densities, and it holds {} (a state written with summed "
                                 "densities cannot continue by continuity)",
                                 store_.size(), s.d.size()));
  if (!continuity() && !s.d.empty())
    throw SetupError("restore: the state holds densities integrated by continuity; it continues "
                     "only with fluid.density = \"continuity\"");
  time_ = s.time;
  step_ = s.step;
  // The saved slot order (particle ids), then the arrays in that order.
  if (!s.id.empty()) {
    const auto n = static_cast<std::int64_t>(store_.size());
    std::vector<std::uint32_t> slot_of_id(store_.size(), 0), order(store_.size(), 0);
    std::vector<bool> seen(store_.size(), false);
    for (std::size_t k = 0; k < store_.size(); ++k)
      slot_of_id[static_cast<std::size_t>(store_.id[k])] = static_cast<std::uint32_t>(k);
    for (std::size_t k = 0; k < store_.size(); ++k) {
      const std::int64_t id = s.id[k];
      if (id < 0 || id >= n || seen[static_cast<std::size_t>(id)])
        throw SetupError("restore: the particle ids of the state are not a permutation");
      seen[static_cast<std::size_t>(id)] = true;
      order[k] = slot_of_id[static_cast<std::size_t>(id)];
    }
    apply_order(order);
  }
  store_.x = s.x, store_.v = s.v, store_.a = s.a;
  if (continuity()) {
    store_.d = s.d;
    density_integrated_ = true;
  }
  auto bodies = bodies_.bodies();
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    const DynamicState::Body& from = s.bodies[k];
    RigidBody& b = bodies[k];
    b.position = from.position, b.velocity = from.velocity;
    b.angular_velocity = from.angular_velocity, b.angular_momentum = from.angular_momentum;
    b.force = from.force, b.torque = from.torque;
    b.orientation = Eigen::Quaterniond(from.orientation[0], from.orientation[1],
                                       from.orientation[2], from.orientation[3]);
  }
  bodies_.place(store_, surfaces_, box_);
  list_.build(store_.x, scratch_.threads(), store_.kind);
  // The split of the run that wrote the state, when it had this many threads; else this list's.
  const std::size_t team = static_cast<std::size_t>(scratch_.threads());
  if (s.row_split.size() == team + 1 && s.row_split.front() == 0 &&
      s.row_split.back() == static_cast<std::int64_t>(store_.size()) &&
      std::is_sorted(s.row_split.begin(), s.row_split.end()))
    scratch_.set_split(std::vector<std::size_t>(s.row_split.begin(), s.row_split.end()));
  else
    scratch_.set_split(list_.balanced_split(scratch_.threads()));
}

std::size_t Simulation::bytes() const noexcept {
  return store_.bytes() + list_.bytes() + scratch_.bytes() + rate_.capacity() * sizeof(double) +
         shift_.capacity() * sizeof(Vec3) + shift_scratch_.bytes() + no_slip_.bytes();
}

} // namespace magsph
