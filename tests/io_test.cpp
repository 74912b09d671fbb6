// Output files read back: HDF5 run file, XDMF names, checkpoint restart, OpenVDB.
#include <H5Cpp.h>

#include <catch2/catch.hpp>
#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "engine/io/checkpoint.hpp"
#include "engine/io/run_file.hpp"
#include "engine/io/vdb_export.hpp"
#include "specimens/genesis.hpp"
#include "specimens/measure.hpp"

using namespace bpm;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("bpm2d_test_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

// A small bonded specimen squeezed fast between platens, so bonds break soon.
Simulation loaded_specimen(int threads = 2) {
  Settings s;
  s.threads = threads;
  s.seed = 5;
  Simulation sim(s);
  const Index mat = sim.add_material(table1_concrete());
  GenesisSpec g;
  g.shape = Shape::rectangle(0.004, 0.008);
  build_specimen(sim, g, mat);
  const Extent e = disc_extent(sim);
  sim.add_wall({.name = "b", .x0 = e.xmin - 0.004, .y0 = e.ymin, .x1 = e.xmax + 0.004, .y1 = e.ymin, .vy = 0.5});
  sim.add_wall({.name = "t", .x0 = e.xmax + 0.004, .y0 = e.ymax, .x1 = e.xmin - 0.004, .y1 = e.ymax, .vy = -0.5});
  return sim;
}

template <class T>
std::vector<T> read(H5::H5File& f, const std::string& name) {
  H5::DataSet ds = f.openDataSet(name);
  hsize_t n = 0;
  ds.getSpace().getSimpleExtentDims(&n);
  std::vector<T> v(n);
  ds.read(v.data(), std::is_same_v<T, double> ? H5::PredType::NATIVE_DOUBLE : H5::PredType::NATIVE_INT64);
  return v;
}

}  // namespace

TEST_CASE("run.h5 written then read back equal, and the XDMF names only existing datasets", "[io]") {
  const fs::path dir = temp_dir("runfile");
  Simulation sim = loaded_specimen();
  sim.step(200);
  const std::vector<SeriesInfo> names{{"step", "", "step", true}, {"value", "Pa", "a value", false}};
  std::vector<std::vector<double>> cols{{1, 2, 3}, {0.5, 0.25, 0.125}};
  {
    RunFile f((dir / "run.h5").string(), {"0.1.0", "abc", 5, "ucs", "[specimen]\nshape = \"x\""});
    f.append_history(names, cols);
    cols[0].push_back(4);
    cols[1].push_back(0.0625);
    f.append_history(names, cols);  // appends only the new row
    f.write_frame(sim);
    f.write_bonds_and_cracks(sim);
    CHECK(!fs::exists(dir / "run.h5"));  // only the temporary exists until close
    f.close();
    write_xdmf((dir / "run.xmf").string(), "run.h5", f);
    write_xdmf((dir / "run_walls.xmf").string(), "run.h5", f, XdmfBlocks::kWalls);
    CHECK(xdmf_block_present(f, XdmfBlocks::kWalls));
    CHECK(xdmf_block_present(f, XdmfBlocks::kCracks) == !sim.cracks().empty());
  }
  REQUIRE(fs::exists(dir / "run.h5"));
  H5::H5File f((dir / "run.h5").string(), H5F_ACC_RDONLY);
  CHECK(read<std::int64_t>(f, "/history/step") == std::vector<std::int64_t>{1, 2, 3, 4});
  CHECK(f.openDataSet("/history/step").getTypeClass() == H5T_INTEGER);
  CHECK(f.openDataSet("/history/value").getTypeClass() == H5T_FLOAT);
  CHECK(read<double>(f, "/history/value") == std::vector<double>{0.5, 0.25, 0.125, 0.0625});
  const Snapshot s = sim.snapshot();
  CHECK(read<double>(f, "/frames/000000/x") == std::vector<double>(s.x.begin(), s.x.end()));
  CHECK(read<double>(f, "/frames/000000/radius") == std::vector<double>(s.radius.begin(), s.radius.end()));
  CHECK(read<std::int64_t>(f, "/frames/000000/id") == s.id);
  H5::Attribute units = f.openGroup("/").openAttribute("units");
  std::string u;
  units.read(units.getStrType(), u);
  CHECK(u == "SI");
  CHECK(read<std::int64_t>(f, "/bonds/id_a").size() == static_cast<std::size_t>(sim.intact_bonds() + sim.cracks().size()) );
  // Every dataset the XDMF names exists in run.h5.
  std::ifstream x((dir / "run.xmf").string());
  std::stringstream ss;
  ss << x.rdbuf();
  const std::string xmf = ss.str();
  const std::regex ref("run\\.h5:([^<]+)<");
  int refs = 0;
  for (auto it = std::sregex_iterator(xmf.begin(), xmf.end(), ref); it != std::sregex_iterator(); ++it) {
    INFO((*it)[1].str());
    CHECK(f.nameExists((*it)[1].str()));
    ++refs;
  }
  // Per frame: vertex, position, velocity, force, the 4 framed scalars (id, theta, omega,
  // radius), and the walls' segments, points and force; cracks only once some formed.
  CHECK(refs == 11 + (sim.cracks().empty() ? 0 : 3));
  // The one-block file: a temporal collection of the walls' grid alone (no spatial
  // collection, no discs), the same three datasets.
  std::ifstream w((dir / "run_walls.xmf").string());
  std::stringstream ws;
  ws << w.rdbuf();
  const std::string walls = ws.str();
  CHECK(walls.find("CollectionType=\"Spatial\"") == std::string::npos);
  CHECK(walls.find("Name=\"discs\"") == std::string::npos);
  CHECK(walls.find("<Grid Name=\"walls\" GridType=\"Collection\" CollectionType=\"Temporal\">") != std::string::npos);
  CHECK(walls.find("<Grid Name=\"walls\" GridType=\"Uniform\">") != std::string::npos);
  CHECK(std::distance(std::sregex_iterator(walls.begin(), walls.end(), ref), std::sregex_iterator()) == 3);
}

TEST_CASE("2N steps equal N steps, a checkpoint restart, and N more, bit for bit", "[io][restart]") {
  const fs::path dir = temp_dir("restart");
  Simulation straight = loaded_specimen();
  Simulation first = straight;
  const std::int64_t n = 1500;
  first.step(n);
  const std::size_t cracks_at_n = first.cracks().size();
  save_checkpoint(first, (dir / "state.h5").string());
  Simulation resumed = load_checkpoint((dir / "state.h5").string());
  straight.step(2 * n);
  resumed.step(n);
  INFO("cracks at N " << cracks_at_n << ", at 2N " << straight.cracks().size());
  CHECK(straight.cracks().size() > cracks_at_n);  // bonds broke between the two halves
  const Snapshot a = straight.snapshot(), b = resumed.snapshot();
  REQUIRE(a.x.size() == b.x.size());
  CHECK(a.id == b.id);
  CHECK(std::memcmp(a.x.data(), b.x.data(), a.x.size() * sizeof(Real)) == 0);
  CHECK(std::memcmp(a.y.data(), b.y.data(), a.y.size() * sizeof(Real)) == 0);
  CHECK(std::memcmp(a.vx.data(), b.vx.data(), a.vx.size() * sizeof(Real)) == 0);
  CHECK(std::memcmp(a.omega.data(), b.omega.data(), a.omega.size() * sizeof(Real)) == 0);
  CHECK(straight.cracks().size() == resumed.cracks().size());
  CHECK(straight.step_count() == resumed.step_count());
  CHECK(straight.time() == resumed.time());
  Real fa, fb, ga, gb;
  straight.wall_force(1, fa, ga);
  resumed.wall_force(1, fb, gb);
  CHECK(ga == gb);
}

TEST_CASE("a checkpoint without the free-gap column (an older file) loads with the gaps unknown", "[io][restart]") {
  const fs::path dir = temp_dir("old_checkpoint");
  Simulation sim = loaded_specimen();
  sim.step(200);
  const std::string path = (dir / "old.h5").string();
  save_checkpoint(sim, path);
  {
    H5::H5File f(path, H5F_ACC_RDWR);
    f.unlink("/particles/free_gap");
  }
  Simulation old = load_checkpoint(path);
  const std::span<const Real32> gap = old.column<Real32>(Store::kParticles, "free_gap");
  REQUIRE(gap.size() == static_cast<std::size_t>(sim.n_particles()));
  CHECK(std::all_of(gap.begin(), gap.end(), [](Real32 g) { return g == 0; }));
  old.step(200);  // and runs: the skin applies until the next rebuild sets them
  CHECK(old.step_count() == sim.step_count() + 200);
}

TEST_CASE("checkpoint extras with a repeated name are refused, naming it, with no file written", "[io]") {
  const fs::path dir = temp_dir("extras_names");
  Simulation sim = loaded_specimen();
  CheckpointExtras x;
  x.numbers = {{"run.step0", 1}};
  x.texts = {{"run.step0", "again"}};
  const std::string path = (dir / "x.h5").string();
  try {
    save_checkpoint(sim, path, &x);
    FAIL("a repeated name was written");
  } catch (const Error& e) {
    CHECK_THAT(e.what(), Catch::Contains("run.step0") && Catch::Contains("twice"));
  }
  CHECK(!fs::exists(path));
  CHECK(!fs::exists(path + ".tmp"));
}

TEST_CASE("a density-scaled run with energy tracked restarts bit for bit", "[io][restart]") {
  // Density scaling and the energy baseline (the instability check's reference) are
  // state too: a restart that lost them would change the masses or the checks.
  const fs::path dir = temp_dir("restart_scaled");
  Simulation straight = loaded_specimen();
  Settings s = straight.settings();
  s.density_scaling = true;
  straight.update_settings(s);
  straight.set_track_energy(true);
  straight.reset_energy();
  Simulation first = straight;
  const std::int64_t n = 800;
  first.step(n);
  save_checkpoint(first, (dir / "state.h5").string());
  Simulation resumed = load_checkpoint((dir / "state.h5").string());
  CHECK(resumed.settings().density_scaling);
  CHECK(resumed.energy().has_baseline);
  straight.step(2 * n);
  resumed.step(n);
  const Snapshot a = straight.snapshot(), b = resumed.snapshot();
  REQUIRE(a.x.size() == b.x.size());
  CHECK(std::memcmp(a.x.data(), b.x.data(), a.x.size() * sizeof(Real)) == 0);
  CHECK(std::memcmp(a.vx.data(), b.vx.data(), a.vx.size() * sizeof(Real)) == 0);
  CHECK(straight.energy().damping == resumed.energy().damping);
}

TEST_CASE("the .vdb export reads back with OpenVDB: point count and crack grid", "[io][vdb]") {
  const fs::path dir = temp_dir("vdb");
  Simulation sim = loaded_specimen();
  sim.step(3000);
  REQUIRE(!sim.cracks().empty());
  write_vdb(sim, (dir / "run.vdb").string(), 1e-3);
  const VdbContents c = read_vdb((dir / "run.vdb").string());
  CHECK(c.points == static_cast<std::size_t>(sim.n_particles()));
  CHECK(c.crack_total == Approx(static_cast<double>(sim.cracks().size())));
  CHECK(c.crack_voxels > 0);
  CHECK(c.has_radius);
  CHECK(c.has_velocity);
}
