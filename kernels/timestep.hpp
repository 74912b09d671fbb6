// Critical time-step estimate (physics.md "Local damping and time integration"):
// dt_i = min(sqrt(m_i / kt_i), sqrt(I_i / kr_i)) with
//   kt_i = sum max(Kn, Ks) + max(kbar_n, kbar_s) A,
//   kr_i = sum Ks d^2 + kbar_s A d^2 + kbar_n I
// over the contacts and bonds of disc i, walls included.
#pragma once
#include "contact_pass.hpp"
#include "leapfrog.hpp"
#include "segment_wall.hpp"

namespace bpm {

struct StiffnessSum {
  Real kt = 0, kr = 0;
};

// A contact contributes if touching, or, when count_candidates is set, if it is a
// candidate pair at all (the stepper's conservative choice: every contact that can
// form before the next rebuild is counted). Bonds always contribute.
template <bool kBonds>
BPM_HD inline void add_pair_stiffness(StiffnessSum& s, const ContactView& c, const ParticleView& p,
                                      const PairLawView& law, const BondLawView& bond_law,
                                      bool count_candidates, Index k, bool as_a) {
  const Index a = c.i[k], b = c.j[k];
  const Real dx = p.x[b] - p.x[a], dy = p.y[b] - p.y[a];
  const Real ra = p.radius[a], rb = p.radius[b];
  const Real overlap = ra + rb - k_sqrt(dx * dx + dy * dy);
  // One material (the study's case): no per-contact material lookups.
  const Index pair = law.n_materials == 1 ? 0 : p.material[a] * law.n_materials + p.material[b];
  const Real arm = (as_a ? ra : rb) - Real(0.5) * k_max(overlap, Real(0));
  if (overlap > Real(0) || count_candidates) {
    const Real kn = law.kn[pair], ks = law.ks[pair];
    s.kt += k_max(kn, ks);
    s.kr += ks * arm * arm;
  }
  if constexpr (kBonds) {
    if (c.bond_state[k] == kBondIntact) {
      const BondGeometry bg = bond_geometry(ra, rb, bond_law.lambda[pair], bond_law.ebar[pair],
                                            bond_law.ks_over_kn[pair], bond_law.thickness);
      s.kt += k_max(bg.kn_area, bg.ks_area);
      s.kr += bg.ks_area * arm * arm + bg.kn_inertia;
    }
  }
}

// Returns the squared critical step of disc q (kHugeReal when nothing restrains it).
// kt_i and kr_i of ball q (physics.md "Time step"): its contacts, bonds and walls.
template <bool kBonds>
BPM_HD inline StiffnessSum stiffness_sum_body(const ParticleView& p, const ContactView& c,
                                              const WallContactView& wc, const WallView& walls,
                                              const GatherView& g, const PairLawView& law,
                                              const WallLawView& wall_law,
                                              const BondLawView& bond_law, bool count_candidates,
                                              Index q) {
  StiffnessSum s;
  for (Index m = g.i_offset[q]; m < g.i_offset[q + 1]; ++m)
    add_pair_stiffness<kBonds>(s, c, p, law, bond_law, count_candidates, m, true);
  for (Index m = g.j_offset[q]; m < g.j_offset[q + 1]; ++m)
    add_pair_stiffness<kBonds>(s, c, p, law, bond_law, count_candidates, g.j_list[m], false);
  for (Index m = g.wall_offset[q]; m < g.wall_offset[q + 1]; ++m) {
    const Index w = wc.w[m];
    const SegmentPoint sp = closest_on_segment(p.x[q], p.y[q], walls.x0[w], walls.y0[w],
                                               walls.x1[w], walls.y1[w]);
    const Real r = p.radius[q];
    if (sp.dist < r || count_candidates) {
      const Index idx = p.material[q] * wall_law.n_walls + w;
      const Real arm = r - Real(0.5) * k_max(r - sp.dist, Real(0));
      s.kt += k_max(wall_law.kn[idx], wall_law.ks[idx]);
      s.kr += wall_law.ks[idx] * arm * arm;
    }
  }
  return s;
}

// min(m_i / kt_i, I_i / kr_i): the square of ball q's critical step.
template <bool kBonds>
BPM_HD inline Real critical_step2_body(const ParticleView& p, const ContactView& c,
                                       const WallContactView& wc, const WallView& walls,
                                       const GatherView& g, const PairLawView& law,
                                       const WallLawView& wall_law, const BondLawView& bond_law,
                                       bool count_candidates, Index q) {
  const StiffnessSum s =
      stiffness_sum_body<kBonds>(p, c, wc, walls, g, law, wall_law, bond_law, count_candidates, q);
  Real dt2 = kHugeReal;
  if (s.kt > Real(0)) dt2 = k_min(dt2, Real(1) / (p.inv_mass[q] * s.kt));
  if (s.kr > Real(0)) dt2 = k_min(dt2, Real(1) / (p.inv_inertia[q] * s.kr));
  return dt2;
}

}  // namespace bpm
