// The facade: the one door into the engine (architecture.md "engine/"). Specimen
// builders, the CLI, the C API, the Python module and embedding programs build a scene
// (materials, discs, walls, bonds), step it and read it back through this class alone;
// the stores behind it (engine/world.hpp) are private to the engine.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/column_types.hpp"
#include "engine/error.hpp"
#include "engine/material.hpp"
#include "engine/types.hpp"

// Link-time guard: the library defines the symbol of its Real type only, so a program
// compiled with the other one (a float build against a double library) does not link.
#ifdef BPM_REAL_FLOAT
extern "C" int bpm2d_abi_real_float;
[[maybe_unused]] __attribute__((used)) static const int* const bpm2d_abi_guard = &bpm2d_abi_real_float;
#else
extern "C" int bpm2d_abi_real_double;
[[maybe_unused]] __attribute__((used)) static const int* const bpm2d_abi_guard = &bpm2d_abi_real_double;
#endif

namespace bpm {

struct World;

struct Snapshot {
  std::int64_t step = 0;
  double time = 0;
  std::vector<std::int64_t> id;
  std::vector<Real> x, y, radius, vx, vy, theta, omega, fx, fy;
};

struct BondInstallOptions {
  Real max_gap = 0;  // bond pairs whose gap is at most this (m); 0: touching pairs
  // When set, bond only these pairs of ids (each must be within max_gap).
  const std::vector<std::pair<std::int64_t, std::int64_t>>* pairs = nullptr;
};

// Many discs at once: spans of one length (x, y, radius required; the others may be
// empty: material 0, free, at rest).
struct DiscArrays {
  std::span<const Real> x, y, radius;
  std::span<const Index> material;
  std::span<const std::uint8_t> fixed;
  std::span<const Real> vx, vy, omega;
};

// One disc, read by id.
struct DiscState {
  std::int64_t id = 0;
  Real x = 0, y = 0, radius = 0, vx = 0, vy = 0, theta = 0, omega = 0, fx = 0, fy = 0;
  Index material = 0;
  bool fixed = false;
};

// One clump: its pose and motion, mass and inertia, and its member discs.
struct ClumpState {
  Real x = 0, y = 0, theta = 0;  // centre of mass, rotation since it was made
  Real vx = 0, vy = 0, omega = 0;
  Real mass = 0, inertia = 0;    // of the union of its discs, inertia about the centre of mass
  std::vector<std::int64_t> members;  // the member discs' ids
};

// One wall: where it is, how it moves, what the discs do to it.
struct WallState {
  WallInit init;           // name, current end points and velocity, stiffness, friction
  ServoSettings servo;
  Real fx = 0, fy = 0;     // force of the discs on the wall (N, on the slab of thickness t)
  Real stiffness = 0;      // K_c: sum of the touching contacts' normal stiffness
  Index contacts = 0;      // touching contacts
};

class Simulation {
 public:
  explicit Simulation(const Settings& settings = {});
  ~Simulation();
  Simulation(const Simulation& other);
  Simulation& operator=(const Simulation& other);
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;

  // Scene building. Each validates its input and throws bpm::Error.
  Index add_material(const Material& m);
  // Replaces material k (validated); discs keep their masses until their radius changes.
  void set_material(Index k, const Material& m);
  std::int64_t add_particle(const ParticleInit& p);
  // Returns the id of the first; the others follow in order.
  std::int64_t add_particles(const DiscArrays& discs);
  Index add_wall(const WallInit& w);
  // A rigid clump of overlapping discs (docs/physics.md "Clumps"): its mass and inertia
  // from the union of the discs (overlaps counted once), its members added as discs that
  // move with it, never in contact with each other. Returns the clump's index.
  Index add_clump(const ClumpInit& c);
  Index n_clumps() const;
  ClumpState clump(Index k) const;
  // A periodic cell [0, lx) x [0, ly) (docs/physics.md "Periodic cell"): no walls, the
  // discs' images tile the plane, contacts and bonds cross its sides. (0, 0) removes it.
  // Each axis (0: x, 1: y) is strain-rate or stress controlled; strain rate 0 at first.
  void set_periodic_cell(Real lx, Real ly);
  void set_cell_control(int axis, const CellAxisControl& control);
  PeriodicCellState periodic_cell() const;
  void set_servo(Index wall, const ServoSettings& s);
  void set_wall_velocity(Index wall, Real vx, Real vy);
  void translate_wall(Index wall, Real dx, Real dy);
  void remove_wall(Index wall);
  // Removes the discs whose ids are listed (with their contacts and bonds).
  void remove_particles(const std::vector<std::int64_t>& ids);
  void set_radius(std::int64_t id, Real radius);
  void scale_radii(Real factor);
  // Velocity of a disc (of a fixed disc: the one it is driven at).
  void set_velocity(std::int64_t id, Real vx, Real vy, Real omega = 0);
  void set_friction(Index material, Real mu);
  void set_track_energy(bool on);
  void set_damping(Real alpha);
  void set_gravity(Real gx, Real gy);
  // Threads for the next steps; results do not depend on it.
  void set_threads(int threads);
  // Replaces the run settings mid-run (time-step factor or fixed step, skin, density
  // scaling, damping ...); validated like the constructor's. Turning density scaling on
  // takes the step afresh from the current (physical) masses; turning it off keeps the
  // masses it last set.
  void update_settings(const Settings& s);
  // Parallel bonds at every disc-disc pair within max_gap, strengths drawn per
  // docs/physics.md; returns the number of bonds made.
  Index install_bonds(const BondInstallOptions& opt = {});

  // Coupling to another solver: a force and torque added to a disc every step until
  // changed (docs/physics.md "Local damping and time integration"); their work counts
  // as boundary work. Torque acts on runs that rotate (friction or bonds).
  void set_external_force(std::int64_t id, Real fx, Real fy, Real torque = 0);
  void set_external_forces(std::span<const std::int64_t> ids, std::span<const Real> fx,
                           std::span<const Real> fy, std::span<const Real> torque = {});
  // Called before and after every step while set (empty functions clear them).
  using StepCallback = std::function<void(Simulation&)>;
  void set_step_callbacks(StepCallback before, StepCallback after);

  // Stepping.
  void step(std::int64_t n);
  // Steps until pred(*this) holds, checked every check_every steps, or max_steps;
  // returns the steps taken.
  std::int64_t step_until(const std::function<bool(Simulation&)>& pred, std::int64_t max_steps,
                          std::int64_t check_every = 100);
  // Where a device backend copies the state back before it is read; a no-op on the host.
  void sync_to_host() const {}

  // Columns, zero-copy: each store's columns as its registry declares them, in the
  // store's current row order (docs/engine-design.md). Contacts name their discs by
  // particle row (i, j); ids() gives each row's stable id. Borrowed storage is valid
  // until the store changes shape: particle columns until discs are added or removed,
  // contact columns until the next step (the lists are rebuilt).
  std::vector<ColumnInfo> columns(Store store) const;
  ColumnData column_data(Store store, std::string_view name) const;
  template <class T>
  std::span<const T> column(Store store, std::string_view name) const {
    const ColumnData d = column_data(store, name);
    if (d.type != column_type_of<T>()) fail_column_type(store, name, d.type, column_type_of<T>());
    return {static_cast<const T*>(d.data), d.size};
  }
  // Writable columns only (kColumnWritable: external forces, a program's own columns).
  template <class T>
  std::span<T> writable_column(Store store, std::string_view name) {
    const ColumnData d = writable_column_data(store, name);
    if (d.type != column_type_of<T>()) fail_column_type(store, name, d.type, column_type_of<T>());
    return {static_cast<T*>(const_cast<void*>(d.data)), d.size};
  }
  // A column of the program's own, kept per row like the engine's: permuted with its row,
  // carried over rebuilds (contacts, with kColumnCarried), checkpointed (kColumnState),
  // writable. A name the store has already is a no-op if the type agrees.
  template <class T>
  void declare_column(Store store, const ColumnSpec& spec) {
    declare_column_of_type(store, spec, column_type_of<T>());
  }
  std::span<const std::int64_t> ids() const { return column<std::int64_t>(Store::kParticles, "id"); }
  Index index_of(std::int64_t id) const;  // current row of a disc; -1 when the id is gone
  DiscState disc(std::int64_t id) const;
  // Values of a particle column ordered by the ids given (copies).
  std::vector<double> values_by_id(std::string_view name, std::span<const std::int64_t> ids) const;

  // Reading back.
  Snapshot snapshot() const;
  Index n_particles() const;
  Index n_walls() const;
  Index n_contacts() const;  // candidate pairs in the current list (touching or within the skin)
  std::int64_t step_count() const;
  double time() const;
  Real timestep();
  Real estimate_timestep();  // docs/physics.md's estimate over touching contacts
  double unbalanced_force_ratio();
  double mean_coordination();
  EnergyTally energy();
  void reset_energy();  // zero the accumulators; the current stored energy is the new baseline
  PhaseTimers timers() const;
  const std::vector<Crack>& cracks() const;
  Index intact_bonds() const;
  WallState wall(Index wall) const;
  // Force of the discs on a wall (N, on the slab of thickness t), and K_c.
  void wall_force(Index wall, Real& fx, Real& fy) const;
  Real wall_stiffness(Index wall) const;
  Index wall_contact_count(Index wall) const;
  const Settings& settings() const;
  const std::vector<Material>& materials() const;
  // Bytes held by the engine's columns and indices, by part.
  struct MemoryUse {
    std::size_t particles = 0, contacts = 0, walls = 0, search = 0;  // search: lists and scratch of the rebuild
    std::size_t total() const { return particles + contacts + walls + search; }
  };
  MemoryUse memory_use() const;

 private:
  friend struct EngineAccess;  // engine-internal: checkpoints (engine/engine_access.hpp)
  void invalidate();
  Index index_checked(std::int64_t id, const char* what) const;
  ColumnData writable_column_data(Store store, std::string_view name);
  void declare_column_of_type(Store store, const ColumnSpec& spec, ColumnType type);
  [[noreturn]] static void fail_column_type(Store store, std::string_view name, ColumnType had, ColumnType wanted);
  std::unique_ptr<World> world_;
  StepCallback before_step_, after_step_;
};

void validate_settings(const Settings& s);

// The cores this process may run on (its affinity mask): what threads = 0 means.
int available_cores();

}  // namespace bpm
