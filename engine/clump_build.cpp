// A rigid clump from its member discs (docs/physics.md "Clumps"): the body's mass and
// inertia from the union of the discs (overlaps counted once), its members' shares.
#include "engine/clump_build.hpp"

#include <cmath>
#include <vector>

#include "engine/error.hpp"
#include "engine/facade_checks.hpp"

namespace bpm {
using facade::finite;
using facade::require_positive;

Index build_clump(World& world, const ClumpInit& c, const std::function<std::int64_t(const ParticleInit&)>& add_particle) {
  if (c.members.empty()) fail_value("clump members", 0, "are none", "give the discs of the clump (two or more)");
  if (!finite(c.vx) || !finite(c.vy) || !finite(c.omega))
    fail_value("clump velocity", c.vx, "is not finite", "give finite velocities in m/s and rad/s");
  if (world.settings.density_scaling)
    fail_value("density_scaling", "true", "does not apply to clumps", "turn density_scaling off for a run with clumps");
  const Index mat = c.members[0].material;
  if (mat < 0 || mat >= static_cast<Index>(world.materials.size()))
    fail_value("clump material", mat, "names no material", "add the material first; indices start at 0");
  for (const ParticleInit& p : c.members) {
    if (!finite(p.x) || !finite(p.y))
      fail_value("clump member position", p.x, "is not finite", "give finite coordinates in m");
    require_positive("clump member radius", p.radius, "give the radius in m, e.g. 0.0003");
    if (p.fixed) fail_value("clump member fixed", "true", "a clump moves as one free body", "leave fixed false");
  }
  // Mass and inertia of the union, overlaps counted once.
  const UnionProperties u = union_of_discs(c.members);
  const Material& m = world.materials[mat];
  const Real mass = m.density * world.settings.thickness * u.area;
  const Real inertia = m.density * world.settings.thickness * u.polar;
  ParticleStore& ps = world.particles;
  if (!ps.has_clumps()) ps.enable_clumps();
  const Index k = world.clumps.size();
  std::vector<std::int64_t> ids;
  std::vector<Real> dx, dy;
  const Real n = static_cast<Real>(c.members.size());
  for (const ParticleInit& p : c.members) {
    ParticleInit q = p;
    q.material = mat;
    const Real rx = p.x - u.cx, ry = p.y - u.cy;
    q.vx = c.vx - c.omega * ry;
    q.vy = c.vy + c.omega * rx;
    q.omega = c.omega;
    const std::int64_t id = add_particle(q);
    const ParticleView& pv = ps.view();
    const Index i = ps.index_of(id);
    pv.flags[i] |= kFlagClump;
    pv.clump[i] = k + 1;
    // Each member carries an equal share of the body's mass and inertia, so that its disc
    // columns hold sensible values (the first-collision step of a run where nothing
    // touches reads them); the body's motion, step and energy use the clump's own.
    pv.inv_mass[i] = n / mass;
    pv.inv_inertia[i] = n / inertia;
    ids.push_back(id);
    dx.push_back(rx);
    dy.push_back(ry);
  }
  world.clumps.add(u.cx, u.cy, c.vx, c.vy, c.omega, mass, inertia, ids, dx, dy);
  return k;
}

}  // namespace bpm
