// The periodic cell (docs/physics.md "Periodic cell"): a bonded hexagonal lattice
// against the analytic plane constants, the Love-Weber stress against the servo's
// target, contacts and bonds across the boundary, determinism and restart.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <vector>

#include "engine/io/checkpoint.hpp"
#include "engine/simulation.hpp"
#include "specimens/genesis.hpp"
#include "specimens/periodic_biaxial.hpp"

namespace fs = std::filesystem;
using namespace bpm;

namespace {

constexpr Real kR = 1e-3;

// Equal discs of radius kR on a hexagonal lattice that tiles the cell: nx per row, ny
// rows (even), every neighbour at exactly 2R; each touching pair bonded, contacts off
// (contact_model "none") so that the bonds alone carry the load.
struct Lattice {
  Simulation sim;
  Index nx = 0, ny = 0;
};

Material lattice_material(Real kr, const char* contact_model = "none") {
  Material m;
  m.name = "lattice";
  m.contact_model = contact_model;
  m.friction = 0;
  m.density = 2500;
  m.pb_radius_multiplier = 1.0;
  m.pb_modulus = 1e9;
  m.pb_kn_over_ks = kr;
  m.pb_tensile_mean = m.pb_shear_mean = 1e12;  // never breaks
  m.pb_tensile_std = m.pb_shear_std = 0;
  return m;
}

// spacing: the lattice's neighbour distance over 2R (above 1: gaps the bonds span).
Lattice hex_lattice(Index nx, Index ny, const Material& m, int threads = 1, Real jitter = 0, Real spacing = 1) {
  Settings s;
  s.threads = threads;
  s.damping = 0.7;
  Lattice L{Simulation(s), nx, ny};
  const Index mat = L.sim.add_material(m);
  const Real a = 2 * kR * spacing, h = a * std::sqrt(Real(3)) / 2;
  L.sim.set_periodic_cell(nx * a, ny * h);
  for (Index j = 0; j < ny; ++j)
    for (Index i = 0; i < nx; ++i) {
      ParticleInit p;
      // A small deterministic perturbation when asked (a disordered specimen).
      const Real ex = jitter * std::sin(Real(12.9898) * (i + 1) + Real(78.233) * (j + 1));
      const Real ey = jitter * std::cos(Real(39.425) * (i + 1) + Real(11.135) * (j + 1));
      p.x = (i + Real(0.25) + Real(0.5) * (j % 2)) * a + ex;
      p.y = (j + Real(0.5)) * h + ey;
      p.radius = kR;
      p.material = mat;
      L.sim.add_particle(p);
    }
  BondInstallOptions bo;
  bo.max_gap = 1e-6 * kR + 4 * jitter + (a - 2 * kR);
  const Index bonds = L.sim.install_bonds(bo);
  // Every disc has six neighbours, each pair counted once: 3 bonds per disc.
  if (jitter == 0) REQUIRE(bonds == 3 * nx * ny);
  return L;
}

CellAxisControl strain_rate(Real rate) {
  CellAxisControl c;
  c.mode = CellControl::kStrainRate;
  c.strain_rate = rate;
  return c;
}

CellAxisControl stress_target(Real stress, Real max_rate) {
  CellAxisControl c;
  c.mode = CellControl::kStress;
  c.stress = stress;
  c.max_strain_rate = max_rate;
  return c;
}

}  // namespace

TEST_CASE("A bonded hexagonal lattice in the periodic cell has the analytic plane E and nu", "[periodic]") {
  for (const Real kr : {Real(3), Real(1.5)}) {
    const Material m = lattice_material(kr);
    Lattice L = hex_lattice(16, 16, m);
    Simulation& sim = L.sim;
    // Uniaxial stress along y: y strained at a quasi-static rate, x held at zero stress.
    const Real rate = 2e-3;
    sim.set_cell_control(1, strain_rate(-rate));
    sim.set_cell_control(0, stress_target(0, 10 * rate));
    const PeriodicCellState c0 = sim.periodic_cell();
    struct Point {
      Real ex, ey, syy, sxx;
    };
    auto state = [&] {
      const PeriodicCellState c = sim.periodic_cell();
      return Point{c.lx / c0.lx - 1, c.ly / c0.ly - 1, c.stress_yy, c.stress_xx};
    };
    const Real dt = sim.timestep();
    // Strain steps of 2.5e-5: the secant between the second and the fourth removes the
    // start-up transient.
    const auto steps = static_cast<std::int64_t>(2.5e-5 / (rate * dt));
    sim.step(2 * steps);
    const Point p1 = state();
    sim.step(2 * steps);
    const Point p2 = state();
    const Real e_measured = (p2.syy - p1.syy) / -(p2.ey - p1.ey);
    const Real nu_measured = -(p2.ex - p1.ex) / (p2.ey - p1.ey);
    const Real ebar = m.pb_modulus, lambda = m.pb_radius_multiplier;
    const Real e_analytic = 2 * std::sqrt(Real(3)) * ebar * lambda * (1 + 1 / kr) / (3 + 1 / kr);
    const Real nu_analytic = (1 - 1 / kr) / (3 + 1 / kr);
    INFO("kr " << kr << ": E " << e_measured << " Pa against " << e_analytic << ", nu " << nu_measured
               << " against " << nu_analytic << "; sigma_xx " << p2.sxx << " Pa at sigma_yy " << p2.syy);
    CHECK(std::abs(e_measured / e_analytic - 1) < 0.005);
    CHECK(std::abs(nu_measured - nu_analytic) < 0.005 * nu_analytic);
    // The stress-controlled axis holds its target (0) to a small share of the load.
    CHECK(std::abs(p2.sxx) < 2e-3 * p2.syy);
    CHECK(p2.syy > 0);  // compression positive
  }
}

TEST_CASE("The Love-Weber stress settles on the stress the cell servo applies", "[periodic]") {
  Lattice L = hex_lattice(12, 12, lattice_material(3), 1, 0.02 * kR);
  Simulation& sim = L.sim;
  const Real target_x = 2e6, target_y = 5e6;
  sim.set_cell_control(0, stress_target(target_x, 1.0));
  sim.set_cell_control(1, stress_target(target_y, 1.0));
  sim.step(30000);
  const PeriodicCellState c = sim.periodic_cell();
  INFO("sigma_xx " << c.stress_xx << " Pa, sigma_yy " << c.stress_yy << " Pa");
  CHECK(std::abs(c.stress_xx / target_x - 1) < 1e-3);
  CHECK(std::abs(c.stress_yy / target_y - 1) < 1e-3);
  // The cell shrank to carry it: compression along both axes.
  CHECK(c.lx < 12 * 2 * kR);
  CHECK(c.ly < 12 * std::sqrt(Real(3)) * kR);
}

namespace {

// Two bonded, touching discs moving together, pressed and sheared against each other,
// their centre at (cx, cy) in a cell of 12R x 12R.
Simulation moving_pair(Real cx, Real cy, Real cell_rate) {
  Settings s;
  s.threads = 1;
  s.damping = 0;
  s.fixed_timestep = 2e-7;
  Simulation sim(s);
  Material m = lattice_material(3, "linear");
  m.friction = 0.5;
  const Index mat = sim.add_material(m);
  sim.set_periodic_cell(12 * kR, 12 * kR);
  sim.set_cell_control(0, strain_rate(cell_rate));
  sim.set_cell_control(1, strain_rate(-cell_rate));
  const Real d = 2 * kR * 0.999;  // slightly overlapping: contact and bond both act
  for (int k = 0; k < 2; ++k) {
    ParticleInit p;
    p.x = cx + (k == 0 ? -0.5 : 0.5) * d * 0.8;
    p.y = cy + (k == 0 ? -0.5 : 0.5) * d * 0.6;
    p.radius = kR;
    p.material = mat;
    p.vx = k == 0 ? 30 : 29;  // the pair crosses the x boundary while pressing and sliding
    p.vy = k == 0 ? 20 : 20.5;
    p.omega = k == 0 ? 1000 : -500;
    sim.add_particle(p);
  }
  REQUIRE(sim.install_bonds({}) == 1);
  return sim;
}

}  // namespace

TEST_CASE("A pair crossing the periodic boundary keeps its contact and bond, forces continuous", "[periodic]") {
  for (const Real rate : {Real(0), Real(20)}) {
    // The same pair in the cell's middle and astride its corner, where both its discs
    // leave through the right and the top sides and come back through the others.
    Simulation inside = moving_pair(3 * kR, 3 * kR, rate);
    Simulation across = moving_pair(12 * kR - 0.3 * kR, 12 * kR - 0.2 * kR, rate);
    // In the moving frame of the cell's deformation the two differ only by a shift, so
    // the forces must agree to rounding while the pair crosses (it moves 4 mm, the
    // cell is 12 mm: both of its discs wrap).
    Real worst = 0, scale = 0;
    bool wrapped = false;
    for (int k = 0; k < 700; ++k) {
      inside.step(1);
      across.step(1);
      const DiscState a = inside.disc(1), b = across.disc(1);
      worst = std::max({worst, std::abs(a.fx - b.fx), std::abs(a.fy - b.fy)});
      scale = std::max({scale, std::abs(a.fx), std::abs(a.fy)});
      wrapped = wrapped || across.disc(0).x < 6 * kR;
    }
    INFO("rate " << rate << ": largest force difference " << worst << " N of forces up to " << scale << " N");
    CHECK(wrapped);
    CHECK(scale > 1);
    // Rounding only: the force slots are single precision, so each step rounds a force
    // to 6e-8 of itself and the discs carry that forward (with the cell at rest the two
    // runs agree bit for bit; a missed image would be off by the whole force).
    CHECK(worst < 1e-5 * scale);
    CHECK(inside.intact_bonds() == 1);
    CHECK(across.intact_bonds() == 1);
  }
}

namespace {

// A disordered bonded lattice compressed along y past its peak, x at zero stress.
Simulation breaking_lattice(int threads) {
  Material m = lattice_material(3, "linear");
  m.friction = 0.5;
  m.pb_tensile_mean = 1.5e6;
  m.pb_tensile_std = 0.5e6;
  m.pb_shear_mean = 4e6;
  m.pb_shear_std = 1e6;
  // Gaps of 0.1 R between neighbours (bonded across), so the contacts start open.
  Lattice L = hex_lattice(14, 14, m, threads, 0.02 * kR, 1.05);
  L.sim.set_cell_control(1, strain_rate(-4.0));
  L.sim.set_cell_control(0, stress_target(0, 20.0));
  L.sim.set_track_energy(true);
  L.sim.reset_energy();
  return std::move(L.sim);
}

bool same_state(const Simulation& a, const Simulation& b) {
  const Snapshot sa = a.snapshot(), sb = b.snapshot();
  if (sa.x.size() != sb.x.size()) return false;
  const auto same = [](const std::vector<Real>& u, const std::vector<Real>& v) {
    return std::memcmp(u.data(), v.data(), u.size() * sizeof(Real)) == 0;
  };
  const PeriodicCellState ca = a.periodic_cell(), cb = b.periodic_cell();
  return sa.id == sb.id && same(sa.x, sb.x) && same(sa.y, sb.y) && same(sa.vx, sb.vx) && same(sa.omega, sb.omega) &&
         same(sa.fx, sb.fx) && ca.lx == cb.lx && ca.ly == cb.ly && ca.stress_yy == cb.stress_yy &&
         a.cracks().size() == b.cracks().size();
}

}  // namespace

TEST_CASE("A periodic run is bit-identical on 1 and 2 threads and across a restart", "[periodic]") {
  const std::int64_t n = 6000;
  Simulation one = breaking_lattice(1);
  Simulation two = breaking_lattice(2);
  one.step(n);
  two.step(n);
  const std::size_t cracks_half = one.cracks().size();
  const fs::path dir = fs::temp_directory_path() / "bpm2d_test_periodic";
  fs::create_directories(dir);
  save_checkpoint(one, (dir / "state.h5").string());
  Simulation resumed = load_checkpoint((dir / "state.h5").string());
  one.step(n);
  two.step(n);
  resumed.step(n);
  INFO("cracks " << cracks_half << " at N, " << one.cracks().size() << " at 2N");
  CHECK(one.cracks().size() > cracks_half);  // bonds broke in the second half
  CHECK(cracks_half > 0);
  CHECK(same_state(one, two));
  CHECK(same_state(one, resumed));
  CHECK(resumed.periodic_cell().x.mode == CellControl::kStress);
  // The energy balance closes with the cell's work counted.
  const EnergyTally e = one.energy();
  INFO("closure " << e.closure() << ", boundary work " << e.boundary_work << " J");
  CHECK(e.boundary_work > 0);
  CHECK(e.closure() < 2e-3);
  fs::remove_all(dir);
}

TEST_CASE("A periodic cell refuses walls, clumps and a cell too small for its discs", "[periodic][errors]") {
  {
    Lattice L = hex_lattice(6, 6, lattice_material(3));
    WallInit w;
    w.x0 = 0;
    w.y0 = 0;
    w.x1 = 1e-3;
    w.y1 = 0;
    L.sim.add_wall(w);
    CHECK_THROWS_WITH(L.sim.step(1), Catch::Contains("walls") && Catch::Contains("remove"));
  }
  {
    Lattice L = hex_lattice(6, 6, lattice_material(3));
    L.sim.set_periodic_cell(4 * kR, 4 * kR);
    CHECK_THROWS_WITH(L.sim.step(1), Catch::Contains("lx") && Catch::Contains("three neighbour cells"));
  }
  Simulation sim;
  CHECK_THROWS_WITH(sim.set_cell_control(0, strain_rate(1)), Catch::Contains("set_periodic_cell"));
  CHECK_THROWS_WITH(sim.set_periodic_cell(-1, 1), Catch::Contains("lx"));
  sim.set_periodic_cell(1, 1);
  CHECK_THROWS_WITH(sim.set_cell_control(1, stress_target(1e6, 0)), Catch::Contains("max_strain_rate"));
  CHECK_THROWS_WITH(sim.set_cell_control(2, strain_rate(1)), Catch::Contains("axis"));
}

namespace {

Simulation periodic_specimen(GenesisReport& report, double size = 0.008) {
  Settings s;
  s.threads = 1;
  Simulation sim(s);
  const Index mat = sim.add_material(table1_concrete());
  GenesisSpec g;
  g.shape = Shape::rectangle(size, size);
  g.periodic = true;
  report = build_specimen(sim, g, mat);
  return sim;
}

}  // namespace

TEST_CASE("Periodic genesis builds a bonded cell with its stress released", "[periodic][genesis]") {
  GenesisReport r;
  Simulation sim = periodic_specimen(r);
  const PeriodicCellState c = sim.periodic_cell();
  INFO("discs " << r.particles << " of " << r.expected_count << ", porosity " << r.porosity << ", coordination "
                << r.coordination << ", bonds " << r.bonds << ", floaters " << r.floaters_left << ", cell "
                << c.lx << " x " << c.ly << ", stress " << c.stress_xx << ", " << c.stress_yy);
  CHECK(r.particles == r.expected_count);  // nothing carved, nothing lost
  // Floaters are counted after the servo has brought the stress back to sigma_0 for the
  // bonds (docs/physics.md "Specimen genesis" step 3): what is left are the rattlers of
  // a jammed packing, a few percent.
  CHECK(r.floaters_left <= 0.06 * r.particles);
  CHECK(r.coordination > 3.5);
  CHECK(r.bonds > r.particles);
  CHECK(r.porosity > 0.1);
  CHECK(r.porosity < 0.2);
  // Step 2 reached the isotropic stress; step 4 released it (within the tolerance band).
  CHECK(std::abs(r.isotropic_stress / 0.1e6 - 1) < 0.05);
  CHECK(std::abs(c.stress_xx) < 0.05 * 0.1e6);
  CHECK(std::abs(c.stress_yy) < 0.05 * 0.1e6);
  // No disc overlaps another (minimum image) by more than a tenth of the smallest radius.
  const Snapshot snap = sim.snapshot();
  double worst = 0;
  for (std::size_t a = 0; a < snap.x.size(); ++a)
    for (std::size_t b = a + 1; b < snap.x.size(); ++b) {
      double dx = snap.x[b] - snap.x[a], dy = snap.y[b] - snap.y[a];
      dx -= c.lx * std::floor(dx / c.lx + 0.5);
      dy -= c.ly * std::floor(dy / c.ly + 0.5);
      worst = std::max(worst, snap.radius[a] + snap.radius[b] - std::hypot(dx, dy));
    }
  CHECK(worst < 0.1 * 0.27e-3);
}

TEST_CASE("The periodic biaxial test holds the confining stress and measures from the cell", "[periodic][biaxial]") {
  GenesisReport r;
  Simulation sim = periodic_specimen(r);
  BiaxialTestSpec spec;
  spec.confining_stress = 2e6;
  const LabResult res = run_periodic_biaxial(sim, spec);
  INFO("peak q " << res.value("peak_deviatoric_stress_pa") << ", sigma_3 mean " << res.value("confining_stress_mean_pa")
                 << ", E " << res.value("youngs_modulus_pa") << ", nu " << res.value("poisson_ratio"));
  CHECK(res.completed);
  CHECK(res.value("periodic") == 1);
  // The servo holds sigma_3: its median sample within 1%. Bond-break bursts in a cell of
  // 159 discs kick it for a sample or two after the peak, so the mean over the whole test
  // is held to 2%.
  std::vector<double> s3 = res.history.column("confining_stress");
  std::nth_element(s3.begin(), s3.begin() + s3.size() / 2, s3.end());
  CHECK(std::abs(s3[s3.size() / 2] / 2e6 - 1) < 0.01);
  CHECK(std::abs(res.value("confining_stress_mean_pa") / 2e6 - 1) < 0.02);
  // Table 1's material: a strong, stiff concrete (the walled 25 x 50 mm UCS: 107 MPa, 7.9 GPa).
  CHECK(res.value("peak_deviatoric_stress_pa") > 50e6);
  CHECK(res.value("youngs_modulus_pa") > 4e9);
  CHECK(res.value("youngs_modulus_pa") < 16e9);
  CHECK(res.value("poisson_ratio") > 0);
  CHECK(res.value("poisson_ratio") < 1);
  // The strains are the cell's: the volumetric strain is their product's.
  const History& h = res.history;
  const std::size_t last = h.rows() - 1;
  const double ea = h.column("axial_strain")[last], el = h.column("lateral_strain")[last];
  CHECK(std::abs(h.column("volumetric_strain")[last] - ((1 + el) * (1 - ea) - 1)) < 1e-12);
}
