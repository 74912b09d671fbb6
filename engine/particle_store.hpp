// Struct-of-arrays particle store. Indices change when the store is reordered or
// compacted; ids never do (they key bond strengths and user references).
#pragma once
#include <cstdint>
#include <vector>

#include "../kernels/views.hpp"
#include "aligned_vector.hpp"

namespace bpm {

struct ParticleInit {
  Real x = 0, y = 0, radius = 0;
  Index material = 0;
  bool fixed = false;
  Real vx = 0, vy = 0, omega = 0;
};

class ParticleStore {
 public:
  Index size() const { return static_cast<Index>(x_.size()); }
  // Appends a disc; mass and inertia from density and thickness (physics.md
  // "Conventions": m = rho pi R^2 t, I = m R^2 / 2). Returns its id.
  std::int64_t add(const ParticleInit& p, Real density, Real thickness);
  void set_radius(Index k, Real r, Real density, Real thickness);

  ParticleView view();
  Index index_of(std::int64_t id) const;  // -1 when the id is gone
  std::int64_t id(Index k) const { return id_[k]; }

  // Keeps the particles whose keep[k] is set, in order; returns old -> new index
  // (-1 for removed).
  std::vector<Index> compact(const std::vector<std::uint8_t>& keep);
  // Gathers every column by perm (new k takes old perm[k]).
  void permute(const std::vector<Index>& perm);
  // After the columns were loaded from a checkpoint: ids up to next_id exist.
  void restore_ids(std::int64_t next_id);
  std::int64_t next_id() const { return next_id_; }

  // Columns, public for the stepper and builders (read through view() in kernels).
  Column<std::int64_t> id_;
  Column<Real> x_, y_, vx_, vy_, theta_, omega_, fx_, fy_, torque_;
  Column<Real> radius_, inv_mass_, inv_inertia_, x_ref_, y_ref_;
  Column<Index> material_;
  Column<std::uint8_t> flags_;

 private:
  void rebuild_id_index();
  std::vector<Index> index_of_id_;  // dense: ids are 0..next_id_-1
  std::int64_t next_id_ = 0;
};

}  // namespace bpm
