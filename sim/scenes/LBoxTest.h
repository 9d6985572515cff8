// The L-box test (EN 12350-10) as an ISPH scene: the vertical leg filled, the gate lifted,
// the concrete flows through 2 or 3 bars into the horizontal trough; measurements of the
// front along the trough, t200, t400, level-off, H1, H2 and PL = H2/H1.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/Solver.h"
#include "sim/scenes/SlumpTest.h"

namespace sccmix::sim {

/// Geometry in m (x along the trough from the back of the vertical leg, y across, z up).
struct LBoxParams {
  // material
  double density_kg_m3 = 2454.0;
  double plastic_viscosity_pa_s = 9.69;
  double yield_stress_pa = 12.0;
  double wall_friction_n_s_m = 0.55;   ///< slip with friction on every wall (one-spacing contact)
  double wall_friction_layer_m = 0.0;  ///< > 0: friction layer on the box (floor and sides)
  bool wall_friction_at_surface = false;  ///< WallContact::friction_at_surface on every wall (not the default)
  double wall_no_slip_fraction = 0.0;     ///< WallContact::no_slip_fraction on every wall (1: no slip; not the default)
  // apparatus (EN 12350-10; standards.md)
  double leg_depth_m = 0.100;          ///< front to back
  double width_m = 0.200;
  double leg_height_m = 0.700;         ///< walls; only the fill height matters (12.9 L stands 645 mm)
  double trough_length_m = 0.700;      ///< from the gate (its upstream face) to the end wall
  double opening_height_m = 0.150;     ///< the trough's height and the gate's opening
  int bars = 3;                        ///< 2 (gaps 59 mm) or 3 (gaps 41 mm)
  double bar_diameter_m = 0.012;
  double bar_offset_m = 0.020;         ///< bar axes this far downstream of the gate slab
  double gate_speed_m_s = 0.0;         ///< <= 0: lifted at once
  double fill_volume_m3 = 12.9e-3;     ///< the thesis's fill (59,568 particles of 217 mm^3)
  // resolution
  int particles = 59568;
  double spacing_m = 0.0;              ///< > 0: instead of particles
  std::string generation = "lattice";
  std::uint64_t seed = 1;
  // run control (time 0 = the gate starts to open)
  double settle_s = 0.05;              ///< rest behind the closed gate (not timed)
  double until_s = 0.0;                ///< > 0: run to this time; 0: to the level-off or max_time_s
  double max_time_s = 15.0;
  double sample_interval_s = 0.01;
  /// H1 and H2: mean depths (meanDepthIn) over the whole width but depth_wall_margin_spacings
  /// r0 from each wall, over depth_region_length_m along x ending that margin before the gate
  /// (H1, in the vertical leg) and before the end wall (H2). Coarse runs: the margin at most a
  /// quarter of the leg's depth, the region at most what the margins leave. The margin keeps
  /// out the film that the walls' friction holds above the column (within 1-2 r0 of the wall,
  /// measured).
  double depth_region_length_m = 0.040;
  double depth_wall_margin_spacings = 2.0;
  /// Level-off: H1, H2 and the front all change slower than level_speed_m_s (least-squares
  /// slope over level_window_s), once the front is 400 mm from the gate or stopped.
  double level_speed_m_s = 1e-3;
  double level_window_s = 1.0;
  /// Levelling time step: once the front is within 2 r0 of the end wall, the time step may grow
  /// to late_time_step_max_s (body-force coefficient late_a3), and particles with fewer than
  /// late_isolated_neighbours fluid neighbours (drops, and the film dripping from the leg's
  /// walls) move up to late_a1_isolated r0 per step (replacing the solver's thin-part rule,
  /// SlumpParams::defaultSolver: 36 neighbours, 1.5 r0; the values here are those the rule was
  /// measured with before it). <= 0: none (the default:
  /// at half resolution 20 ms / 0.7 / 30 cut the run by 34 % but moved H2 from 84.1 to 75.6 mm).
  double late_time_step_max_s = 0.0;
  double late_a3 = 0.7;
  int late_isolated_neighbours = 30;
  double late_a1_isolated = 1.0;
  SolverParams solver = SlumpParams::defaultSolver();
};

struct LBoxSample {
  double time_s;
  double front_m;   ///< front distance from the gate (its upstream face)
  double h1_m, h2_m;
  double max_speed_m_s;
};

struct LBoxResult {
  std::optional<double> t200_s, t400_s, level_off_s;
  std::optional<double> late_step_from_s;  ///< when the levelling time step began
  double front_m = 0;         ///< at the end
  double h1_m = 0, h2_m = 0;  ///< at the end
  double passing_ratio = 0;   ///< H2 / H1 at the end (0 if H1 = 0)
  double behind_bars_pct = 0; ///< share of the sample upstream of the bars at the end
  double simulated_time_s = 0, wall_time_s = 0;
  int particles = 0;
  double spacing_m = 0;
  double fill_volume_m3 = 0;  ///< as filled (a lattice is fitted to the leg)
  double depth_region_length_m = 0, depth_wall_margin_m = 0;  ///< where H1 and H2 were read
  long steps = 0;
  bool interrupted = false;
  std::vector<LBoxSample> history;
  SolverStats stats;
  LBoxParams params;
};

/// Runs the L-box; progress as for the slump (spread_m carries the front distance).
LBoxResult runLBoxTest(const LBoxParams& params, const SlumpProgressCallback& progress = {},
                       const SnapshotCallback& snapshot = {});

}  // namespace sccmix::sim
