// The contact pass over a chunk (kernels/contact_pass.hpp disc_contact_block): on an
// AVX-512 build it reads the first discs of 16 contacts with two loads per field and a
// permutation where they lie within 16 store rows, and by gathers where not. Either way
// each contact must come out as the contact law gives it alone: the same bits as the
// law applied contact by contact (on other builds both are the same loop), and the
// hand-computed force where one is known.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "engine/aligned_vector.hpp"
#include "engine/contact_blocks_x86.hpp"
#include "kernels/contact_pass.hpp"
#include "kernels/features.hpp"
#include "kernels/linear_contact.hpp"

using namespace bpm;

namespace {

// Columns as the stores keep them (64-byte aligned), so that a large model's streamed
// slots (whole aligned lines) are taken here too.
struct Scene {
  Column<Real> x, y, vx, vy, omega, radius;
  Column<Index> i, j;
  Column<std::int32_t> bond_state;
  Column<Real> fs, bfn, bfs, bm;
  Column<Real32> fx, fy, ti, tj, sigma_c, tau_c;

  ParticleView particles() {
    ParticleView p;
    p.n = static_cast<Index>(x.size());
    p.x = x.data();
    p.y = y.data();
    p.vx = vx.data();
    p.vy = vy.data();
    p.omega = omega.data();
    p.radius = radius.data();
    return p;
  }
  ContactView contacts() {
    ContactView c;
    c.n = static_cast<Index>(i.size());
    c.i = i.data();
    c.j = j.data();
    c.fx = fx.data();
    c.fy = fy.data();
    c.ti = ti.data();
    c.tj = tj.data();
    c.fs = fs.data();
    c.bond_state = bond_state.data();
    c.bfn = bfn.data();
    c.bfs = bfs.data();
    c.bm = bm.data();
    c.sigma_c = sigma_c.data();
    c.tau_c = tau_c.data();
    return c;
  }
};

// 60 discs on a wavy row, 1 mm apart, radius 0.6 mm: each disc's next neighbour touches
// it, the one after is 2 mm off (held by a bond or open), and discs 25-39 are first in
// no contact, so that the block around them spans more than 16 rows (discs 21-40), and
// the last whole block runs into the store's end: both fall back to gathers.
Scene make_scene() {
  Scene s;
  const int n = 60;
  for (int q = 0; q < n; ++q) {
    s.x.push_back(1e-3 * q);
    s.y.push_back(1e-5 * std::sin(0.7 * q));
    s.vx.push_back(1e-3 * std::cos(1.3 * q));
    s.vy.push_back(-2e-3 * std::sin(0.4 * q));
    s.omega.push_back(0.5 * std::sin(2.1 * q));
    s.radius.push_back(0.6e-3 * (1 + 0.01 * std::cos(q)));
  }
  for (int q = 0; q < n; ++q) {
    if (q >= 25 && q < 40) continue;
    for (int d : {1, 2, 5}) {
      if (q + d >= n) continue;
      const int k = static_cast<int>(s.i.size());
      s.i.push_back(q);
      s.j.push_back(q + d);
      s.bond_state.push_back(d == 5 ? kBondNone : kBondIntact);
      s.fs.push_back(1e-2 * std::sin(0.3 * k));
      s.bfn.push_back(d == 5 ? 0 : 5.0 * std::cos(0.2 * k));
      s.bfs.push_back(d == 5 ? 0 : 2.0 * std::sin(0.5 * k));
      s.bm.push_back(d == 5 ? 0 : 1e-3 * std::cos(0.9 * k));
      // Some bonds weak enough to break this step.
      s.sigma_c.push_back(k % 7 == 0 ? 1e3f : 5e7f);
      s.tau_c.push_back(k % 11 == 0 ? 1e3f : 5e7f);
    }
  }
  const std::size_t m = s.i.size();
  s.fx.assign(m, 0);
  s.fy.assign(m, 0);
  s.ti.assign(m, 0);
  s.tj.assign(m, 0);
  return s;
}

template <class V>
bool same_bits(const V& a, const V& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0;
}

}  // namespace

TEST_CASE("the contact pass over a chunk gives each contact the law's own bits", "[contact]") {
  using F = Features<true, true, true, true>;
  LinearContact::Params params;
  const Real thickness = 1e-3;
  const LinearContact::Pair law_row = LinearContact::mix(params, params, 0.5, thickness);
  const ParallelBond::Pair bond_row = ParallelBond::mix(ParallelBond::Params{}, ParallelBond::Params{}, thickness);
  const PairTableView<LinearContact::Pair> law{1, &law_row};
  const PairTableView<ParallelBond::Pair> bonds{1, &bond_row};
  const Real dt = 1e-7;

  Scene one = make_scene(), chunk = make_scene();
  REQUIRE(one.i.size() > 100);
  Real slip_one = 0;
  {
    const ContactView c = one.contacts();
    const ParticleView p = one.particles();
    CellSums unused;
    for (Index k = 0; k < c.n; ++k) disc_contact_body<LinearContact, ParallelBond, F, true>(c, p, law, bonds, dt, k, slip_one, unused);
  }
  const ContactPassResult r =
      disc_contact_block<LinearContact, ParallelBond, F, false, HostContactBlocks>(chunk.contacts(), chunk.particles(), law, bonds, dt, 0, chunk.contacts().n);

  // Every slot and history column to the bit.
  auto same_contacts = [&](const Scene& a, const Scene& b) {
    CHECK(same_bits(a.fx, b.fx));
    CHECK(same_bits(a.fy, b.fy));
    CHECK(same_bits(a.ti, b.ti));
    CHECK(same_bits(a.tj, b.tj));
    CHECK(same_bits(a.fs, b.fs));
    CHECK(same_bits(a.bfn, b.bfn));
    CHECK(same_bits(a.bfs, b.bfs));
    CHECK(same_bits(a.bm, b.bm));
    CHECK(same_bits(a.bond_state, b.bond_state));
  };
  same_contacts(one, chunk);
  // The slip loss is summed in another order: equal to rounding.
  CHECK(r.slip_loss == Approx(slip_one).epsilon(1e-12));
  CHECK(r.breaks > 0);

  // As a large model runs it (slots streamed past the caches, rows prefetched): the same bits.
  Scene large = make_scene();
  const ContactPassResult rl = disc_contact_block<LinearContact, ParallelBond, F, false, HostContactBlocks>(large.contacts(), large.particles(), law, bonds,
                                                                    dt, 0, large.contacts().n, true);
  same_contacts(one, large);
  CHECK(rl.slip_loss == r.slip_loss);
  CHECK(rl.breaks == r.breaks);
  // The portable loop a device runs (kernels/contact_pass.hpp GroupedContacts): the same bits.
  Scene grouped = make_scene();
  const ContactPassResult rg = disc_contact_block<LinearContact, ParallelBond, F, false, GroupedContacts>(
      grouped.contacts(), grouped.particles(), law, bonds, dt, 0, grouped.contacts().n, true);
  same_contacts(one, grouped);
  CHECK(rg.slip_loss == r.slip_loss);
  CHECK(rg.breaks == r.breaks);

  // Independent values, from the scene as made (contacts of disc 0: (0,1), (0,2), (0,5)).
  const Scene fresh = make_scene();
  auto branch = [&](Index a, Index b, Real& nx, Real& ny) {
    const Real dx = fresh.x[b] - fresh.x[a], dy = fresh.y[b] - fresh.y[a];
    const Real dist = std::sqrt(dx * dx + dy * dy);
    nx = dx / dist;
    ny = dy / dist;
    return dist;
  };
  // (0,5): open and unbonded, it carries nothing.
  REQUIRE(chunk.j[2] == 5);
  CHECK(chunk.fx[2] == 0);
  CHECK(chunk.fy[2] == 0);
  // The bond's normal force after the step: Fbar_n + kbar_n A dUn (kbar_n = Ebar / (RA + RB),
  // A = 2 lambda min(RA, RB) t).
  auto bond_fn = [&](Index k, Index a, Index b, Real nx, Real ny) {
    const Real kn_area = bond_row.pb_modulus / (fresh.radius[a] + fresh.radius[b]) * 2 *
                         (bond_row.pb_radius_multiplier * std::min(fresh.radius[a], fresh.radius[b])) * thickness;
    const Real dun = -((fresh.vx[b] - fresh.vx[a]) * nx + (fresh.vy[b] - fresh.vy[a]) * ny) * dt;
    return fresh.bfn[k] + kn_area * dun;
  };
  // (0,1): touching and bonded: the slot's normal component is kn U plus the bond's.
  Real nx, ny;
  const Real overlap = fresh.radius[0] + fresh.radius[1] - branch(0, 1, nx, ny);
  REQUIRE(overlap > 0);
  REQUIRE(chunk.bond_state[0] == kBondIntact);
  CHECK(chunk.fx[0] * nx + chunk.fy[0] * ny == Approx(law_row.kn * overlap + bond_fn(0, 0, 1, nx, ny)).epsilon(1e-5));
  // (0,2): 2 mm apart, held by its bond alone.
  const Real dist = branch(0, 2, nx, ny);
  REQUIRE(fresh.radius[0] + fresh.radius[2] < dist);
  REQUIRE(chunk.bond_state[1] == kBondIntact);
  CHECK(chunk.fx[1] * nx + chunk.fy[1] * ny == Approx(bond_fn(1, 0, 2, nx, ny)).epsilon(1e-5));
}
