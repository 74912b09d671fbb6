// Plain structs of raw pointers handed to kernels: the only thing kernels know of
// the stores. The engine's stores fill them through view(); a CUDA backend fills
// them with device pointers, unchanged kernels run on either.
#pragma once
#include "config.hpp"

namespace bpm {

enum ParticleFlag : std::uint8_t {
  kFlagFixed = 1u << 0,  // velocity prescribed, not integrated from forces
};

struct ParticleView {
  Index n = 0;
  Real* x = nullptr;
  Real* y = nullptr;
  Real* vx = nullptr;  // mid-step velocities v(t - dt/2) (leapfrog)
  Real* vy = nullptr;
  Real* theta = nullptr;
  Real* omega = nullptr;
  Real* fx = nullptr;  // unbalanced (pre-damping) force of the last step
  Real* fy = nullptr;
  Real* torque = nullptr;
  Real* radius = nullptr;
  Real* inv_mass = nullptr;
  Real* inv_inertia = nullptr;
  Real* x_ref = nullptr;  // position at the last neighbour rebuild
  Real* y_ref = nullptr;
  Index* material = nullptr;
  std::uint8_t* flags = nullptr;
};

// Disc-disc contacts, sorted by (i, j) with i < j; one force slot per contact.
struct ContactView {
  Index n = 0;
  Index* i = nullptr;
  Index* j = nullptr;
  Real* fs = nullptr;  // linear-contact shear force along s (history)
  Real* fx = nullptr;  // total force on j (on i: the opposite)
  Real* fy = nullptr;
  Real* ti = nullptr;  // torque on i
  Real* tj = nullptr;  // torque on j
  // Parallel-bond columns (physics.md "Parallel bond"); bond_state 0 = no bond.
  std::uint8_t* bond_state = nullptr;
  Real* bfn = nullptr;
  Real* bfs = nullptr;
  Real* bm = nullptr;
  Real* sigma_c = nullptr;
  Real* tau_c = nullptr;
};

// Disc-wall contacts, sorted by (particle, wall); the particle plays the role of A.
struct WallContactView {
  Index n = 0;
  Index* p = nullptr;
  Index* w = nullptr;
  Real* fs = nullptr;
  Real* fx = nullptr;  // force on the particle
  Real* fy = nullptr;
  Real* t = nullptr;   // torque on the particle
  Real* kn = nullptr;  // normal stiffness while touching, 0 otherwise (servo gain)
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

// Per material-pair linear-law constants, row-major [mat_a * n_materials + mat_b].
struct PairLawView {
  Index n_materials = 0;
  const Real* kn = nullptr;
  const Real* ks = nullptr;
  const Real* mu = nullptr;
};

// Per (material, wall) constants, [mat * n_walls + wall].
struct WallLawView {
  Index n_walls = 0;
  const Real* kn = nullptr;
  const Real* ks = nullptr;
  const Real* mu = nullptr;
};

}  // namespace bpm
