#include "bench_cases.hpp"

#include <chrono>
#include <cmath>
#include <string>

#include <algorithm>
#include <limits>

#include "kernels/rng.hpp"
#include "specimens/genesis.hpp"

namespace bpm::bench {

namespace {

// A real Table-1 specimen made by genesis (radii 1 to 1.56 Rmin, about 2.4 bonds a disc,
// in the store's cell order), between platens closing at 0.05 m/s: the lattice's step on
// the packing the lab tests run. Why: the lab tests' gather is 35% of their step against
// 22% on the lattice (perf, 54x108), which the lattice cases do not show.
//
// flatjoint: the same specimen with flat joints in place of parallel bonds (docs/physics.md
// "Flat joint"; two elements, lambda 1, Table 1's contact modulus and strength levels),
// so the two cases differ by the bonded law alone.
Material flat_joint_table1() {
  Material m = table1_concrete();
  m.bond_model = FlatJoint::kName;
  m.fj_elements = 2;
  m.fj_radius_multiplier = 1;
  m.fj_modulus = m.contact_modulus;
  m.fj_tensile_mean = m.pb_tensile_mean;
  m.fj_tensile_std = m.pb_tensile_std;
  m.fj_cohesion_mean = m.pb_shear_mean;
  m.fj_cohesion_std = m.pb_shear_std;
  return m;
}

BuiltCase specimen_case(const CaseSpec& spec, std::chrono::steady_clock::time_point t0) {
  Settings s;
  s.threads = spec.threads;
  BuiltCase out{Simulation(s)};
  Simulation& sim = out.sim;
  const Index mat = sim.add_material(spec.kind == "flatjoint" ? flat_joint_table1() : table1_concrete());
  GenesisSpec g;
  g.shape = Shape::rectangle(spec.width, spec.height);
  g.rmin = spec.rmin;
  build_specimen(sim, g, mat);
  const auto x = sim.column<Real>(Store::kParticles, "x"), y = sim.column<Real>(Store::kParticles, "y");
  const auto r = sim.column<Real>(Store::kParticles, "radius");
  double x_lo = std::numeric_limits<double>::max(), x_hi = -x_lo, y_lo = x_lo, y_hi = -x_lo;
  for (std::size_t k = 0; k < x.size(); ++k) {
    x_lo = std::min(x_lo, x[k] - r[k]);
    x_hi = std::max(x_hi, x[k] + r[k]);
    y_lo = std::min(y_lo, y[k] - r[k]);
    y_hi = std::max(y_hi, y[k] + r[k]);
  }
  const double span = x_hi - x_lo;
  out.walls_bottom =
      sim.add_wall({.name = "bottom", .x0 = x_lo - span, .y0 = y_lo, .x1 = x_hi + span, .y1 = y_lo, .vy = 0.05});
  out.walls_top = sim.add_wall({.name = "top", .x0 = x_hi + span, .y0 = y_hi, .x1 = x_lo - span, .y1 = y_hi, .vy = -0.05});
  sim.set_track_energy(spec.energy);
  sim.step(2000);
  out.setup_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace

BuiltCase build_case(const CaseSpec& spec) {
  const auto t0 = std::chrono::steady_clock::now();
  if (spec.kind == "specimen" || spec.kind == "flatjoint") return specimen_case(spec, t0);
  Settings s;
  s.threads = spec.threads;
  BuiltCase out{Simulation(s)};
  Simulation& sim = out.sim;
  Material m = table1_concrete();
  const Index mat = sim.add_material(m);
  // Triangular lattice of spacing a = 2 R_mean, R_mean of Table 1's radius range.
  const double rmean = spec.rmin * (1 + 1.56) / 2;
  const double a = 2 * rmean, row = a * std::sqrt(3.0) / 2;
  const bool periodic = spec.kind == "periodic";
  const bool irregular = spec.kind == "irregular";
  // A periodic cell tiles the lattice exactly: an even number of rows.
  const int nx = static_cast<int>(spec.width / a), ny = static_cast<int>(spec.height / row) / (periodic ? 2 : 1) *
                                                            (periodic ? 2 : 1);
  if (periodic) sim.set_periodic_cell(nx * a, ny * row);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double u = uniform01(hash_key(7, i, j, 3));
      // irregular: radii 0.85-1.01 of half the spacing, so that some neighbours are apart
      // and the contacts per disc vary as in a real packing (the gather's cost depends on it).
      const double r = irregular ? 0.5 * a * (0.85 + 0.16 * u) : 0.5 * a * (1.0 + 0.01 * u);
      sim.add_particle({.x = a * (i + 0.5 * (j % 2)) + rmean, .y = row * j + rmean, .radius = r, .material = mat});
    }
  if (periodic) {
    // Bonded, the cell shortened along y at the platens' rate (2 x 0.05 m/s over its
    // height), x servo-held at zero stress: the periodic biaxial test's step.
    sim.install_bonds({.max_gap = 0});
    CellAxisControl y, x;
    y.strain_rate = -0.1 / (ny * row);
    x.mode = CellControl::kStress;
    x.max_strain_rate = 10 * 0.1 / (ny * row);
    sim.set_cell_control(1, y);
    sim.set_cell_control(0, x);
    sim.set_track_energy(spec.energy);
    sim.step(2000);
    out.setup_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  }
  const double w = nx * a + a, h = (ny - 1) * row + 2 * rmean;
  const double lo = -0.5 * a;
  out.walls_bottom = sim.add_wall({.name = "bottom", .x0 = lo - w, .y0 = 0, .x1 = w * 2, .y1 = 0, .vy = 0.05});
  out.walls_top = sim.add_wall({.name = "top", .x0 = w * 2, .y0 = h, .x1 = lo - w, .y1 = h, .vy = -0.05});
  // Side walls keep the lattice from spreading: a dense, confined packing.
  sim.add_wall({.name = "right", .x0 = w, .y0 = -h, .x1 = w, .y1 = 2 * h});
  sim.add_wall({.name = "left", .x0 = lo + 0.5 * a - rmean, .y0 = 2 * h, .x1 = lo + 0.5 * a - rmean, .y1 = -h});
  if (spec.kind == "bonded" || irregular) sim.install_bonds({.max_gap = 0});
  sim.set_track_energy(spec.energy);
  sim.step(2000);  // settle the lattice overlaps before timing
  out.setup_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

double engine_bytes_per_particle(const Simulation& sim) {
  const Simulation::MemoryUse m = sim.memory_use();
  return static_cast<double>(m.particles + m.contacts) / std::max<Index>(sim.n_particles(), 1);
}

namespace {
std::size_t element_bytes(ColumnType t) {
  switch (t) {
    case ColumnType::kFloat32: case ColumnType::kInt32: return 4;
    case ColumnType::kFloat64: case ColumnType::kInt64: return 8;
    case ColumnType::kUInt8: return 1;
    case ColumnType::kString: return sizeof(std::string);
  }
  return 0;
}
}  // namespace

std::string memory_breakdown(const Simulation& sim) {
  const double n = std::max<Index>(sim.n_particles(), 1);
  std::string out = "| store | column | type bytes | rows per disc | bytes per disc |\n|---|---|---|---|---|\n";
  char buf[256];
  for (Store s : {Store::kParticles, Store::kContacts, Store::kWallContacts}) {
    double store_total = 0, rows = 0;
    for (const ColumnInfo& c : sim.columns(s)) {
      const ColumnData d = sim.column_data(s, c.name);
      rows = static_cast<double>(d.size);
      const double b = static_cast<double>(d.size * element_bytes(c.type)) / n;
      store_total += b;
      std::snprintf(buf, sizeof buf, "| %s | %s | %zu | %.3f | %.1f |\n", store_name(s), c.name.c_str(),
                    element_bytes(c.type), rows / n, b);
      out += buf;
    }
    std::snprintf(buf, sizeof buf, "| %s | **all columns** | | %.3f | **%.1f** |\n", store_name(s), rows / n, store_total);
    out += buf;
  }
  const Simulation::MemoryUse m = sim.memory_use();
  std::snprintf(buf, sizeof buf,
                "\nCapacities held (bytes per disc): particles %.1f, contacts (slots, indices, wall contacts) %.1f, "
                "walls %.1f, neighbour search (the next list, cells, scratch) %.1f; engine_bytes_per_particle "
                "(particles + contacts) %.1f.\n",
                m.particles / n, m.contacts / n, m.walls / n, m.search / n, engine_bytes_per_particle(sim));
  out += buf;
  return out;
}

}  // namespace bpm::bench
