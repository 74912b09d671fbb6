// Strain energy held by contacts and bonds (docs/physics.md "Energy and
// equilibrium"), evaluated on request: the contact model's own stored_energy and the
// bond's, never re-derived elsewhere.
#pragma once
#include "pair_kinematics.hpp"
#include "bond_model.hpp"
#include "segment_wall.hpp"
#include "views.hpp"

namespace bpm {

// Sums in double whatever Real is: energies are differences of large numbers.
struct StrainEnergyTerms {
  double contacts = 0;  // contact springs, disc-disc and disc-wall
  double bonds = 0;     // bonds
  BPM_HD StrainEnergyTerms& operator+=(const StrainEnergyTerms& o) {
    contacts += o.contacts;
    bonds += o.bonds;
    return *this;
  }
};

template <class Model, class Bond>
BPM_HD inline StrainEnergyTerms contact_strain_energy_body(const ContactView& c, const ParticleView& p,
                                                           const PairTableView<typename Model::Pair>& law,
                                                           const PairTableView<typename Bond::Pair>& bonds,
                                                           Index k) {
  StrainEnergyTerms e;
  const Index a = c.i[k], b = c.j[k];
  const Real ra = p.radius[a], rb = p.radius[b];
  const Real u = pair_overlap(p, a, b);
  const bool bonded = c.bond_state[k] == kBondIntact;
  // A bond that replaces the contact law while it holds leaves the contact no energy.
  if (u > Real(0) && !(Bond::kReplacesContact && bonded))
    e.contacts = Model::stored_energy(law.of(p, a, b), u, Model::contact_radius(ra, rb), c.fs[k]);
  if (bonded)
    e.bonds = Bond::stored_energy(bonds.of(p, a, b), c, k, ra, rb);
  return e;
}

template <class Model>
BPM_HD inline Real wall_strain_energy_body(const WallContactView& c, const ParticleView& p, const WallView& walls,
                                           const WallTableView<typename Model::Pair>& law, Index k) {
  const Index a = c.p[k], w = c.w[k];
  const SegmentPoint sp = closest_on_segment(p.x[a], p.y[a], walls.x0[w], walls.y0[w], walls.x1[w], walls.y1[w]);
  const Real u = p.radius[a] - sp.dist;
  if (u <= Real(0)) return Real(0);
  return Model::stored_energy(law.of(p, a, w), u, Model::wall_radius(p.radius[a]), c.fs[k]);
}

}  // namespace bpm
