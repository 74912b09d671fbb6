#include "engine/diagnostics.hpp"

#include <cmath>

#include "engine/feature_dispatch.hpp"
#include "kernels/energy.hpp"
#include "kernels/pair_kinematics.hpp"
#include "kernels/segment_wall.hpp"
#include "kernels/det_math.hpp"

namespace bpm {
namespace {

struct Sum2 {
  double a = 0, b = 0;
  Sum2& operator+=(const Sum2& o) {
    a += o.a;
    b += o.b;
    return *this;
  }
};

}  // namespace

StrainEnergy strain_energy(World& w) {
  const ParticleView p = w.particles.view();
  const ContactView c = w.contacts.view();
  const WallContactView wc = w.wall_contacts.view();
  const WallView walls = w.walls.view();
  return with_laws(w, [&](const auto& law_tables, const auto& bond_tables) {
    using Model = typename std::decay_t<decltype(law_tables)>::Type;
    using Bond = typename std::decay_t<decltype(bond_tables)>::Type;
    const auto law = law_tables.pair_view();
    const auto wall_law = law_tables.wall_view();
    const auto bonds = bond_tables.view();
    const StrainEnergyTerms s = w.backend.template ordered_reduce<StrainEnergyTerms>(
        c.n, [=](Index k) { return contact_strain_energy_body<Model, Bond>(c, p, law, bonds, k); });
    StrainEnergy out{s.contacts, s.bonds};
    for (Index k = 0; k < wc.n; ++k) out.contacts += wall_strain_energy_body<Model>(wc, p, walls, wall_law, k);
    return out;
  });
}

double unbalanced_force_ratio(World& w) {
  const ParticleView p = w.particles.view();
  const ContactView c = w.contacts.view();
  const Sum2 net = w.backend.ordered_reduce<Sum2>(p.n, [=](Index q) {
    if (p.flags[q] & kFlagFixed) return Sum2{};
    return Sum2{det::hypot(p.fx[q], p.fy[q]), 1.0};
  });
  const Sum2 cf = w.backend.ordered_reduce<Sum2>(c.n, [=](Index k) {
    const double f = det::hypot(c.fx[k], c.fy[k]);
    return f > 0 ? Sum2{f, 1.0} : Sum2{};
  });
  Sum2 all = cf;
  const WallContactView& wc = w.wall_contacts.view();
  for (Index k = 0; k < wc.n; ++k) {
    const double f = det::hypot(wc.fx[k], wc.fy[k]);
    if (f > 0) all += Sum2{f, 1.0};
  }
  if (net.b == 0) return 0;
  const double mean_net = net.a / net.b;
  if (all.b == 0 || all.a == 0) return mean_net > 0 ? HUGE_VAL : 0;
  return mean_net / (all.a / all.b);
}

double mean_coordination(World& w) {
  const ParticleView p = w.particles.view();
  const ContactView c = w.contacts.view();
  double touching = 0;
  for (Index k = 0; k < c.n; ++k) {
    const bool bonded = c.bond_state[k] == kBondIntact;
    if (bonded || pair_overlap(p, c.i[k], c.j[k]) > 0) {
      touching += (p.flags[c.i[k]] & kFlagFixed) ? 0 : 1;
      touching += (p.flags[c.j[k]] & kFlagFixed) ? 0 : 1;
    }
  }
  const WallContactView& wc = w.wall_contacts.view();
  const WallView& ws = w.walls.view();
  for (Index k = 0; k < wc.n; ++k) {
    const Index a = wc.p[k], wall = wc.w[k];
    const SegmentPoint sp = closest_on_segment(p.x[a], p.y[a], ws.x0[wall], ws.y0[wall], ws.x1[wall], ws.y1[wall]);
    if (sp.dist < p.radius[a] && !(p.flags[a] & kFlagFixed)) touching += 1;
  }
  Index free_discs = 0;
  for (Index q = 0; q < p.n; ++q) free_discs += !(p.flags[q] & kFlagFixed);
  return free_discs > 0 ? touching / free_discs : 0;
}

double EnergyTally::closure() const {
  const double lhs = boundary_work;
  const double rhs = stored() - initial_stored + dissipated();
  return std::abs(lhs - rhs) / std::max(std::abs(lhs), 1e-300);
}

}  // namespace bpm
