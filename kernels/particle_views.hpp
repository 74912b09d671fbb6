// The views of bodies (discs, clumps, walls), the gather index and the laws' constant
// tables: plain structs of raw pointers handed to kernels, the only thing kernels know
// of the stores. The engine's stores fill them from their column registries; a CUDA
// backend fills them with device pointers, and unchanged kernels run on either. The
// contact views, whose history columns the laws declare, are in contact_view.hpp;
// views.hpp has both.
#pragma once
#include "config.hpp"
#include "periodic_box.hpp"

namespace bpm {

enum ParticleFlag : std::uint8_t {
  kFlagFixed = 1u << 0,  // velocity prescribed, not integrated from forces
  kFlagClump = 1u << 1,  // member of a clump: moved by its clump (kernels/clump_pass.hpp)
};

struct ParticleView {
  Index n = 0;
  std::int64_t* id = nullptr;  // stable ids (strength draws, user references)
  Real* x = nullptr;
  Real* y = nullptr;
  Real* vx = nullptr;  // mid-step velocities v(t - dt/2) (leapfrog)
  Real* vy = nullptr;
  Real* theta = nullptr;
  Real* omega = nullptr;
  Real32* fx = nullptr;  // unbalanced (pre-damping) force of the last step
  Real32* fy = nullptr;
  Real32* torque = nullptr;
  Real* radius = nullptr;
  Real* inv_mass = nullptr;  // double: masses set the time step and the energy exactly
  Real* inv_inertia = nullptr;
  Real32* x_ref = nullptr;  // position at the last neighbour rebuild, rounded (the rebuild
  Real32* y_ref = nullptr;  // adds the largest rounding to the displacement it checks)
  // A lower bound on the gap, at the last rebuild, to every disc and wall not in the
  // disc's contact lists; 0 when not known. A disc far from everything may move that
  // far (halved: two such discs may close on each other) before a rebuild is due.
  Real32* free_gap = nullptr;
  Index* material = nullptr;
  std::uint8_t* flags = nullptr;
  // External force and torque added every step (coupling to another solver); null
  // unless a program set one (engine/particle_store.hpp enable_external_forces).
  Real* fx_ext = nullptr;
  Real* fy_ext = nullptr;
  Real* torque_ext = nullptr;
  // 1 + the index of the clump a disc belongs to (0: none, as rows start zeroed); null
  // unless the run has clumps (engine/particle_store.hpp enable_clumps).
  Index* clump = nullptr;
  // The periodic cell (all zero without one): not a column, kept across rebinds.
  PeriodicBox box;
};

// Rigid clumps of discs (docs/physics.md "Clumps"): the body's pose and motion; its
// members are rows [first, first + count) of ClumpMemberView.
struct ClumpView {
  Index n = 0;
  Real* x = nullptr;  // centre of mass
  Real* y = nullptr;
  Real* theta = nullptr;
  Real* vx = nullptr;  // mid-step velocities, as the discs'
  Real* vy = nullptr;
  Real* omega = nullptr;
  Real* inv_mass = nullptr;
  Real* inv_inertia = nullptr;  // about the centre of mass
  Index* first = nullptr;
  Index* count = nullptr;
};

struct ClumpMemberView {
  Index n = 0;
  std::int64_t* id = nullptr;  // the member disc's id
  Index* particle = nullptr;   // its store index (refreshed at every neighbour rebuild)
  Real* dx = nullptr;          // its centre relative to the centre of mass, body frame (theta = 0)
  Real* dy = nullptr;
};

struct WallView {
  Index n = 0;
  Real* x0 = nullptr;
  Real* y0 = nullptr;
  Real* x1 = nullptr;
  Real* y1 = nullptr;
  Real* vx = nullptr;
  Real* vy = nullptr;
};

// CSR index of a particle's force slots. Contacts are sorted by (i, j), so the
// contacts where p is i are the contiguous range [i_offset[p], i_offset[p+1]);
// those where p is j are listed in j_list[j_offset[p] .. j_offset[p+1]) in
// ascending contact order. The summation order is fixed, whatever the thread count.
struct GatherView {
  const Index* i_offset = nullptr;
  const Index* j_offset = nullptr;
  const Index* j_list = nullptr;
  const Index* wall_offset = nullptr;  // wall contacts sorted by particle
};

// A law's constants per material pair, rows[mat_a * n_materials + mat_b]; Row is the
// model's Pair (kernels/contact_model.hpp).
template <class Row>
struct PairTableView {
  Index n_materials = 0;
  const Row* rows = nullptr;
  // One material (the study's case): no per-contact material lookups.
  BPM_HD const Row& of(const ParticleView& p, Index a, Index b) const {
    return rows[n_materials == 1 ? 0 : p.material[a] * n_materials + p.material[b]];
  }
  // The same, the one-material question answered by the caller for a whole loop.
  template <bool kOneMaterial>
  BPM_HD const Row& row(const ParticleView& p, Index a, Index b) const {
    if constexpr (kOneMaterial) return rows[0];
    else return rows[p.material[a] * n_materials + p.material[b]];
  }
};

// A law's constants per (material, wall), rows[mat * n_walls + wall].
template <class Row>
struct WallTableView {
  Index n_walls = 0;
  const Row* rows = nullptr;
  BPM_HD const Row& of(const ParticleView& p, Index q, Index w) const {
    return rows[p.material[q] * n_walls + w];
  }
};

}  // namespace bpm
