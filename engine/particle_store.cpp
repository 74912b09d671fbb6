#include "engine/particle_store.hpp"

#include <numbers>

namespace bpm {

// The columns every run has, then on first use those some runs need
// (kernels/particle_views.hpp lists them all).
ParticleStore::ParticleStore() { ParticleColumns::declare<ParticleView>(table_); }

void ParticleStore::enable_external_forces() { ParticleExternalColumns::declare<ParticleView>(table_); }

void ParticleStore::enable_clumps() { ParticleClumpColumns::declare<ParticleView>(table_); }

std::int64_t ParticleStore::add(const ParticleInit& p, Real density, Real thickness) {
  const std::int64_t id = next_id_++;
  const Index k = size();
  table_.resize(k + 1);  // new rows are zero
  const ParticleView& v = view();
  v.id[k] = id;
  v.x[k] = p.x;
  v.y[k] = p.y;
  v.x_ref[k] = static_cast<Real32>(p.x);
  v.y_ref[k] = static_cast<Real32>(p.y);
  v.vx[k] = p.vx;
  v.vy[k] = p.vy;
  v.omega[k] = p.omega;
  v.material[k] = p.material;
  v.flags[k] = p.fixed ? kFlagFixed : 0;
  set_radius(k, p.radius, density, thickness);
  index_of_id_.push_back(k);
  return id;
}

void ParticleStore::set_radius(Index k, Real r, Real density, Real thickness) {
  const ParticleView& v = view();
  v.radius[k] = r;
  const Real mass = density * std::numbers::pi_v<Real> * r * r * thickness;
  v.inv_mass[k] = Real(1) / mass;
  v.inv_inertia[k] = Real(1) / (Real(0.5) * mass * r * r);
}

Index ParticleStore::index_of(std::int64_t id) const {
  if (id < 0 || id >= static_cast<std::int64_t>(index_of_id_.size())) return -1;
  return index_of_id_[id];
}

void ParticleStore::restore_ids(std::int64_t next_id) {
  next_id_ = next_id;
  rebuild_id_index();
}

void ParticleStore::rebuild_id_index() {
  index_of_id_.assign(next_id_, -1);
  const std::int64_t* id = view().id;
  for (Index k = 0; k < size(); ++k) index_of_id_[id[k]] = k;
}

std::vector<Index> ParticleStore::compact(const std::vector<std::uint8_t>& keep) {
  std::vector<Index> old_to_new(size(), -1);
  std::vector<Index> perm;
  perm.reserve(size());
  for (Index k = 0; k < size(); ++k)
    if (keep[k]) {
      old_to_new[k] = static_cast<Index>(perm.size());
      perm.push_back(k);
    }
  permute(perm);
  return old_to_new;
}

void ParticleStore::permute(std::span<const Index> perm) {
  table_.gather(perm);
  rebuild_id_index();
}

}  // namespace bpm
