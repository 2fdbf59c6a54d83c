#include "magsph/rigid/rigid_bodies.hpp"

#include <algorithm>
#include <cmath>

namespace magsph {

int RigidBodies::add(RigidBody body) {
  bodies_.push_back(std::move(body));
  members_.emplace_back();
  offsets_.emplace_back();
  RigidBody& b = bodies_.back();
  if (b.motion == Motion::Free)
    b.angular_momentum = to_vec3(b.inertia_body * to_eigen(b.angular_velocity));
  return static_cast<int>(bodies_.size()) - 1;
}

void RigidBodies::own_surface(int b, int s) {
  if (static_cast<int>(surface_body_.size()) <= s)
    surface_body_.resize(s + 1, -1);
  surface_body_[s] = b;
}

void RigidBodies::attach(int b, std::size_t i, const Vec3& position, const Box& box) {
  RigidBody& body = bodies_.at(b);
  const Vec3 arm = box.separation(position, body.position);
  const Eigen::Vector3d local = body.orientation.conjugate() * to_eigen(arm);
  members_[b].push_back(static_cast<std::uint32_t>(i));
  offsets_[b].push_back(to_vec3(local));
  body.extent = std::max(body.extent, norm(arm));
}

void RigidBodies::renumber(std::span<const std::uint32_t> new_slot) {
  for (auto& members : members_)
    for (std::uint32_t& i : members)
      i = new_slot[i];
}

void RigidBodies::gather(const ParticleStore& s, double particle_mass) {
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    RigidBody& body = bodies_[b];
    const Eigen::Matrix3d rot = body.orientation.toRotationMatrix();
    Vec3 f{}, t{};
    for (std::size_t k = 0; k < members_[b].size(); ++k) {
      const Vec3 fj = s.a[members_[b][k]] * particle_mass;
      const Vec3 arm = to_vec3(rot * to_eigen(offsets_[b][k]));
      f += fj;
      t += cross(arm, fj);
    }
    body.force = f;
    body.torque = t;
  }
}

void RigidBodies::update_angular_velocity(RigidBody& b) const {
  const Eigen::Matrix3d rot = b.orientation.toRotationMatrix();
  const Eigen::Matrix3d inertia = rot * b.inertia_body * rot.transpose();
  b.angular_velocity = to_vec3(inertia.ldlt().solve(to_eigen(b.angular_momentum)));
}

void RigidBodies::kick(double half_dt) {
  for (RigidBody& b : bodies_) {
    if (b.motion != Motion::Free)
      continue;
    b.velocity += (b.force + b.external_force) * (half_dt / b.mass);
    b.angular_momentum += b.torque * half_dt;
    update_angular_velocity(b);
  }
}

void RigidBodies::drift(double dt, const Box& box) {
  for (RigidBody& b : bodies_) {
    if (b.motion == Motion::Fixed)
      continue;
    b.position = box.wrap(b.position + b.velocity * dt);
    const double angle = norm(b.angular_velocity) * dt;
    if (angle > 0.0) {
      const Eigen::Vector3d axis = to_eigen(b.angular_velocity).normalized();
      b.orientation =
          (Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis)) * b.orientation).normalized();
    }
    // For free bodies Omega follows from L and the rotated inertia.
    if (b.motion == Motion::Free)
      update_angular_velocity(b);
  }
}

void RigidBodies::place(ParticleStore& s, std::span<BodyGeometry> surfaces, const Box& box) const {
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const RigidBody& body = bodies_[b];
    const Eigen::Matrix3d rot = body.orientation.toRotationMatrix();
    for (std::size_t k = 0; k < members_[b].size(); ++k) {
      const std::uint32_t i = members_[b][k];
      const Vec3 arm = to_vec3(rot * to_eigen(offsets_[b][k]));
      s.x[i] = box.wrap(body.position + arm);
      s.v[i] = body.velocity + cross(body.angular_velocity, arm);
    }
    for (std::size_t k = 0; k < body.surfaces.size(); ++k) {
      BodyGeometry& g = surfaces[body.surfaces[k]];
      g.velocity = body.velocity;
      g.angular_velocity = body.angular_velocity;
      if (g.shape == BodyGeometry::Shape::Sphere) {
        const Vec3 arm = to_vec3(rot * to_eigen(body.surface_offsets[k]));
        g.origin = box.wrap(body.position + arm);
        g.center_offset = arm; // from the centre of rotation to the sphere centre
      }
    }
  }
}

void RigidBodies::set_momenta(int b, const Vec3& velocity, const Vec3& angular_momentum) {
  RigidBody& body = bodies_.at(b);
  body.velocity = velocity;
  body.angular_momentum = angular_momentum;
  update_angular_velocity(body);
}

double RigidBodies::max_displacement(double dt, const ReferenceShear& u,
                                     std::size_t first) const noexcept {
  // A particle p of body b moves at V + Omega x r_p, |r_p| <= extent, so |v_p - u(x_p)| <=
  // |V - u(R)| + |Omega x r_p - (u(x_p) - u(R))|, the second term at most
  // spin_deviation_rate(Omega) extent (at most (|Omega| + rate) extent), with u(R) taken at the
  // end of the step (R moved by V dt along n in it).
  double d = 0.0;
  for (std::size_t k = first; k < bodies_.size(); ++k) {
    const RigidBody& b = bodies_[k];
    if (b.motion != Motion::Fixed)
      d = std::max(d, (norm(b.velocity - u.velocity(b.position)) +
                       u.spin_deviation_rate(b.angular_velocity) * b.extent +
                       u.rate * std::abs(dot(b.velocity, u.normal)) * dt) *
                          dt);
  }
  return d;
}

} // namespace magsph
