// The views of bodies (discs, clumps, walls), the gather index and the laws' constant
// tables: plain structs of raw pointers handed to kernels, the only thing kernels know
// of the stores. The engine's stores fill them from their column registries; a CUDA
// backend fills them with device pointers, and unchanged kernels run on either. The
// contact views, whose history columns the laws declare, are in contact_view.hpp;
// views.hpp has both.
#pragma once
#include "config.hpp"
#include "periodic_box.hpp"
#include "state_columns.hpp"

namespace bpm {

enum ParticleFlag : std::uint8_t {
  kFlagFixed = 1u << 0,  // velocity prescribed, not integrated from forces
  kFlagClump = 1u << 1,  // member of a clump: moved by its clump (kernels/clump_pass.hpp)
};

// The discs' columns, each written once (kernels/state_columns.hpp): the list makes both
// the view's members and the store's declarations (engine/particle_store.cpp).
//   id: stable ids (strength draws, user references); vx, vy, omega: mid-step velocities
//   v(t - dt/2) (leapfrog); fx, fy, torque: the unbalanced (pre-damping) force of the last
//   step; inv_mass in double: masses set the time step and the energy exactly; x_ref,
//   y_ref: positions at the last neighbour rebuild, rounded (the rebuild adds the largest
//   rounding to the displacement it checks); free_gap: a lower bound on the gap, at the
//   last rebuild, to every disc and wall not in the disc's contact lists (0: not known) -
//   a disc far from everything may move that far (halved: two such discs may close on
//   each other) before a rebuild is due, kept by a checkpoint so that a restart takes the
//   same rebuilds (NeighborSearch::find_free_gaps).
#define BPM_PARTICLE_COLUMNS(COLUMN, BLOCK)                                                                      \
  COLUMN(std::int64_t, id, "", "stable particle id (never reused)", kColumnState | kColumnFramed)              \
  COLUMN(Real, x, "m", "centre x", kColumnState | kColumnFramed)                                               \
  COLUMN(Real, y, "m", "centre y", kColumnState | kColumnFramed)                                               \
  COLUMN(Real, vx, "m/s", "velocity x at the last half step", kColumnState | kColumnFramed)                    \
  COLUMN(Real, vy, "m/s", "velocity y at the last half step", kColumnState | kColumnFramed)                    \
  COLUMN(Real, theta, "rad", "rotation", kColumnState | kColumnFramed)                                         \
  COLUMN(Real, omega, "rad/s", "angular velocity at the last half step", kColumnState | kColumnFramed)         \
  COLUMN(Real32, fx, "N", "unbalanced force x of the last step", kColumnState | kColumnFramed)                 \
  COLUMN(Real32, fy, "N", "unbalanced force y of the last step", kColumnState | kColumnFramed)                 \
  COLUMN(Real32, torque, "N m", "unbalanced torque of the last step", kColumnState)                            \
  COLUMN(Real, radius, "m", "disc radius", kColumnState | kColumnFramed)                                       \
  COLUMN(Real, inv_mass, "1/kg", "1 / mass (density scaling may change it)", kColumnState)                     \
  COLUMN(Real, inv_inertia, "1/(kg m2)", "1 / moment of inertia", kColumnState)                                \
  COLUMN(Real32, x_ref, "m", "x at the last neighbour rebuild (single precision)", kColumnState)               \
  COLUMN(Real32, y_ref, "m", "y at the last neighbour rebuild (single precision)", kColumnState)               \
  COLUMN(Real32, free_gap, "m",                                                                                \
         "lower bound, at the last rebuild, on the gap to every disc and wall not in the disc's contact lists " \
         "(0: not known, the skin applies)",                                                                    \
         kColumnState | kColumnZeroDefault)                                                                     \
  COLUMN(Index, material, "", "material index", kColumnState)                                                  \
  COLUMN(std::uint8_t, flags, "", "bit 0: fixed (velocity prescribed)", kColumnState)
struct ParticleColumns {
  BPM_STATE_MEMBERS(BPM_PARTICLE_COLUMNS)
  BPM_STATE_DECLARE(ParticleColumns, BPM_PARTICLE_COLUMNS)
};

// External force and torque added every step (coupling to another solver); null unless
// a program set one (engine/particle_store.hpp enable_external_forces).
#define BPM_PARTICLE_EXTERNAL_COLUMNS(COLUMN, BLOCK)                                               \
  COLUMN(Real, fx_ext, "N", "external force x added every step", kColumnState | kColumnWritable)  \
  COLUMN(Real, fy_ext, "N", "external force y added every step", kColumnState | kColumnWritable)  \
  COLUMN(Real, torque_ext, "N m", "external torque added every step", kColumnState | kColumnWritable)
struct ParticleExternalColumns {
  BPM_STATE_MEMBERS(BPM_PARTICLE_EXTERNAL_COLUMNS)
  BPM_STATE_DECLARE(ParticleExternalColumns, BPM_PARTICLE_EXTERNAL_COLUMNS)
};

// 1 + the index of the clump a disc belongs to (0: none, as rows start zeroed); null
// unless the run has clumps (engine/particle_store.hpp enable_clumps).
#define BPM_PARTICLE_CLUMP_COLUMNS(COLUMN, BLOCK) \
  COLUMN(Index, clump, "", "1 + the index of its clump (0: none)", kColumnState | kColumnFramed)
struct ParticleClumpColumns {
  BPM_STATE_MEMBERS(BPM_PARTICLE_CLUMP_COLUMNS)
  BPM_STATE_DECLARE(ParticleClumpColumns, BPM_PARTICLE_CLUMP_COLUMNS)
};

struct ParticleView : ParticleColumns, ParticleExternalColumns, ParticleClumpColumns {
  Index n = 0;
  // The periodic cell (all zero without one): not a column, kept across rebinds.
  PeriodicBox box;
};

// Rigid clumps of discs (docs/physics.md "Clumps"): the body's pose and motion; its
// members are rows [first, first + count) of ClumpMemberView.
#define BPM_CLUMP_COLUMNS(COLUMN, BLOCK)                                                                   \
  COLUMN(Real, x, "m", "centre of mass x", kColumnState)                                                   \
  COLUMN(Real, y, "m", "centre of mass y", kColumnState)                                                   \
  COLUMN(Real, theta, "rad", "rotation from the pose it was made in", kColumnState)                        \
  COLUMN(Real, vx, "m/s", "velocity x at the last half step", kColumnState)                                \
  COLUMN(Real, vy, "m/s", "velocity y at the last half step", kColumnState)                                \
  COLUMN(Real, omega, "rad/s", "angular velocity at the last half step", kColumnState)                     \
  COLUMN(Real, inv_mass, "1/kg", "1 / mass of the union of its discs", kColumnState)                       \
  COLUMN(Real, inv_inertia, "1/(kg m2)", "1 / moment of inertia about the centre of mass", kColumnState)   \
  COLUMN(Index, first, "", "first row of its members", kColumnState)                                       \
  COLUMN(Index, count, "", "number of members", kColumnState)
struct ClumpColumns {
  BPM_STATE_MEMBERS(BPM_CLUMP_COLUMNS)
  BPM_STATE_DECLARE(ClumpColumns, BPM_CLUMP_COLUMNS)
};
struct ClumpView : ClumpColumns {
  Index n = 0;
};

// A member's id, its store index (refreshed at every neighbour rebuild) and its centre
// relative to the centre of mass in the body frame (theta = 0).
#define BPM_CLUMP_MEMBER_COLUMNS(COLUMN, BLOCK)                                                      \
  COLUMN(std::int64_t, id, "", "member disc id", kColumnState)                                     \
  COLUMN(Index, particle, "", "member store index (derived at each rebuild)", 0)                   \
  COLUMN(Real, dx, "m", "member centre from the centre of mass, body frame x", kColumnState)       \
  COLUMN(Real, dy, "m", "member centre from the centre of mass, body frame y", kColumnState)
struct ClumpMemberColumns {
  BPM_STATE_MEMBERS(BPM_CLUMP_MEMBER_COLUMNS)
  BPM_STATE_DECLARE(ClumpMemberColumns, BPM_CLUMP_MEMBER_COLUMNS)
};
struct ClumpMemberView : ClumpMemberColumns {
  Index n = 0;
};

// A wall segment x0 -> x1 (the specimen to its left) and its velocity: what kernels read.
#define BPM_WALL_COLUMNS(COLUMN, BLOCK)                                                                 \
  COLUMN(Real, x0, "m", "first end x (the specimen lies to the left of x0 -> x1)", kColumnState)      \
  COLUMN(Real, y0, "m", "first end y", kColumnState)                                                  \
  COLUMN(Real, x1, "m", "second end x", kColumnState)                                                 \
  COLUMN(Real, y1, "m", "second end y", kColumnState)                                                 \
  COLUMN(Real, vx, "m/s", "velocity x", kColumnState)                                                 \
  COLUMN(Real, vy, "m/s", "velocity y", kColumnState)
struct WallKernelColumns {
  BPM_STATE_MEMBERS(BPM_WALL_COLUMNS)
  BPM_STATE_DECLARE(WallKernelColumns, BPM_WALL_COLUMNS)
};
struct WallView : WallKernelColumns {
  Index n = 0;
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
