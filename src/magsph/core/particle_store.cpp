#include "magsph/core/particle_store.hpp"

#include "magsph/core/error.hpp"

namespace magsph {
namespace {

template <class T> std::size_t capacity_bytes(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}

template <class T> void apply(std::vector<T>& v, std::span<const std::uint32_t> order) {
  std::vector<T> out(v.size());
  for (std::size_t s = 0; s < order.size(); ++s)
    out[s] = v[order[s]];
  v.swap(out);
}

} // namespace

void ParticleStore::permute(std::span<const std::uint32_t> order) {
  if (order.size() != size())
    throw SetupError("ParticleStore::permute: the order must list every particle once");
  apply(x, order), apply(v, order), apply(a, order), apply(d, order), apply(factors, order);
  apply(depth, order), apply(kind, order), apply(surface, order);
  apply(id, order);
}

void ParticleStore::reserve(std::size_t n) {
  x.reserve(n), v.reserve(n), a.reserve(n), d.reserve(n), factors.reserve(n), depth.reserve(n);
  kind.reserve(n), surface.reserve(n), id.reserve(n);
}

std::size_t ParticleStore::add(const Vec3& pos, const Vec3& vel, Kind k, std::int32_t surface_id,
                               double dep) {
  const std::size_t slot = size();
  x.push_back(pos), v.push_back(vel), a.push_back({}), d.push_back(0.0), factors.push_back({});
  depth.push_back(dep), kind.push_back(k), surface.push_back(surface_id);
  id.push_back(static_cast<std::int64_t>(slot));
  return slot;
}

std::size_t ParticleStore::bytes() const noexcept {
  return capacity_bytes(x) + capacity_bytes(v) + capacity_bytes(a) + capacity_bytes(d) +
         capacity_bytes(factors) + capacity_bytes(depth) + capacity_bytes(kind) +
         capacity_bytes(surface) + capacity_bytes(id);
}

} // namespace magsph
