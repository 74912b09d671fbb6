// Straight wall segments (docs/physics.md "Walls"): geometry, velocity, stiffness and
// servo settings as registry columns (engine/column_table.hpp), and the per-step force
// sums beside them.
#pragma once
#include <string>
#include <vector>

#include "engine/column_table.hpp"
#include "kernels/contact_model.hpp"
#include "engine/types.hpp"
#include "kernels/views.hpp"

namespace bpm {



// What only the engine reads of a wall (its name first, then the kernels' columns, then
// these: the order checkpoints list them in).
#define BPM_WALL_NAME_COLUMNS(COLUMN, BLOCK) COLUMN(std::string, name, "", "wall name", kColumnState)
struct WallNameColumns {
  BPM_STATE_MEMBERS(BPM_WALL_NAME_COLUMNS)
  BPM_STATE_DECLARE(WallNameColumns, BPM_WALL_NAME_COLUMNS)
};
#define BPM_WALL_ENGINE_COLUMNS(COLUMN, BLOCK)                                                                    \
  COLUMN(Real, kn, "N/m", "normal stiffness (0: the ball's)", kColumnState)                                     \
  COLUMN(Real, kn_over_ks, "1", "stiffness ratio (0: the ball's)", kColumnState)                                \
  COLUMN(Real, friction, "1", "friction coefficient", kColumnState)                                             \
  COLUMN(std::uint8_t, servo_enabled, "", "1: servo-controlled to servo_target_stress", kColumnState)           \
  COLUMN(Real, servo_target_stress, "Pa", "servo target, compression positive", kColumnState)                   \
  COLUMN(Real, servo_length, "m", "length the servo stress acts on (0: the wall's)", kColumnState)              \
  COLUMN(Real, servo_gain_factor, "1", "alpha_s", kColumnState)                                                 \
  COLUMN(Real, servo_max_speed, "m/s", "servo speed cap", kColumnState)                                         \
  COLUMN(Real, force_x, "N", "force of the discs on the wall this step, x", kColumnState)                       \
  COLUMN(Real, force_y, "N", "force of the discs on the wall this step, y", kColumnState)                       \
  COLUMN(Real, stiffness, "N/m", "sum of the touching contacts' kn", kColumnState)                              \
  COLUMN(Index, n_contacts, "", "touching contacts", kColumnState)                                              \
  COLUMN(Real, disp_since_build, "m", "travel since the last neighbour rebuild", kColumnState)                   \
  COLUMN(Real, servo_floor, "N/m", "K_c when nothing touches: one contact's stiffness (derived)", 0)
struct WallEngineColumns {
  BPM_STATE_MEMBERS(BPM_WALL_ENGINE_COLUMNS)
  BPM_STATE_DECLARE(WallEngineColumns, BPM_WALL_ENGINE_COLUMNS)
};

// Every column of the wall store: the kernels' view and what only the engine reads.
struct WallColumns : WallView, WallNameColumns, WallEngineColumns {};

class WallStore {
 public:
  WallStore();
  Index size() const { return table_.size(); }
  const WallColumns& view() const { return table_.view(); }
  ColumnTable<WallColumns>& columns() { return table_; }
  const ColumnTable<WallColumns>& columns() const { return table_; }

  Index add(const WallInit& w);
  void remove(Index w);
  WallInit init(Index w) const;
  WallMaterial material(Index w) const;
  ServoSettings servo(Index w) const;
  void set_servo(Index w, const ServoSettings& s);
  Real length(Index w) const;
  void inward_normal(Index w, Real& nx, Real& ny) const;

 private:
  ColumnTable<WallColumns> table_;
};

}  // namespace bpm
