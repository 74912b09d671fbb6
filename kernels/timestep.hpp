// Critical time-step estimate (docs/physics.md "Local damping and time integration"):
// dt_i = min(sqrt(m_i / kt_i), sqrt(I_i / kr_i)) with
//   kt_i = sum max(Kn, Ks) + max(kbar_n, kbar_s) A,
//   kr_i = sum Ks d^2 + kbar_s A d^2 + kbar_n I
// over the contacts and bonds of disc i, walls included; Kn and Ks are the contact
// model's tangent stiffnesses (kernels/contact_model.hpp).
#pragma once
#include "pair_kinematics.hpp"
#include "bond_model.hpp"
#include "segment_wall.hpp"
#include "views.hpp"

namespace bpm {

struct StiffnessSum {
  Real kt = 0, kr = 0;
};

// Which contacts count. With count_candidates (the stepper's conservative choice) every
// candidate counts as touching, at the largest overlap it can reach before the next
// rebuild, max(U, 0) + skin (each disc moves at most skin/2 in between), so the step
// holds for every contact that can form or stiffen; else only touching contacts, at U.
struct StiffnessQuery {
  bool count_candidates = true;
  Real skin = 0;
};

BPM_HD inline Real overlap_bound(const StiffnessQuery& q, Real overlap) {
  return q.count_candidates ? k_max(overlap, Real(0)) + q.skin : overlap;
}

template <class Model, class Bond, bool kBonds>
BPM_HD inline void add_pair_stiffness(StiffnessSum& s, const ContactView& c, const ParticleView& p,
                                      const PairTableView<typename Model::Pair>& law,
                                      const PairTableView<typename Bond::Pair>& bonds,
                                      const StiffnessQuery& query, Index k, bool as_a) {
  const Index a = c.i[k], b = c.j[k];
  const Real ra = p.radius[a], rb = p.radius[b];
  const Real overlap = pair_overlap(p, a, b);
  const Real arm = (as_a ? ra : rb) - Real(0.5) * k_max(overlap, Real(0));
  const bool law_counts = overlap > Real(0) || query.count_candidates;
  if constexpr (kBonds && Bond::kReplacesContact) {
    if (c.bond_state[k] == kBondIntact) {
      // Bond or contact law, never both at once: the stiffer of the two (the contact law
      // takes over when the bond is deleted, which may be between two estimates).
      Real kt = 0, kr = 0, bt = 0, br = 0;
      if (law_counts) {
        const ContactStiffness k2 = Model::stiffness(law.of(p, a, b), overlap_bound(query, overlap),
                                                     Model::contact_radius(ra, rb));
        kt = k_max(k2.kn, k2.ks);
        kr = k2.ks * arm * arm;
      }
      Bond::add_stiffness(bonds.of(p, a, b), c, k, ra, rb, arm, bt, br);
      s.kt += k_max(kt, bt);
      s.kr += k_max(kr, br);
      return;
    }
  }
  if (law_counts) {
    const ContactStiffness k2 = Model::stiffness(law.of(p, a, b), overlap_bound(query, overlap),
                                                 Model::contact_radius(ra, rb));
    s.kt += k_max(k2.kn, k2.ks);
    s.kr += k2.ks * arm * arm;
  }
  if constexpr (kBonds && !Bond::kReplacesContact) {
    if (c.bond_state[k] == kBondIntact)
      Bond::add_stiffness(bonds.of(p, a, b), c, k, ra, rb, arm, s.kt, s.kr);
  }
}

// kt_i and kr_i of ball q: its contacts, bonds and walls.
template <class Model, class Bond, bool kBonds>
BPM_HD inline StiffnessSum stiffness_sum_body(const ParticleView& p, const ContactView& c,
                                              const WallContactView& wc, const WallView& walls,
                                              const GatherView& g,
                                              const PairTableView<typename Model::Pair>& law,
                                              const WallTableView<typename Model::Pair>& wall_law,
                                              const PairTableView<typename Bond::Pair>& bonds,
                                              const StiffnessQuery& query, Index q) {
  StiffnessSum s;
  for (Index m = g.i_offset[q]; m < g.i_offset[q + 1]; ++m)
    add_pair_stiffness<Model, Bond, kBonds>(s, c, p, law, bonds, query, m, true);
  for (Index m = g.j_offset[q]; m < g.j_offset[q + 1]; ++m)
    add_pair_stiffness<Model, Bond, kBonds>(s, c, p, law, bonds, query, g.j_list[m], false);
  for (Index m = g.wall_offset[q]; m < g.wall_offset[q + 1]; ++m) {
    const Index w = wc.w[m];
    const SegmentPoint sp = closest_on_segment(p.x[q], p.y[q], walls.x0[w], walls.y0[w],
                                               walls.x1[w], walls.y1[w]);
    const Real r = p.radius[q];
    if (sp.dist < r || query.count_candidates) {
      const Real overlap = r - sp.dist;
      const Real arm = r - Real(0.5) * k_max(overlap, Real(0));
      const ContactStiffness k2 = Model::stiffness(wall_law.of(p, q, w),
                                                   overlap_bound(query, overlap),
                                                   Model::wall_radius(r));
      s.kt += k_max(k2.kn, k2.ks);
      s.kr += k2.ks * arm * arm;
    }
  }
  return s;
}

// min(m_i / kt_i, I_i / kr_i): the square of ball q's critical step (kHugeReal when
// nothing restrains it).
template <class Model, class Bond, bool kBonds>
BPM_HD inline Real critical_step2_body(const ParticleView& p, const ContactView& c,
                                       const WallContactView& wc, const WallView& walls,
                                       const GatherView& g,
                                       const PairTableView<typename Model::Pair>& law,
                                       const WallTableView<typename Model::Pair>& wall_law,
                                       const PairTableView<typename Bond::Pair>& bonds,
                                       const StiffnessQuery& query, Index q) {
  // A clump member's step is its clump's (engine/stepper.cpp estimate_timestep).
  if (p.flags[q] & kFlagClump) return kHugeReal;
  const StiffnessSum s =
      stiffness_sum_body<Model, Bond, kBonds>(p, c, wc, walls, g, law, wall_law, bonds, query, q);
  Real dt2 = kHugeReal;
  if (s.kt > Real(0)) dt2 = k_min(dt2, Real(1) / (p.inv_mass[q] * s.kt));
  if (s.kr > Real(0)) dt2 = k_min(dt2, Real(1) / (p.inv_inertia[q] * s.kr));
  return dt2;
}

}  // namespace bpm
