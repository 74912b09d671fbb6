// Installing bonds (docs/physics.md "Specimen genesis" step 4), whatever the bonded law:
// which pairs, within which gap, with the skin widened so the search reaches them; the
// law installs each (kernels/bond_model.hpp install(), with its strength draws).
#include "engine/bond_install.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "engine/error.hpp"
#include "engine/facade_checks.hpp"
#include "engine/stepper.hpp"
#include "kernels/det_math.hpp"
#include "kernels/pair_kinematics.hpp"

namespace bpm {

namespace {

// The gap within which a pair of the law's pair constants b is bonded: a law with a gap
// of its own (a flat joint's fj_install_gap) says, the caller's otherwise.
template <class Bond>
Real install_gap_of(const typename Bond::Pair& b, Real requested) {
  if constexpr (requires { Bond::install_gap(b, requested); }) return Bond::install_gap(b, requested);
  else return requested;
}

// The widest gap any pair of the run's law is bonded within (the search must reach it).
Real widest_install_gap(const BondLaws& law, Real requested) {
  return std::visit(
      [&](const auto& l) {
        using Bond = typename std::decay_t<decltype(l)>::Type;
        Real widest = requested;
        for (const auto& b : l.pairs) widest = std::max(widest, install_gap_of<Bond>(b, requested));
        return widest;
      },
      law);
}

}  // namespace

Index install_bonds(World& w, const BondInstallOptions& opt) {
  facade::require_non_negative("bond max_gap", opt.max_gap, "give metres, or 0 for touching pairs");
  if (!w.prepared) prepare(w);
  const Real max_gap = widest_install_gap(w.bond_law, opt.max_gap);
  // The candidate list must reach every pair to bond: the skin is widened for this one
  // search and then put back, since an intact bond stays a contact at any gap (the
  // rebuild keeps it). A wide skin kept for the run would count every disc within
  // max_gap in the time step (docs/physics.md "Time step") and in every rebuild: a 1 mm
  // gap made the step 2.5 times shorter and each step several times dearer.
  const Real run_skin = w.skin;
  const bool widened = max_gap >= w.skin;
  if (widened) w.skin = max_gap * Real(1.01) + Real(1e-12);
  rebuild(w);
  const ContactView& c = w.contacts.view();
  const ParticleView& p = w.particles.view();
  std::set<std::pair<std::int64_t, std::int64_t>> wanted;
  if (opt.pairs)
    for (const auto& [x, y] : *opt.pairs) {
      for (const std::int64_t id : {x, y})
        if (w.particles.index_of(id) < 0) fail_value("bond pair id", id, "names no particle", "use an id returned by add_particle");
      wanted.insert({std::min(x, y), std::max(x, y)});
    }
  Index made = 0;
  std::visit(
      [&](const auto& law) {
        using Bond = typename std::decay_t<decltype(law)>::Type;
        const auto bonds = law.view();
        for (Index k = 0; k < c.n; ++k) {
          if (c.bond_state[k] == kBondIntact) continue;
          const Index a = c.i[k], b = c.j[k];
          Real dx, dy;
          pair_branch(p, a, b, dx, dy);
          const Real gap = det::hypot(dx, dy) - p.radius[a] - p.radius[b];
          if (gap > install_gap_of<Bond>(bonds.of(p, a, b), opt.max_gap)) continue;
          const std::int64_t lo = std::min(p.id[a], p.id[b]), hi = std::max(p.id[a], p.id[b]);
          if (opt.pairs && !wanted.erase({lo, hi})) continue;
          Bond::install(bonds.of(p, a, b), c, k, w.settings.seed, static_cast<std::uint64_t>(lo),
                        static_cast<std::uint64_t>(hi));
          ++made;
        }
      },
      w.bond_law);
  if (widened) {
    w.skin = run_skin;
    w.need_rebuild = true;
  }
  if (!wanted.empty()) {
    std::ostringstream os;
    os << "bond pair " << wanted.begin()->first << ", " << wanted.begin()->second << " (and "
       << wanted.size() - 1 << " more): the discs are more than max_gap = " << opt.max_gap
       << " m apart; raise the gap or remove the pair";
    throw Error(os.str());
  }
  w.intact_bonds = w.contacts.count_intact_bonds();
  return made;
}

}  // namespace bpm
