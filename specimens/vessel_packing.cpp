#include "vessel_packing.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "engine/error.hpp"
#include "engine/stop_request.hpp"
#include "kernels/periodic_box.hpp"
#include "kernels/rng.hpp"
#include "kernels/segment_wall.hpp"
#include "kernels/det_math.hpp"

namespace bpm {

Real mean_square_radius(Real rmin, Real rmax) {
  if (rmax <= rmin) return rmin * rmin;
  return (rmax * rmax * rmax - rmin * rmin * rmin) / (3 * (rmax - rmin));
}

Index disc_count_for(Real area, Real porosity, Real rmin, Real rmax) {
  return static_cast<Index>(std::lround(area * (1 - porosity) /
                                        (std::numbers::pi_v<Real> * mean_square_radius(rmin, rmax))));
}

Vessel add_vessel(Simulation& sim, Real x0, Real y0, Real w, Real h) {
  Vessel v;
  const Real x1 = x0 + w, y1 = y0 + h;
  v.bottom = sim.add_wall({.name = "bottom", .x0 = x0, .y0 = y0, .x1 = x1, .y1 = y0});
  v.right = sim.add_wall({.name = "right", .x0 = x1, .y0 = y0, .x1 = x1, .y1 = y1});
  v.top = sim.add_wall({.name = "top", .x0 = x1, .y0 = y1, .x1 = x0, .y1 = y1});
  v.left = sim.add_wall({.name = "left", .x0 = x0, .y0 = y1, .x1 = x0, .y1 = y0});
  return v;
}

namespace {

void validate(const VesselSpec& s) {
  if (!(s.width > 0)) fail_value("vessel width", s.width, "must be positive", "give metres");
  if (!(s.height > 0)) fail_value("vessel height", s.height, "must be positive", "give metres");
  if (!(s.rmin > 0)) fail_value("rmin", s.rmin, "must be positive", "give metres, e.g. 0.27e-3");
  if (!(s.size_ratio >= 1))
    fail_value("size_ratio", s.size_ratio, "must be at least 1", "use e.g. 1.56");
  if (!(s.porosity > 0 && s.porosity < 1))
    fail_value("porosity", s.porosity, "must be in (0, 1)", "use e.g. 0.05");
  if (!(s.placement_scale > 0 && s.placement_scale <= 1))
    fail_value("placement_scale", s.placement_scale, "must be in (0, 1]", "use 0.6");
  const Real rmax = s.rmin * s.size_ratio;
  if (2 * rmax > std::min(s.width, s.height))
    fail_value("rmin", s.rmin, "gives discs wider than the vessel",
               "use a smaller rmin or a larger specimen");
}

}  // namespace

namespace {

// The radii, uniform in [Rmin, Rmax] from the counter-based generator (the same specimen
// for a seed, anywhere), largest first so that the placement converges.
std::vector<Real> draw_radii(const VesselSpec& s) {
  const Real rmax = s.rmin * s.size_ratio;
  const Index n = std::max<Index>(1, disc_count_for(s.width * s.height, s.porosity, s.rmin, rmax));
  std::vector<Real> radius(n);
  for (Index k = 0; k < n; ++k)
    radius[k] = s.rmin + (rmax - s.rmin) * uniform01(hash_key(s.seed, k, 0, 11));
  std::sort(radius.begin(), radius.end(), std::greater<>());
  return radius;
}

// Random sequential placement at the reduced radius, rejected on overlap, using a hash
// grid of cell >= the largest placed diameter. Inside a vessel each disc lies within
// the box; in a periodic cell anywhere in it, overlaps checked across its sides (the
// grid wraps; under three cells across, every placed disc is checked).
void place_discs(const VesselSpec& s, const std::vector<Real>& radius, bool periodic, std::vector<Real>& px,
                 std::vector<Real>& py) {
  const Index n = static_cast<Index>(radius.size());
  const Real scale = s.placement_scale;
  const Real cell = 2 * s.rmin * s.size_ratio * scale;
  Index gx = std::max<Index>(1, static_cast<Index>(s.width / cell));
  Index gy = std::max<Index>(1, static_cast<Index>(s.height / cell));
  if (periodic && (gx < 3 || gy < 3)) gx = gy = 1;
  const bool wrap = periodic && gx > 1;
  const PeriodicBox box = periodic ? PeriodicBox{s.width, s.height, 1 / s.width, 1 / s.height, 0, 0} : PeriodicBox{};
  std::vector<std::vector<Index>> grid(static_cast<std::size_t>(gx) * gy);
  px.assign(n, 0);
  py.assign(n, 0);
  std::uint64_t draw = 0;
  for (Index k = 0; k < n; ++k) {
    if ((k & 4095) == 0) poll_stop("the placement of the discs");  // a stop request (engine/stop_request.hpp)
    const Real r = radius[k] * scale;
    const Real margin = periodic ? 0 : r;
    bool placed = false;
    for (int attempt = 0; attempt < 20000 && !placed; ++attempt, ++draw) {
      const Real x = s.x0 + margin + (s.width - 2 * margin) * uniform01(hash_key(s.seed, draw, 1, 12));
      const Real y = s.y0 + margin + (s.height - 2 * margin) * uniform01(hash_key(s.seed, draw, 2, 12));
      const Index cx = std::clamp<Index>(static_cast<Index>((x - s.x0) / s.width * gx), 0, gx - 1);
      const Index cy = std::clamp<Index>(static_cast<Index>((y - s.y0) / s.height * gy), 0, gy - 1);
      bool free = true;
      const Index y_lo = wrap ? cy - 1 : std::max<Index>(cy - 1, 0), y_hi = wrap ? cy + 1 : std::min<Index>(cy + 1, gy - 1);
      const Index x_lo = wrap ? cx - 1 : std::max<Index>(cx - 1, 0), x_hi = wrap ? cx + 1 : std::min<Index>(cx + 1, gx - 1);
      for (Index yy = y_lo; yy <= y_hi && free; ++yy)
        for (Index xx = x_lo; xx <= x_hi && free; ++xx)
          for (Index o : grid[((yy + gy) % gy) * gx + (xx + gx) % gx]) {
            const Real rr = r + radius[o] * scale;
            Real dx = px[o] - x, dy = py[o] - y;
            min_image(box, dx, dy);
            if (dx * dx + dy * dy < rr * rr) {
              free = false;
              break;
            }
          }
      if (!free) continue;
      px[k] = x;
      py[k] = y;
      grid[cy * gx + cx].push_back(k);
      placed = true;
    }
    if (!placed)
      fail_value("placement_scale", scale, "leaves no room to place the discs",
                 "lower placement_scale or raise porosity");
  }
}

// Expands the placed discs to full size in stages, so overlaps grow gently and no disc
// is pushed through a wall, then cycles to equilibrium. A stage may grow the largest disc
// by at most 0.1 Rmin: at wide size ratios a bigger jump buries the small discs past what
// one step can resolve (the stability stress test found this at ratio 10). At the
// study's 1.56 that is 8 stages.
void expand_to_full_size(Simulation& sim, const VesselSpec& s) {
  const Real scale = s.placement_scale;
  const double growth = 1 - det::exp(det::log(scale) / std::max(1, s.expansion_stages));
  const int stages = std::max(
      s.expansion_stages,
      growth * s.size_ratio <= 0.1 ? 0
                                   : static_cast<int>(std::ceil(det::log(1 / scale) /
                                                                -det::log(1 - 0.1 / s.size_ratio))));
  const Real stage = det::pow(Real(1) / scale, Real(1) / stages);
  for (int k = 0; k < stages; ++k) {
    sim.scale_radii(stage);
    sim.step(s.steps_per_stage);
  }
  sim.step_until([&](Simulation& m) { return m.unbalanced_force_ratio() < s.ufr_tolerance; },
                  s.max_equilibrium_steps, 100);
}

void add_discs(Simulation& sim, const VesselSpec& s, const std::vector<Real>& radius, const std::vector<Real>& px,
               const std::vector<Real>& py) {
  sim.set_friction(s.material, 0);
  for (std::size_t k = 0; k < radius.size(); ++k) {
    if ((k & 4095) == 0) poll_stop("the placement of the discs");
    sim.add_particle({.x = px[k], .y = py[k], .radius = radius[k] * s.placement_scale, .material = s.material});
  }
}

}  // namespace

Vessel pack_vessel(Simulation& sim, const VesselSpec& s) {
  validate(s);
  const std::vector<Real> radius = draw_radii(s);
  std::vector<Real> px, py;
  place_discs(s, radius, false, px, py);
  add_discs(sim, s, radius, px, py);
  const Vessel v = add_vessel(sim, s.x0, s.y0, s.width, s.height);
  expand_to_full_size(sim, s);
  return v;
}

void pack_periodic_cell(Simulation& sim, const VesselSpec& s) {
  validate(s);
  if (s.x0 != 0 || s.y0 != 0)
    fail_value("periodic cell corner", std::to_string(s.x0) + ", " + std::to_string(s.y0), "is not the origin",
               "a periodic cell spans [0, width) x [0, height): give x0 = y0 = 0");
  const std::vector<Real> radius = draw_radii(s);
  std::vector<Real> px, py;
  place_discs(s, radius, true, px, py);
  sim.set_periodic_cell(s.width, s.height);  // at rest while the discs grow, like a vessel
  add_discs(sim, s, radius, px, py);
  expand_to_full_size(sim, s);
}

Real mean_wall_stress(const Simulation& sim, const Vessel& v) {
  Real sum = 0;
  for (Index k : {v.bottom, v.right, v.top, v.left}) {
    const WallState s = sim.wall(k);
    Real nx, ny;
    wall_inward_normal(s.init.x0, s.init.y0, s.init.x1, s.init.y1, nx, ny);
    const Real fn = -(s.fx * nx + s.fy * ny);
    const Real length = det::hypot(s.init.x1 - s.init.x0, s.init.y1 - s.init.y0);
    sum += fn / (length * sim.settings().thickness);
  }
  return sum / 4;
}

Real install_isotropic_stress(Simulation& sim, const Vessel& v, const IsotropicSpec& spec) {
  if (!(spec.target > 0))
    fail_value("isotropic stress target", spec.target, "must be positive", "give Pa, e.g. 0.1e6");
  auto relax = [&] {
    sim.step_until([&](Simulation& m) { return m.unbalanced_force_ratio() < spec.ufr_tolerance; },
                    spec.max_steps_per_iteration, 100);
    return mean_wall_stress(sim, v);
  };
  // Wall stress is close to linear in the radius strain while contacts persist, so a
  // secant search converges in a few tries; the first slope guess is the contact
  // modulus, and each step is capped at 2% strain. Once one try has fallen on each side
  // of the target, the tries stay inside that bracket (bisecting when the secant points
  // out of it): near jamming the stress drops to zero over a strain of 1e-3, and a
  // secant through a zero-stress try had sent the search back and forth between 0 and
  // 150 MPa until it gave up (seed 4, Rmin 1.87 mm, 54x108 mm; a 6x12 mm specimen).
  Real sigma = relax();
  Real slope = sim.materials().at(0).contact_modulus;
  Real log_scale = 0;  // log of the radius scale applied so far
  Real below = 0, above = 0;  // the bracket, as log scales
  bool has_below = false, has_above = false;
  for (int it = 0; it < spec.max_iterations; ++it) {
    if (std::abs(sigma - spec.target) <= spec.tolerance * spec.target) break;
    if (sigma < spec.target) {
      below = log_scale;
      has_below = true;
    } else {
      above = log_scale;
      has_above = true;
    }
    Real strain = std::clamp((spec.target - sigma) / slope, Real(-0.02), Real(0.02));
    if (has_below && has_above) {
      const Real next_log = log_scale + det::log1p(strain);
      if (!(next_log > std::min(below, above) && next_log < std::max(below, above)))
        strain = det::expm1(Real(0.5) * (below + above) - log_scale);
    }
    sim.scale_radii(1 + strain);
    log_scale += det::log1p(strain);
    const Real next = relax();
    const Real secant = (next - sigma) / strain;
    const Real band = spec.tolerance * spec.target;
    if (strain * (next - sigma) < 0 && std::abs(next - sigma) > band) {
      // The stress moved against the radii (it fell as they grew, or rose as they shrank)
      // by more than the tolerance: the packing rearranged during the relaxation (force
      // chains buckled near jamming), so the stress at a given scale is no longer what the
      // bracket's ends measured, and bisecting on them would sit on zero stress. The
      // search starts again from the rearranged packing, with the first guess of the slope.
      has_below = has_above = false;
      slope = sim.materials().at(0).contact_modulus;
    } else if (secant > 0 && std::isfinite(secant)) {
      slope = secant;
    } else if (next < spec.target && strain > 0 && !(has_below && has_above)) {
      // Grown and still unjammed (no stress gained): twice the step next time, so a
      // loose packing reaches contact in a few tries, not a try per 1e-5 of strain.
      slope *= Real(0.5);
    }
    sigma = next;
  }
  return sigma;
}

}  // namespace bpm
