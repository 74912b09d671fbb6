// The .vdb export's loader: collects the discs and cracks and hands them to the OpenVDB
// module libbpm2d_vdb.so (engine/io/vdb_module.cpp), loaded on first use, so a run that
// writes no .vdb never loads OpenVDB (engine/io/vdb_module_abi.hpp says why).
#include "engine/io/vdb_export.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <vector>

#include "engine/error.hpp"
#include "engine/io/output_file.hpp"
#include "engine/io/vdb_module_abi.hpp"

namespace bpm {
namespace {

struct VdbModule {
  Bpm2dVdbWrite write = nullptr;
  Bpm2dVdbRead read = nullptr;
  std::string tried;  // where it was looked for, and why each failed
};

// Looked for, in order: $BPM2D_VDB_MODULE; beside the binary that holds this code (bin/
// -> ../lib/bpm2d/, the build tree's and an install's layout); where this build put it;
// where it installs.
VdbModule load_module() {
  namespace fs = std::filesystem;
  std::vector<std::string> candidates;
  if (const char* e = std::getenv("BPM2D_VDB_MODULE")) candidates.push_back(e);
  Dl_info info{};
  if (::dladdr(reinterpret_cast<void*>(&vdb_available), &info) && info.dli_fname) {
    std::error_code ec;
    const fs::path dir = fs::weakly_canonical(fs::path(info.dli_fname), ec).parent_path();
    candidates.push_back((dir / "../lib/bpm2d/libbpm2d_vdb.so").string());
    candidates.push_back((dir / "bpm2d/libbpm2d_vdb.so").string());
    candidates.push_back((dir / "libbpm2d_vdb.so").string());
  }
  candidates.push_back(BPM_VDB_MODULE_BUILT);
  candidates.push_back(BPM_VDB_MODULE_INSTALLED);
  VdbModule m;
  for (const std::string& c : candidates) {
    std::error_code ec;
    if (!fs::exists(c, ec)) continue;
    void* h = ::dlopen(c.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!h) {
      const char* why = ::dlerror();
      m.tried += (m.tried.empty() ? "" : "; ") + c + ": " + (why ? why : "cannot be loaded");
      continue;
    }
    m.write = reinterpret_cast<Bpm2dVdbWrite>(::dlsym(h, "bpm2d_vdb_write"));
    m.read = reinterpret_cast<Bpm2dVdbRead>(::dlsym(h, "bpm2d_vdb_read"));
    if (m.write && m.read) return m;
    m.tried += (m.tried.empty() ? "" : "; ") + c + ": not a bpm2d OpenVDB module";
    m.write = nullptr, m.read = nullptr;
  }
  if (m.tried.empty()) m.tried = "no libbpm2d_vdb.so beside the binary, at " BPM_VDB_MODULE_BUILT " or " BPM_VDB_MODULE_INSTALLED;
  return m;
}

const VdbModule& module() {
  static const VdbModule m = load_module();
  return m;
}

const VdbModule& require_module() {
  const VdbModule& m = module();
  if (!m.write)
    throw Error("vdb output = on: the OpenVDB module is not loadable (" + m.tried +
                "); build it (cmake --build build --target bpm2d_vdb), set BPM2D_VDB_MODULE to its path, or drop "
                "--vdb / vdb = true");
  return m;
}

}  // namespace

bool vdb_available() { return module().write != nullptr; }

void write_vdb(const Simulation& sim, const std::string& path, double voxel_size) {
  if (!(voxel_size > 0)) fail_value("vdb voxel_size", voxel_size, "must be positive", "give metres");
  const VdbModule& m = require_module();
  auto col = [&](const char* name) {
    const auto c = sim.column<Real>(Store::kParticles, name);
    return std::vector<double>(c.begin(), c.end());
  };
  const std::vector<double> x = col("x"), y = col("y"), r = col("radius"), vx = col("vx"), vy = col("vy");
  std::vector<double> cx, cy;
  for (const Crack& c : sim.cracks()) {
    cx.push_back(c.x);
    cy.push_back(c.y);
  }
  const Bpm2dVdbPoints p{x.size(), x.data(), y.data(), r.data(), vx.data(), vy.data(), cx.size(), cx.data(), cy.data()};
  const std::string tmp = path + ".tmp";
  char error[512] = {};
  if (m.write(&p, tmp.c_str(), voxel_size, error, sizeof error) != 0) throw WriteFailure(tmp, error);
  commit_temporary(path);
}

VdbContents read_vdb(const std::string& path) {
  const VdbModule& m = require_module();
  Bpm2dVdbContents c;
  char error[512] = {};
  if (m.read(path.c_str(), &c, error, sizeof error) != 0)
    throw Error("vdb file = " + path + ": cannot be read (" + error + ")");
  return {c.points, c.crack_total, c.crack_voxels, c.has_radius != 0, c.has_velocity != 0};
}

}  // namespace bpm
