// Compile-only check: every kernel header instantiated in __global__ functions for
// every law of kernels/law_list.hpp (each contact law with each bonded law), so the
// build breaks the day a kernel or a law stops being device-clean. The bodies are the
// host's own headers: the same source. Nothing here runs.
#include "kernels/cell_sort.hpp"
#include "kernels/clump_pass.hpp"
#include "kernels/contact_pass.hpp"
#include "kernels/energy.hpp"
#include "kernels/features.hpp"
#include "kernels/leapfrog.hpp"
#include "kernels/law_list.hpp"
#include "kernels/rng.hpp"
#include "kernels/segment_wall.hpp"
#include "kernels/timestep.hpp"
#include "kernels/wall_pass.hpp"

namespace bpm {

template <class Model, class Bond, class F, bool kPeriodic>
__global__ void contact_kernel(ContactView c, ParticleView p, PairTableView<typename Model::Pair> law,
                               PairTableView<typename Bond::Pair> bonds, Real dt, ContactPassResult* out) {
  const Index k = blockIdx.x * blockDim.x + threadIdx.x;
  if (k < c.n) {
    Real slip = 0;
    CellSums cell;
    disc_contact_body<Model, Bond, F, false, kPeriodic>(c, p, law, bonds, dt, k, slip, cell, p.box);
    out[k].slip_loss = slip;
    out[k].cell = cell;
    out[k].breaks = (c.bond_state[k] & kBondStepFlags) != 0;
  }
}

template <class Model, class F>
__global__ void wall_kernel(WallContactView c, ParticleView p, WallView w, WallTableView<typename Model::Pair> law,
                            Real dt, Real* out) {
  const Index k = blockIdx.x * blockDim.x + threadIdx.x;
  if (k < c.n) out[k] = wall_contact_body<Model, F>(c, p, w, law, dt, k);
}

template <class F>
__global__ void integrate_kernel(ParticleView p, ContactView c, WallContactView wc, GatherView g,
                                 StepConstants k, IntegrateResult* out) {
  const Index q = blockIdx.x * blockDim.x + threadIdx.x;
  if (q < p.n) {
    gather_forces_body(p, c, wc, g, q);
    IntegrateResult r;
    integrate_body<F, true, true>(p, k, q, p.flags[q], r.damping_loss, r.kinetic, r.boundary_work, r.max_disp2, r.max_jump);
    out[q] = r;
  }
}

template <class Model, class Bond, bool kBonds>
__global__ void timestep_kernel(ParticleView p, ContactView c, WallContactView wc, WallView w, GatherView g,
                                PairTableView<typename Model::Pair> law, WallTableView<typename Model::Pair> wl,
                                PairTableView<typename Bond::Pair> bonds, StiffnessQuery query, Real* out) {
  const Index q = blockIdx.x * blockDim.x + threadIdx.x;
  if (q < p.n) out[q] = critical_step2_body<Model, Bond, kBonds>(p, c, wc, w, g, law, wl, bonds, query, q);
}

template <class Model, class Bond>
__global__ void energy_kernel(ContactView c, ParticleView p, PairTableView<typename Model::Pair> law,
                              PairTableView<typename Bond::Pair> bonds, StrainEnergyTerms* out) {
  const Index k = blockIdx.x * blockDim.x + threadIdx.x;
  if (k < c.n) out[k] = contact_strain_energy_body<Model, Bond>(c, p, law, bonds, k);
}

template <class F>
__global__ void clump_kernel(ClumpView c, ClumpMemberView m, ParticleView p, StepConstants k, IntegrateResult* out) {
  const Index q = blockIdx.x * blockDim.x + threadIdx.x;
  if (q < c.n) {
    IntegrateResult r;
    clump_body<F>(c, m, p, k, q, r);
    out[q] = r;
  }
}

__global__ void cell_kernel(GridSpec g, const Real* x, const Real* y, Index n, Index* cell) {
  const Index q = blockIdx.x * blockDim.x + threadIdx.x;
  if (q < n) cell[q] = cell_of(g, x[q], y[q]);
}

__global__ void strength_kernel(std::uint64_t seed, Index n, double* out) {
  const Index q = blockIdx.x * blockDim.x + threadIdx.x;
  if (q < n) out[q] = positive_normal(hash_key(seed, q, q + 1, 1), 50e6, 5e6);
}

using Plain = Features<false, false, false, false>;
using Frictional = Features<true, false, true, true>;
using Bonded = Features<true, true, true, true>;

// Naming a kernel's specialisation in host code makes nvcc compile it for the device:
// every pair of a contact law and a bonded law, from the one list of laws.
template <class Model, class Bond>
void instantiate_laws() {
  (void)&contact_kernel<Model, Bond, Plain, false>;
  (void)&contact_kernel<Model, Bond, Bonded, false>;
  (void)&contact_kernel<Model, Bond, Bonded, true>;
  (void)&wall_kernel<Model, Plain>;
  (void)&wall_kernel<Model, Frictional>;
  (void)&timestep_kernel<Model, Bond, true>;
  (void)&energy_kernel<Model, Bond>;
}

void instantiate_every_law() {
  ContactModels::for_each([](auto contact) {
    BondModels::for_each([](auto bond) {
      instantiate_laws<typename decltype(contact)::type, typename decltype(bond)::type>();
    });
  });
}

template __global__ void integrate_kernel<Bonded>(ParticleView, ContactView, WallContactView, GatherView,
                                                  StepConstants, IntegrateResult*);
template __global__ void clump_kernel<Bonded>(ClumpView, ClumpMemberView, ParticleView, StepConstants,
                                              IntegrateResult*);
template __global__ void integrate_kernel<Plain>(ParticleView, ContactView, WallContactView, GatherView,
                                                 StepConstants, IntegrateResult*);

}  // namespace bpm
