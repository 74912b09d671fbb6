// Compile-only check: every kernel header instantiated in __global__ functions, so
// the build breaks the day a kernel stops being device-clean. Nothing here runs.
#include "kernels/cell_sort.hpp"
#include "kernels/contact_pass.hpp"
#include "kernels/leapfrog.hpp"
#include "kernels/linear_contact.hpp"
#include "kernels/parallel_bond.hpp"
#include "kernels/rng.hpp"
#include "kernels/segment_wall.hpp"
#include "kernels/timestep.hpp"
#include "kernels/wall_pass.hpp"

namespace bpm {

template <bool kShear, bool kBonds>
__global__ void contact_kernel(ContactView c, ParticleView p, PairLawView law, BondLawView bl,
                               Real dt, ContactPassResult* out) {
  const Index k = blockIdx.x * blockDim.x + threadIdx.x;
  if (k < c.n) out[k] = disc_contact_body<kShear, kBonds>(c, p, law, bl, dt, k);
}

template <bool kShear>
__global__ void wall_kernel(WallContactView c, ParticleView p, WallView w, WallLawView law, Real dt,
                            Real* out) {
  const Index k = blockIdx.x * blockDim.x + threadIdx.x;
  if (k < c.n) out[k] = wall_contact_body<kShear>(c, p, w, law, dt, k);
}

template <bool kRot, bool kDamp, bool kEnergy>
__global__ void integrate_kernel(ParticleView p, ContactView c, WallContactView wc, GatherView g,
                                 StepConstants k, IntegrateResult* out) {
  const Index q = blockIdx.x * blockDim.x + threadIdx.x;
  if (q < p.n) out[q] = gather_integrate_body<kRot, kDamp, kEnergy>(p, c, wc, g, k, q);
}

template <bool kBonds>
__global__ void timestep_kernel(ParticleView p, ContactView c, WallContactView wc, WallView w,
                                GatherView g, PairLawView law, WallLawView wl, BondLawView bl,
                                Real* out) {
  const Index q = blockIdx.x * blockDim.x + threadIdx.x;
  if (q < p.n) out[q] = critical_step2_body<kBonds>(p, c, wc, w, g, law, wl, bl, true, q);
}

__global__ void cell_kernel(GridSpec g, const Real* x, const Real* y, Index n, Index* cell) {
  const Index q = blockIdx.x * blockDim.x + threadIdx.x;
  if (q < n) cell[q] = cell_of(g, x[q], y[q]);
}

__global__ void strength_kernel(std::uint64_t seed, Index n, double* out) {
  const Index q = blockIdx.x * blockDim.x + threadIdx.x;
  if (q < n) out[q] = positive_normal(hash_key(seed, q, q + 1, 1), 50e6, 5e6);
}

template __global__ void contact_kernel<false, false>(ContactView, ParticleView, PairLawView,
                                                      BondLawView, Real, ContactPassResult*);
template __global__ void contact_kernel<true, false>(ContactView, ParticleView, PairLawView,
                                                     BondLawView, Real, ContactPassResult*);
template __global__ void contact_kernel<true, true>(ContactView, ParticleView, PairLawView,
                                                    BondLawView, Real, ContactPassResult*);
template __global__ void wall_kernel<false>(WallContactView, ParticleView, WallView, WallLawView, Real, Real*);
template __global__ void wall_kernel<true>(WallContactView, ParticleView, WallView, WallLawView, Real, Real*);
template __global__ void integrate_kernel<true, true, true>(ParticleView, ContactView, WallContactView,
                                                            GatherView, StepConstants, IntegrateResult*);
template __global__ void integrate_kernel<false, false, false>(ParticleView, ContactView, WallContactView,
                                                               GatherView, StepConstants, IntegrateResult*);
template __global__ void timestep_kernel<true>(ParticleView, ContactView, WallContactView, WallView,
                                               GatherView, PairLawView, WallLawView, BondLawView, Real*);

}  // namespace bpm
