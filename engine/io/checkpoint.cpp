#include "checkpoint.hpp"

#include <filesystem>

#include "../error.hpp"
#include "../stepper.hpp"
#include "crack_table.hpp"
#include "h5_columns.hpp"

namespace bpm {
namespace {

constexpr std::int64_t kCheckpointVersion = 1;

template <class Col>
void put(H5::Group& g, const std::string& name, const Col& c) {
  h5::write_vector(g, name, c);
}

template <class T, class Col>
void get(const H5::Group& g, const std::string& name, Col& c) {
  const std::vector<T> v = h5::read_vector<T>(g, name);
  c.assign(v.begin(), v.end());
}

}  // namespace

void save_checkpoint(const Simulation& sim, const std::string& path) {
  const World& w = sim.world();
  const std::string tmp = path + ".tmp";
  try {
    H5::Exception::dontPrint();
    H5::H5File f(tmp, H5F_ACC_TRUNC);
    H5::Group root = f.openGroup("/");
    h5::write_string_attribute(root, "format", "bpm2d-checkpoint");
    h5::write_attribute<std::int64_t>(root, "format_version", kCheckpointVersion);
    h5::write_attribute<std::int64_t>(root, "real_bytes", sizeof(Real));
    const Settings& s = w.settings;
    H5::Group st = f.createGroup("/settings");
    h5::write_attribute<double>(st, "thickness", s.thickness);
    h5::write_attribute<double>(st, "damping", s.damping);
    h5::write_attribute<double>(st, "timestep_factor", s.timestep_factor);
    h5::write_attribute<double>(st, "fixed_timestep", s.fixed_timestep);
    h5::write_attribute<std::int64_t>(st, "check_fixed_timestep", s.check_fixed_timestep);
    h5::write_attribute<double>(st, "gravity_x", s.gravity_x);
    h5::write_attribute<double>(st, "gravity_y", s.gravity_y);
    h5::write_attribute<double>(st, "skin", s.skin);
    h5::write_attribute<std::int64_t>(st, "threads", s.threads);
    h5::write_attribute<std::int64_t>(st, "track_energy", s.track_energy);
    h5::write_attribute<std::int64_t>(st, "density_scaling", s.density_scaling);
    h5::write_attribute<std::int64_t>(st, "reorder_every", s.reorder_every);
    h5::write_attribute<std::uint64_t>(st, "seed", s.seed);
    H5::Group mats = f.createGroup("/materials");
    for (std::size_t k = 0; k < w.materials.size(); ++k) {
      const Material& m = w.materials[k];
      H5::Group g = mats.createGroup(std::to_string(k));
      h5::write_string_attribute(g, "name", m.name);
      h5::write_attribute<double>(g, "density", m.density);
      h5::write_attribute<double>(g, "contact_modulus", m.contact_modulus);
      h5::write_attribute<double>(g, "kn_over_ks", m.kn_over_ks);
      h5::write_attribute<double>(g, "friction", m.friction);
      h5::write_attribute<double>(g, "pb_radius_multiplier", m.pb_radius_multiplier);
      h5::write_attribute<double>(g, "pb_modulus", m.pb_modulus);
      h5::write_attribute<double>(g, "pb_kn_over_ks", m.pb_kn_over_ks);
      h5::write_attribute<double>(g, "pb_tensile_mean", m.pb_tensile_mean);
      h5::write_attribute<double>(g, "pb_tensile_std", m.pb_tensile_std);
      h5::write_attribute<double>(g, "pb_shear_mean", m.pb_shear_mean);
      h5::write_attribute<double>(g, "pb_shear_std", m.pb_shear_std);
    }
    const ParticleStore& p = w.particles;
    H5::Group pg = f.createGroup("/particles");
    h5::write_attribute<std::int64_t>(pg, "next_id", p.next_id());
    put(pg, "id", p.id_), put(pg, "x", p.x_), put(pg, "y", p.y_), put(pg, "vx", p.vx_);
    put(pg, "vy", p.vy_), put(pg, "theta", p.theta_), put(pg, "omega", p.omega_);
    put(pg, "radius", p.radius_), put(pg, "inv_mass", p.inv_mass_);
    put(pg, "inv_inertia", p.inv_inertia_), put(pg, "x_ref", p.x_ref_), put(pg, "y_ref", p.y_ref_);
    put(pg, "material", p.material_), put(pg, "flags", p.flags_);
    const ContactStore& c = w.contacts;
    H5::Group cg = f.createGroup("/contacts");
    put(cg, "i", c.i_), put(cg, "j", c.j_), put(cg, "fs", c.fs_), put(cg, "bond_state", c.bond_state_);
    put(cg, "bfn", c.bfn_), put(cg, "bfs", c.bfs_), put(cg, "bm", c.bm_);
    put(cg, "sigma_c", c.sigma_c_), put(cg, "tau_c", c.tau_c_);
    const WallContactStore& wc = w.wall_contacts;
    H5::Group wcg = f.createGroup("/wall_contacts");
    put(wcg, "p", wc.p_), put(wcg, "w", wc.w_), put(wcg, "fs", wc.fs_);
    const WallStore& ws = w.walls;
    H5::Group wg = f.createGroup("/walls");
    put(wg, "x0", ws.x0_), put(wg, "y0", ws.y0_), put(wg, "x1", ws.x1_), put(wg, "y1", ws.y1_);
    put(wg, "vx", ws.vx_), put(wg, "vy", ws.vy_), put(wg, "disp_since_build", ws.disp_since_build_);
    for (Index k = 0; k < ws.size(); ++k) {
      H5::Group g = wg.createGroup(std::to_string(k));
      const WallInit& wi = ws.init_[k];
      const ServoSettings& sv = ws.servo_[k];
      h5::write_string_attribute(g, "name", wi.name);
      h5::write_attribute<double>(g, "kn", wi.kn);
      h5::write_attribute<double>(g, "kn_over_ks", wi.kn_over_ks);
      h5::write_attribute<double>(g, "friction", wi.friction);
      h5::write_attribute<std::int64_t>(g, "servo_enabled", sv.enabled);
      h5::write_attribute<double>(g, "servo_target_stress", sv.target_stress);
      h5::write_attribute<double>(g, "servo_length", sv.length);
      h5::write_attribute<double>(g, "servo_gain_factor", sv.gain_factor);
      h5::write_attribute<double>(g, "servo_max_speed", sv.max_speed);
    }
    H5::Group sg = f.createGroup("/state");
    h5::write_attribute<std::int64_t>(sg, "step", w.step);
    h5::write_attribute<double>(sg, "time", w.time);
    h5::write_attribute<double>(sg, "dt", w.dt);
    h5::write_attribute<double>(sg, "dt_prev", w.dt_prev);
    h5::write_attribute<double>(sg, "dt_estimate", w.dt_estimate);
    h5::write_attribute<double>(sg, "skin", w.skin);
    h5::write_attribute<std::int64_t>(sg, "need_rebuild", w.need_rebuild);
    h5::write_attribute<std::int64_t>(sg, "rebuilds_since_reorder", w.rebuilds_since_reorder);
    const EnergyTally& e = w.energy;
    h5::write_attribute<double>(sg, "e_kinetic", e.kinetic);
    h5::write_attribute<double>(sg, "e_damping", e.damping);
    h5::write_attribute<double>(sg, "e_friction", e.friction);
    h5::write_attribute<double>(sg, "e_broken_bonds", e.broken_bonds);
    h5::write_attribute<double>(sg, "e_boundary_work", e.boundary_work);
    h5::write_attribute<double>(sg, "e_initial_stored", e.initial_stored);
    h5::write_attribute<std::int64_t>(sg, "e_has_baseline", e.has_baseline);
    H5::Group crg = f.createGroup("/cracks");
    h5::write_crack_table(crg, w.cracks);
    f.close();
  } catch (const H5::Exception& e) {
    throw Error("checkpoint file = " + tmp + ": cannot be written (" + e.getDetailMsg() +
                "); check that the folder is writable");
  }
  std::filesystem::rename(tmp, path);
}

Simulation load_checkpoint(const std::string& path, int threads, bool convert_real) {
  try {
    H5::Exception::dontPrint();
    H5::H5File f(path, H5F_ACC_RDONLY);
    H5::Group root = f.openGroup("/");
    if (h5::read_string_attribute(root, "format") != "bpm2d-checkpoint")
      throw Error("checkpoint file = " + path + ": is not a bpm2d checkpoint; give a file written by save_checkpoint");
    if (!convert_real && h5::read_attribute<std::int64_t>(root, "real_bytes") != static_cast<std::int64_t>(sizeof(Real)))
      throw Error("checkpoint file = " + path + ": was written by a build with another Real type; restart with that build, or load with convert_real");
    H5::Group st = f.openGroup("/settings");
    Settings s;
    s.thickness = h5::read_attribute<double>(st, "thickness");
    s.damping = h5::read_attribute<double>(st, "damping");
    s.timestep_factor = h5::read_attribute<double>(st, "timestep_factor");
    s.fixed_timestep = h5::read_attribute<double>(st, "fixed_timestep");
    s.check_fixed_timestep = h5::read_attribute<std::int64_t>(st, "check_fixed_timestep");
    s.gravity_x = h5::read_attribute<double>(st, "gravity_x");
    s.gravity_y = h5::read_attribute<double>(st, "gravity_y");
    s.skin = h5::read_attribute<double>(st, "skin");
    s.threads = threads > 0 ? threads : static_cast<int>(h5::read_attribute<std::int64_t>(st, "threads"));
    s.track_energy = h5::read_attribute<std::int64_t>(st, "track_energy");
    // Added after format 1 was first written: absent in older checkpoints (then off).
    if (st.attrExists("density_scaling")) s.density_scaling = h5::read_attribute<std::int64_t>(st, "density_scaling");
    s.reorder_every = static_cast<int>(h5::read_attribute<std::int64_t>(st, "reorder_every"));
    s.seed = h5::read_attribute<std::uint64_t>(st, "seed");
    Simulation sim(s);
    World& w = sim.world();
    H5::Group mats = f.openGroup("/materials");
    for (hsize_t k = 0; k < mats.getNumObjs(); ++k) {
      H5::Group g = mats.openGroup(std::to_string(k));
      Material m;
      m.name = h5::read_string_attribute(g, "name");
      m.density = h5::read_attribute<double>(g, "density");
      m.contact_modulus = h5::read_attribute<double>(g, "contact_modulus");
      m.kn_over_ks = h5::read_attribute<double>(g, "kn_over_ks");
      m.friction = h5::read_attribute<double>(g, "friction");
      m.pb_radius_multiplier = h5::read_attribute<double>(g, "pb_radius_multiplier");
      m.pb_modulus = h5::read_attribute<double>(g, "pb_modulus");
      m.pb_kn_over_ks = h5::read_attribute<double>(g, "pb_kn_over_ks");
      m.pb_tensile_mean = h5::read_attribute<double>(g, "pb_tensile_mean");
      m.pb_tensile_std = h5::read_attribute<double>(g, "pb_tensile_std");
      m.pb_shear_mean = h5::read_attribute<double>(g, "pb_shear_mean");
      m.pb_shear_std = h5::read_attribute<double>(g, "pb_shear_std");
      sim.add_material(m);
    }
    ParticleStore& p = w.particles;
    H5::Group pg = f.openGroup("/particles");
    get<std::int64_t>(pg, "id", p.id_), get<Real>(pg, "x", p.x_), get<Real>(pg, "y", p.y_);
    get<Real>(pg, "vx", p.vx_), get<Real>(pg, "vy", p.vy_), get<Real>(pg, "theta", p.theta_);
    get<Real>(pg, "omega", p.omega_), get<Real>(pg, "radius", p.radius_);
    get<Real>(pg, "inv_mass", p.inv_mass_), get<Real>(pg, "inv_inertia", p.inv_inertia_);
    get<Real>(pg, "x_ref", p.x_ref_), get<Real>(pg, "y_ref", p.y_ref_);
    get<Index>(pg, "material", p.material_), get<std::uint8_t>(pg, "flags", p.flags_);
    const Index n = static_cast<Index>(p.id_.size());
    p.fx_.assign(n, 0), p.fy_.assign(n, 0), p.torque_.assign(n, 0);
    p.restore_ids(h5::read_attribute<std::int64_t>(pg, "next_id"));
    ContactStore& c = w.contacts;
    H5::Group cg = f.openGroup("/contacts");
    get<Index>(cg, "i", c.i_), get<Index>(cg, "j", c.j_), get<Real>(cg, "fs", c.fs_);
    get<std::uint8_t>(cg, "bond_state", c.bond_state_), get<Real>(cg, "bfn", c.bfn_);
    get<Real>(cg, "bfs", c.bfs_), get<Real>(cg, "bm", c.bm_);
    get<Real>(cg, "sigma_c", c.sigma_c_), get<Real>(cg, "tau_c", c.tau_c_);
    const Index nc = static_cast<Index>(c.i_.size());
    c.fx_.assign(nc, 0), c.fy_.assign(nc, 0), c.ti_.assign(nc, 0), c.tj_.assign(nc, 0);
    WallContactStore& wc = w.wall_contacts;
    H5::Group wcg = f.openGroup("/wall_contacts");
    get<Index>(wcg, "p", wc.p_), get<Index>(wcg, "w", wc.w_), get<Real>(wcg, "fs", wc.fs_);
    const Index nwc = static_cast<Index>(wc.p_.size());
    wc.fx_.assign(nwc, 0), wc.fy_.assign(nwc, 0), wc.t_.assign(nwc, 0), wc.kn_.assign(nwc, 0);
    H5::Group wg = f.openGroup("/walls");
    const std::vector<Real> x0 = h5::read_vector<Real>(wg, "x0");
    const std::vector<Real> y0 = h5::read_vector<Real>(wg, "y0"), x1 = h5::read_vector<Real>(wg, "x1");
    const std::vector<Real> y1 = h5::read_vector<Real>(wg, "y1"), vx = h5::read_vector<Real>(wg, "vx");
    const std::vector<Real> vy = h5::read_vector<Real>(wg, "vy");
    const std::vector<Real> disp = h5::read_vector<Real>(wg, "disp_since_build");
    for (std::size_t k = 0; k < x0.size(); ++k) {
      H5::Group g = wg.openGroup(std::to_string(k));
      WallInit wi{.name = h5::read_string_attribute(g, "name"), .x0 = x0[k], .y0 = y0[k],
                  .x1 = x1[k], .y1 = y1[k], .vx = vx[k], .vy = vy[k],
                  .kn = h5::read_attribute<double>(g, "kn"),
                  .kn_over_ks = h5::read_attribute<double>(g, "kn_over_ks"),
                  .friction = h5::read_attribute<double>(g, "friction")};
      const Index wall = sim.add_wall(wi);
      ServoSettings sv;
      sv.enabled = h5::read_attribute<std::int64_t>(g, "servo_enabled");
      sv.target_stress = h5::read_attribute<double>(g, "servo_target_stress");
      sv.length = h5::read_attribute<double>(g, "servo_length");
      sv.gain_factor = h5::read_attribute<double>(g, "servo_gain_factor");
      sv.max_speed = h5::read_attribute<double>(g, "servo_max_speed");
      sim.set_servo(wall, sv);
      w.walls.disp_since_build_[wall] = disp[k];
    }
    H5::Group sg = f.openGroup("/state");
    w.step = h5::read_attribute<std::int64_t>(sg, "step");
    w.time = h5::read_attribute<double>(sg, "time");
    w.dt = h5::read_attribute<double>(sg, "dt");
    w.dt_prev = h5::read_attribute<double>(sg, "dt_prev");
    if (sg.attrExists("dt_estimate")) w.dt_estimate = h5::read_attribute<double>(sg, "dt_estimate");
    w.skin = h5::read_attribute<double>(sg, "skin");
    w.need_rebuild = h5::read_attribute<std::int64_t>(sg, "need_rebuild");
    w.rebuilds_since_reorder = static_cast<int>(h5::read_attribute<std::int64_t>(sg, "rebuilds_since_reorder"));
    w.energy.kinetic = h5::read_attribute<double>(sg, "e_kinetic");
    w.energy.damping = h5::read_attribute<double>(sg, "e_damping");
    w.energy.friction = h5::read_attribute<double>(sg, "e_friction");
    w.energy.broken_bonds = h5::read_attribute<double>(sg, "e_broken_bonds");
    w.energy.boundary_work = h5::read_attribute<double>(sg, "e_boundary_work");
    w.energy.initial_stored = h5::read_attribute<double>(sg, "e_initial_stored");
    if (sg.attrExists("e_has_baseline")) w.energy.has_baseline = h5::read_attribute<std::int64_t>(sg, "e_has_baseline");
    w.cracks = h5::read_crack_table(f.openGroup("/cracks"));
    Stepper::restore(w);
    return sim;
  } catch (const H5::Exception& e) {
    throw Error("checkpoint file = " + path + ": cannot be read (" + e.getDetailMsg() +
                "); give a checkpoint written by bpm2d");
  }
}

}  // namespace bpm
