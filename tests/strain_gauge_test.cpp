// Strain gauges and what is read off the curves (docs/physics.md "Strain gauges",
// "Moduli and crack thresholds"): the affine fit against prescribed fields, the gauge on
// moving discs (a periodic cell's wrap included), the tangent moduli and crack thresholds
// against curves whose answers are known, and a bonded hexagonal lattice's E and nu
// through the UCS's own gauges against the lattice's closed form.
#include <catch2/catch.hpp>
#include <cmath>

#include "specimens/curve_analysis.hpp"
#include "specimens/lab_tests.hpp"
#include "specimens/strain_gauge.hpp"

using namespace bpm;

TEST_CASE("The gauge's affine fit recovers a prescribed affine field exactly", "[gauge]") {
  // Scattered points (a fixed pseudo-random sequence), u = u0 + G X.
  std::vector<double> x0, y0, ux, uy;
  const double g[2][2] = {{1.3e-3, -4.0e-4}, {2.2e-4, -2.7e-3}}, u0[2] = {5e-6, -3e-6};
  std::uint64_t r = 12345;
  auto next = [&] {
    r = r * 6364136223846793005ull + 1442695040888963407ull;
    return double(r >> 11) / double(1ull << 53);
  };
  for (int k = 0; k < 200; ++k) {
    const double X = 0.02 * next() + 0.01, Y = 0.05 * next() - 0.02;
    x0.push_back(X), y0.push_back(Y);
    ux.push_back(u0[0] + g[0][0] * X + g[0][1] * Y);
    uy.push_back(u0[1] + g[1][0] * X + g[1][1] * Y);
  }
  const AffineStrain e = fit_affine_strain(x0, y0, ux, uy);
  REQUIRE(e.ok);
  CHECK(e.points == 200);
  CHECK(e.exx == Approx(g[0][0]).epsilon(1e-10));
  CHECK(e.eyy == Approx(g[1][1]).epsilon(1e-10));
  CHECK(e.exy == Approx(0.5 * (g[0][1] + g[1][0])).epsilon(1e-6));
  // Points left out by `use` are not fitted: a wild one changes nothing when excluded.
  ux[7] += 1e-3;
  std::vector<std::uint8_t> use(200, 1);
  use[7] = 0;
  const AffineStrain f = fit_affine_strain(x0, y0, ux, uy, use);
  CHECK(f.points == 199);
  CHECK(f.exx == Approx(g[0][0]).epsilon(1e-10));
  CHECK(fit_affine_strain(x0, y0, ux, uy).exx != Approx(g[0][0]).epsilon(1e-6));
}

TEST_CASE("The affine fit refuses what fixes no gradient", "[gauge]") {
  const std::vector<double> line_x = {0, 1, 2, 3}, line_y = {0, 1, 2, 3}, u = {0, 1, 2, 3};
  CHECK_FALSE(fit_affine_strain(line_x, line_y, u, u).ok);
  const std::vector<double> two = {0, 1};
  CHECK_FALSE(fit_affine_strain(two, two, two, two).ok);
}

namespace {

// Free discs far apart (no contacts), each moving at v = G (X - centre) + v0, undamped:
// leapfrog moves them exactly affinely.
Simulation moving_discs(bool periodic, double lx, double ly, const double g[2][2], const double v0[2]) {
  Settings s;
  s.threads = 1;
  s.damping = 0;
  Simulation sim(s);
  Material m = table1_concrete();
  const Index mat = sim.add_material(m);
  if (periodic) sim.set_periodic_cell(lx, ly);
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 8; ++i) {
      ParticleInit p;
      p.x = (i + 0.5) * lx / 8, p.y = (j + 0.5) * ly / 8;
      p.radius = 1e-4;
      p.material = mat;
      p.vx = g[0][0] * (p.x - lx / 2) + g[0][1] * (p.y - ly / 2) + v0[0];
      p.vy = g[1][0] * (p.x - lx / 2) + g[1][1] * (p.y - ly / 2) + v0[1];
      sim.add_particle(p);
    }
  return sim;
}

}  // namespace

TEST_CASE("A strain gauge reads the interior's deformation, in a walled specimen and a periodic cell", "[gauge]") {
  const double lx = 0.02, ly = 0.04;
  SECTION("affine motion: the gauge reads G t") {
    const double g[2][2] = {{2.0, 0.5}, {-0.3, -4.0}}, v0[2] = {0.01, 0};  // 1/s, m/s
    Simulation sim = moving_discs(false, lx, ly, g, v0);
    StrainGauge gauge;
    gauge.start(sim, Extent{0, lx, 0, ly}, GaugeRegion{0.25, 0.75, 0.25, 0.75});
    CHECK(gauge.discs() == 16);  // the middle half of 8 x 8 on each axis
    sim.step(5000);
    const double t = sim.time();
    const AffineStrain e = gauge.read(sim);
    REQUIRE(e.ok);
    CHECK(e.exx == Approx(g[0][0] * t).epsilon(1e-6));
    CHECK(e.eyy == Approx(g[1][1] * t).epsilon(1e-6));
    CHECK(e.exy == Approx(0.5 * (g[0][1] + g[1][0]) * t).epsilon(1e-6));
  }
  SECTION("a periodic cell: discs that wrap across a side have not moved by a cell length") {
    const double g[2][2] = {{0, 0}, {0, 0}}, v0[2] = {10.0, -20.0};  // m/s
    Simulation sim = moving_discs(true, lx, ly, g, v0);
    StrainGauge gauge;
    gauge.start(sim, Extent{0, lx, 0, ly}, GaugeRegion{0, 1, 0, 1});
    CHECK(gauge.discs() == 64);
    sim.step(5000);
    // Far enough that the discs nearest the sides wrapped (1.25 mm and 2.5 mm from them).
    REQUIRE(10.0 * sim.time() > 1.25e-3);
    REQUIRE(20.0 * sim.time() > 2.5e-3);
    const AffineStrain e = gauge.read(sim);
    REQUIRE(e.ok);
    CHECK(std::abs(e.exx) < 1e-9);
    CHECK(std::abs(e.eyy) < 1e-9);
    CHECK(std::abs(e.exy) < 1e-9);
  }
  SECTION("a bad region is refused, naming the key") {
    StrainGauge gauge;
    const double g[2][2] = {{0, 0}, {0, 0}}, v0[2] = {0, 0};
    Simulation sim = moving_discs(false, lx, ly, g, v0);
    CHECK_THROWS_WITH(gauge.start(sim, Extent{0, lx, 0, ly}, GaugeRegion{0.5, 0.4, 0, 1}),
                      Catch::Contains("gauge_x"));
  }
}

TEST_CASE("Tangent moduli at 50% of the peak and crack thresholds from curves of known answer", "[gauge]") {
  // sigma_k = k (peak 100 at k = 100), axial = sigma / E with E = 1, lateral = nu axial
  // + c (sigma - 60)^2 above 60, cracks from k = 40 on at one a sample.
  const double nu = 0.25, c = 0.012;
  std::vector<double> stress, axial, lateral, cracks;
  for (int k = 0; k <= 120; ++k) {
    const double s = k <= 100 ? k : 200 - k;  // a post-peak branch after row 100
    stress.push_back(s);
    axial.push_back(k);
    lateral.push_back(nu * k + (k > 60 ? c * (k - 60) * (k - 60) : 0));
    cracks.push_back(k > 40 ? k - 40 : 0);
  }
  // Below 60 the curves are straight: a window inside gives E and nu exactly.
  const TangentModuli t = tangent_moduli(axial, lateral, stress, 100, 100, 0.5, 0.05);
  CHECK(t.samples == 11);  // 45..55
  CHECK(t.youngs_modulus == Approx(1.0).epsilon(1e-12));
  CHECK(t.poisson_ratio == Approx(nu).epsilon(1e-12));
  // A coarse history, every seventh sample: the chord across 45-55% (interpolated ends).
  std::vector<double> cs, ca, cl;
  for (int k = 0; k <= 100; k += 7) cs.push_back(stress[k]), ca.push_back(axial[k]), cl.push_back(lateral[k]);
  const TangentModuli chord = tangent_moduli(ca, cl, cs, cs.size() - 1, 98, 0.5, 0.05);
  CHECK(chord.samples < 3);
  CHECK(chord.youngs_modulus == Approx(1.0).epsilon(1e-12));
  CHECK(chord.poisson_ratio == Approx(nu).epsilon(1e-12));
  const CrackThresholds th = crack_thresholds(axial, lateral, stress, cracks, 100, 100);
  CHECK(th.cracks_at_peak == 60);
  // 1% of 60 is under 2: the second crack, at k = 42.
  CHECK(th.initiation_cracks == 42);
  // c (s - 60)^2 > 0.05 nu s first at s = 69 (0.972 > 0.8625; at 68: 0.768 < 0.85).
  CHECK(th.initiation_lateral == 69);
  // axial - lateral = 0.75 s - c (s - 60)^2 is largest at s = 91.25: the sample at 91.
  CHECK(th.damage_volumetric == 91);
  // No reversal before the peak: the volumetric strain still grows there.
  std::vector<double> straight(lateral.size());
  for (std::size_t k = 0; k < straight.size(); ++k) straight[k] = nu * axial[k];
  CHECK(std::isnan(crack_thresholds(axial, straight, stress, cracks, 100, 100).damage_volumetric));
  CHECK(std::isnan(crack_thresholds(axial, straight, stress, cracks, 100, 100).initiation_lateral));
}

TEST_CASE("Speed changes of the loading control inside the modulus window are counted", "[gauge]") {
  // stress = k (peak 100 at k = 100, then a post-peak branch); the speed doubles at rows
  // 10 and 30 (before the window), changes at rows 45, 46 and 59 (inside 40-60), and
  // falls at 70 and on the post-peak branch (outside).
  std::vector<double> stress, speed;
  double v = 1;
  for (int k = 0; k <= 120; ++k) {
    stress.push_back(k <= 100 ? k : 200 - k);
    if (k == 10 || k == 30 || k == 45) v *= 2;
    if (k == 46 || k == 59 || k == 70 || k == 110) v /= 2;
    speed.push_back(v);
  }
  CHECK(speed_changes_in_window(speed, stress, 100, 40, 60) == 3);
  CHECK(speed_changes_in_window(speed, stress, 100, 61, 69) == 0);
  // A constant rate never changes.
  CHECK(speed_changes_in_window(std::vector<double>(121, 0.016), stress, 100, 40, 60) == 0);
}

TEST_CASE("A bonded hexagonal lattice's E and nu come out of the UCS's own gauges within 1%", "[gauge][lab]") {
  // Equal discs of radius R on a hexagonal lattice of nx by ny, each touching pair
  // bonded, contacts off: the plane constants of the periodic test's closed form
  // (tests/periodic_test.cpp), here between platens with free sides.
  const Real R = 1e-3, kr = 2;
  const int nx = 30, ny = 72;  // 60 x 125 mm, a UCS's 1:2
  Settings s;
  s.threads = 1;
  s.damping = 0.7;
  Simulation sim(s);
  Material m;
  m.name = "lattice";
  m.contact_model = "none";
  m.friction = 0;
  m.density = 2500;
  m.pb_radius_multiplier = 1.0;
  m.pb_modulus = 1e9;
  m.pb_kn_over_ks = kr;
  m.pb_tensile_mean = m.pb_shear_mean = 1e12;
  m.pb_tensile_std = m.pb_shear_std = 0;
  const Index mat = sim.add_material(m);
  const Real a = 2 * R, h = a * std::sqrt(Real(3)) / 2;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      ParticleInit p;
      p.x = (i + Real(0.5) * (j % 2)) * a;
      p.y = j * h;
      p.radius = R;
      p.material = mat;
      sim.add_particle(p);
    }
  BondInstallOptions bo;
  bo.max_gap = 1e-6 * R;
  sim.install_bonds(bo);
  PlatenTestSpec spec;
  // Slow enough to be quasi-static: the 1% bound leaves no room for the platens' inertia.
  spec.platen_velocity = 0.001;
  spec.platen_kn = 1e10;
  spec.strain_limit = 1e-3;
  spec.history_interval = 50;
  spec.loading.mode = Loading::kConstant;
  // The gauge's discs are rows 19 to 54 and its band holds the 36 rows of bonds from
  // rows 18-19 to 53-54: edges a quarter row above a row of centres, so that the band's
  // stress (its contacts over its height) counts whole rows of bonds, each over its own
  // height h (with the middle half's edges a row more or less is 3% on 36 rows).
  const double extent_y = (ny - 1) * h + 2 * R;
  spec.gauge.y_from = (18.25 * h + R) / extent_y;
  spec.gauge.y_to = (54.25 * h + R) / extent_y;
  const LabResult r = run_ucs(sim, spec);
  const double e_analytic = 2 * std::sqrt(3.0) * m.pb_modulus * (1 + 1 / kr) / (3 + 1 / kr);
  const double nu_analytic = (1 - 1 / kr) / (3 + 1 / kr);
  // The UCS's stress divides the platen force by the discs' extent, (nx + 1/2) a with the
  // offset rows. Between two rows 2 nx - 1 diagonal bonds carry it, where a periodic
  // lattice of width nx a has 2 nx: under the interior's uniform strain the force is that
  // of a periodic lattice (nx - 1/2) a wide.
  const double e_expected = e_analytic * (nx - 0.5) / (nx + 0.5);
  INFO("E " << r.value("youngs_modulus_pa") << " against " << e_expected << ", nu " << r.value("poisson_ratio")
            << " against " << nu_analytic << "; boundary secant E " << r.value("youngs_modulus_boundary_secant_pa")
            << ", nu " << r.value("poisson_ratio_boundary_secant"));
  CHECK(r.value("youngs_modulus_pa") == Approx(e_expected).epsilon(0.01));
  CHECK(r.value("poisson_ratio") == Approx(nu_analytic).epsilon(0.01));
  CHECK(r.value("youngs_modulus_secant_pa") == Approx(e_expected).epsilon(0.01));
  CHECK(r.value("youngs_modulus_platen_stress_pa") == Approx(e_expected).epsilon(0.01));
  CHECK(r.value("gauge_discs") > 200);
  // The gauge band's contact stress is, in equilibrium, the platens' stress (the force on
  // every section over its width), and the band carries no lateral stress between free
  // sides.
  const auto& band = r.history.column("gauge_axial_stress");
  const auto& platen = r.history.column("stress");
  const auto& lateral = r.history.column("gauge_lateral_stress");
  CHECK(band.back() == Approx(platen.back()).epsilon(0.01));
  CHECK(std::abs(lateral.back()) < 0.01 * platen.back());
}
