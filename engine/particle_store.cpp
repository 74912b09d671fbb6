#include "particle_store.hpp"

#include <numbers>

namespace bpm {

std::int64_t ParticleStore::add(const ParticleInit& p, Real density, Real thickness) {
  const std::int64_t id = next_id_++;
  id_.push_back(id);
  x_.push_back(p.x);
  y_.push_back(p.y);
  vx_.push_back(p.vx);
  vy_.push_back(p.vy);
  theta_.push_back(0);
  omega_.push_back(p.omega);
  fx_.push_back(0);
  fy_.push_back(0);
  torque_.push_back(0);
  radius_.push_back(0);
  inv_mass_.push_back(0);
  inv_inertia_.push_back(0);
  x_ref_.push_back(p.x);
  y_ref_.push_back(p.y);
  material_.push_back(p.material);
  flags_.push_back(p.fixed ? kFlagFixed : 0);
  set_radius(size() - 1, p.radius, density, thickness);
  index_of_id_.push_back(size() - 1);
  return id;
}

void ParticleStore::set_radius(Index k, Real r, Real density, Real thickness) {
  radius_[k] = r;
  const Real mass = density * std::numbers::pi_v<Real> * r * r * thickness;
  inv_mass_[k] = Real(1) / mass;
  inv_inertia_[k] = Real(1) / (Real(0.5) * mass * r * r);
}

ParticleView ParticleStore::view() {
  ParticleView v;
  v.n = size();
  v.x = x_.data();
  v.y = y_.data();
  v.vx = vx_.data();
  v.vy = vy_.data();
  v.theta = theta_.data();
  v.omega = omega_.data();
  v.fx = fx_.data();
  v.fy = fy_.data();
  v.torque = torque_.data();
  v.radius = radius_.data();
  v.inv_mass = inv_mass_.data();
  v.inv_inertia = inv_inertia_.data();
  v.x_ref = x_ref_.data();
  v.y_ref = y_ref_.data();
  v.material = material_.data();
  v.flags = flags_.data();
  return v;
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
  for (Index k = 0; k < size(); ++k) index_of_id_[id_[k]] = k;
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

void ParticleStore::permute(const std::vector<Index>& perm) {
  Column<Real> s;
  permute_column(x_, perm, s);
  permute_column(y_, perm, s);
  permute_column(vx_, perm, s);
  permute_column(vy_, perm, s);
  permute_column(theta_, perm, s);
  permute_column(omega_, perm, s);
  permute_column(fx_, perm, s);
  permute_column(fy_, perm, s);
  permute_column(torque_, perm, s);
  permute_column(radius_, perm, s);
  permute_column(inv_mass_, perm, s);
  permute_column(inv_inertia_, perm, s);
  permute_column(x_ref_, perm, s);
  permute_column(y_ref_, perm, s);
  Column<std::int64_t> si;
  permute_column(id_, perm, si);
  Column<Index> sm;
  permute_column(material_, perm, sm);
  Column<std::uint8_t> sf;
  permute_column(flags_, perm, sf);
  rebuild_id_index();
}

}  // namespace bpm
