#include "engine/particle_store.hpp"

#include <numbers>

namespace bpm {

ParticleStore::ParticleStore() {
  constexpr std::uint32_t kKept = kColumnState | kColumnFramed;
  ColumnTable<ParticleView>& t = table_;
  t.declare<std::int64_t>({"id", "", "stable particle id (never reused)", kKept}, &ParticleView::id);
  t.declare<Real>({"x", "m", "centre x", kKept}, &ParticleView::x);
  t.declare<Real>({"y", "m", "centre y", kKept}, &ParticleView::y);
  t.declare<Real>({"vx", "m/s", "velocity x at the last half step", kKept}, &ParticleView::vx);
  t.declare<Real>({"vy", "m/s", "velocity y at the last half step", kKept}, &ParticleView::vy);
  t.declare<Real>({"theta", "rad", "rotation", kKept}, &ParticleView::theta);
  t.declare<Real>({"omega", "rad/s", "angular velocity at the last half step", kKept}, &ParticleView::omega);
  t.declare<Real32>({"fx", "N", "unbalanced force x of the last step", kKept}, &ParticleView::fx);
  t.declare<Real32>({"fy", "N", "unbalanced force y of the last step", kKept}, &ParticleView::fy);
  t.declare<Real32>({"torque", "N m", "unbalanced torque of the last step", kColumnState}, &ParticleView::torque);
  t.declare<Real>({"radius", "m", "disc radius", kKept}, &ParticleView::radius);
  t.declare<Real>({"inv_mass", "1/kg", "1 / mass (density scaling may change it)", kColumnState},
                  &ParticleView::inv_mass);
  t.declare<Real>({"inv_inertia", "1/(kg m2)", "1 / moment of inertia", kColumnState}, &ParticleView::inv_inertia);
  t.declare<Real32>({"x_ref", "m", "x at the last neighbour rebuild (single precision)", kColumnState},
                    &ParticleView::x_ref);
  t.declare<Real32>({"y_ref", "m", "y at the last neighbour rebuild (single precision)", kColumnState},
                    &ParticleView::y_ref);
  // The neighbour search's allowance for a disc far from everything (NeighborSearch::
  // find_free_gaps); kept by a checkpoint so that a restart takes the same rebuilds.
  t.declare<Real32>({"free_gap", "m",
                     "lower bound, at the last rebuild, on the gap to every disc and wall not in the disc's "
                     "contact lists (0: not known, the skin applies)",
                     kColumnState | kColumnZeroDefault},
                    &ParticleView::free_gap);
  t.declare<Index>({"material", "", "material index", kColumnState}, &ParticleView::material);
  t.declare<std::uint8_t>({"flags", "", "bit 0: fixed (velocity prescribed)", kColumnState}, &ParticleView::flags);
}

void ParticleStore::enable_external_forces() {
  constexpr std::uint32_t kExternal = kColumnState | kColumnWritable;
  table_.declare<Real>({"fx_ext", "N", "external force x added every step", kExternal}, &ParticleView::fx_ext);
  table_.declare<Real>({"fy_ext", "N", "external force y added every step", kExternal}, &ParticleView::fy_ext);
  table_.declare<Real>({"torque_ext", "N m", "external torque added every step", kExternal},
                       &ParticleView::torque_ext);
}

void ParticleStore::enable_clumps() {
  table_.declare<Index>({"clump", "", "1 + the index of its clump (0: none)", kColumnState | kColumnFramed},
                        &ParticleView::clump);
}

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
