#include "diagnostics.hpp"

#include <cmath>

#include "../kernels/contact_pass.hpp"
#include "../kernels/segment_wall.hpp"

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

Real pair_overlap(const ParticleView& p, Index a, Index b) {
  const Real dx = p.x[b] - p.x[a], dy = p.y[b] - p.y[a];
  return p.radius[a] + p.radius[b] - std::sqrt(dx * dx + dy * dy);
}

}  // namespace

StrainEnergy strain_energy(World& w) {
  const ParticleView p = w.particles.view();
  const ContactView c = w.contacts.view();
  const Index nm = static_cast<Index>(w.materials.size());
  const Real* kn = w.law_kn.data();
  const Real* ks = w.law_ks.data();
  const Real* lam = w.bond_lambda.data();
  const Real* ebar = w.bond_ebar.data();
  const Real* ratio = w.bond_ratio.data();
  const Real t = w.settings.thickness;
  const Sum2 s = w.backend.ordered_reduce<Sum2>(c.n, [=](Index k) {
    Sum2 e;
    const Index a = c.i[k], b = c.j[k];
    const Index pair = p.material[a] * nm + p.material[b];
    const Real u = pair_overlap(p, a, b);
    if (u > 0) {
      const Real fn = kn[pair] * u;
      e.a = fn * fn / (2 * kn[pair]) + (ks[pair] > 0 ? c.fs[k] * c.fs[k] / (2 * ks[pair]) : 0);
    }
    if (c.bond_state[k] == kBondIntact) {
      const BondGeometry bg =
          bond_geometry(p.radius[a], p.radius[b], lam[pair], ebar[pair], ratio[pair], t);
      e.b = bond_strain_energy(bg, {c.bfn[k], c.bfs[k], c.bm[k]});
    }
    return e;
  });
  StrainEnergy out{s.a, s.b};
  const WallContactStore& wc = w.wall_contacts;
  const Index nw = w.walls.size();
  for (Index k = 0; k < wc.size(); ++k) {
    const Index a = wc.p_[k], wall = wc.w_[k];
    const SegmentPoint sp = closest_on_segment(p.x[a], p.y[a], w.walls.x0_[wall], w.walls.y0_[wall],
                                               w.walls.x1_[wall], w.walls.y1_[wall]);
    const Real u = p.radius[a] - sp.dist;
    if (u <= 0) continue;
    const Index idx = p.material[a] * nw + wall;
    const Real fn = w.wall_kn[idx] * u;
    out.contacts += fn * fn / (2 * w.wall_kn[idx]);
    if (w.wall_ks[idx] > 0) out.contacts += wc.fs_[k] * wc.fs_[k] / (2 * w.wall_ks[idx]);
  }
  return out;
}

double unbalanced_force_ratio(World& w) {
  const ParticleView p = w.particles.view();
  const ContactView c = w.contacts.view();
  const Sum2 net = w.backend.ordered_reduce<Sum2>(p.n, [=](Index q) {
    if (p.flags[q] & kFlagFixed) return Sum2{};
    return Sum2{std::hypot(p.fx[q], p.fy[q]), 1.0};
  });
  const Sum2 cf = w.backend.ordered_reduce<Sum2>(c.n, [=](Index k) {
    const double f = std::hypot(c.fx[k], c.fy[k]);
    return f > 0 ? Sum2{f, 1.0} : Sum2{};
  });
  Sum2 all = cf;
  const WallContactStore& wc = w.wall_contacts;
  for (Index k = 0; k < wc.size(); ++k) {
    const double f = std::hypot(wc.fx_[k], wc.fy_[k]);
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
  const WallContactStore& wc = w.wall_contacts;
  for (Index k = 0; k < wc.size(); ++k) {
    const Index a = wc.p_[k], wall = wc.w_[k];
    const SegmentPoint sp = closest_on_segment(p.x[a], p.y[a], w.walls.x0_[wall], w.walls.y0_[wall],
                                               w.walls.x1_[wall], w.walls.y1_[wall]);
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
