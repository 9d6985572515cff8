// The slump-flow test (EN 12350-8) as an ISPH scene: Abrams cone, upright or inverted,
// on a plate, lifted at 0.15 m/s; measurements of spread, t500, stop, height profile.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sim/Solver.h"
#include "sim/measure/FlowFront.h"

namespace sccmix::sim {

struct SlumpParams {
  // material (plain parameters; the app gets them from core / the recipe)
  double density_kg_m3 = 2454.0;
  double plastic_viscosity_pa_s = 9.69;
  double yield_stress_pa = 12.0;
  // walls
  double wall_friction_n_s_m = 0.55;      ///< slip with friction on plate and cone
  /// Thickness of the friction layer on the plate (WallContact::friction_layer_m), calibrated
  /// on Mix 4's t500 alone (docs/sph.md): 30 mm with the twelfth session's time step (thin
  /// parts 1.5 r0 per step, steps of at most 4.5 mm), 4.9 spacings at the default resolution;
  /// 28 mm with the eleventh session's numerics (the density term one-sided next to the free
  /// surface), 21 mm before it, 21.5 mm before the tenth session's.
  /// The cone has the one-spacing contact friction.
  double wall_friction_layer_m = 0.030;
  double plate_no_slip_fraction = 0.0;    ///< 1 = no-slip plate (Roussel-Coussot check)
  // resolution and generation
  int particles = 23581;                  ///< used when spacing_m <= 0
  double spacing_m = 0.0;                 ///< > 0: lattice/random spacing instead of a count
  std::string generation = "random";      ///< "random" (as in the thesis) or "lattice"
  std::uint64_t seed = 1;
  // apparatus
  bool inverted = false;
  double cone_bottom_diameter_m = 0.200;  ///< upright: on the plate
  double cone_top_diameter_m = 0.100;
  double cone_height_m = 0.300;
  double lift_speed_m_s = 0.15;
  /// The cone is taken away when its rim is this high: 0.3 m, 2 s at 0.15 m/s, in the middle
  /// of EN 12350-8's 1-3 s of lifting. What then hangs on it (not connected to the spread,
  /// touching the cone wall or hanging from what does) leaves with it; drops in free fall
  /// stay. Without this, material held by the cone's wall friction rose with the cone and
  /// kept dripping from it, from ever higher, at up to 5 m/s, setting the time step of the
  /// whole flow and keeping the stop criterion off.
  double cone_removal_height_m = 0.3;
  double settle_s = 0.05;                 ///< rest in the closed cone before lifting (not timed)
  // run control (time 0 = start of lifting)
  double until_s = 0.0;                   ///< > 0: run to this time; 0: until stopped / max_time_s
  double max_time_s = 30.0;
  double sample_interval_s = 0.01;
  double stop_front_speed_m_s = 1e-3;     ///< stop criterion: front speed below this ...
  double stop_window_s = 2.0;             ///< ... by a least-squares fit over this window (FlowFront.h)
  bool stop_when_stopped = true;          ///< end the run once the flow has stopped (until_s == 0)
  /// Slow spreading: once the cone is away and the front radius moves slower than
  /// late_front_speed_m_s (least-squares slope over late_window_s), the time step may grow
  /// to late_dt_max_s (body-force coefficient late_a3). At 11,688 particles, 20 ms instead
  /// of 10 ms from the start moved t500 by -13 % (the spread's growth from 2 s to 3 s by
  /// +11 %), but the growth from 3 s to 12 s, when the front moves at under 10 mm/s, by
  /// -0.2 % (88.7 against 88.9 mm; docs/sph.md). 0 disables the schedule.
  double late_front_speed_m_s = 0.01;
  double late_window_s = 0.5;
  double late_dt_max_s = 0.02;
  double late_a3 = 0.7;
  /// J-ring (EN 12350-12): ring_bars > 0 stands that many smooth bars on a circle of
  /// ring_diameter_m (bar centres) around the cone, ring_bar_height_m high; 0 = plain slump
  /// flow. The heights for the blocking step [2.3] are taken at the centre and just outside
  /// the ring, at the bar circle's radius + the bar radius + ring_outside_offset_m on +x, -x,
  /// +y, -y (the bars stand at angles (k + 1/2) 360/bars, so no bar is on those axes).
  int ring_bars = 0;
  double ring_diameter_m = 0.300;
  double ring_bar_diameter_m = 0.018;     ///< EN 12350-12: 18 mm; the thesis: 16 mm
  double ring_bar_height_m = 0.100;
  double ring_outside_offset_m = 0.010;
  SolverParams solver = defaultSolver();  ///< numerics; material and spacing are overwritten

  /// The scene's numerics (docs/sph.md, ninth and tenth sessions). The PPE's density
  /// relaxation corrects a fixed share of the density error per second, alpha = min(0.1,
  /// 50/s x dt) (PressureSettings::density_relaxation_rate_per_s, density_relaxation_max), not
  /// per step: with the per-step alpha the L-box's t400 spanned 8.2 % over a1 = 0.15-0.5, with
  /// the per-second one 2.8 % over a1 = 0.15-1.0 (17,182 particles). The cap 0.1 is the
  /// per-step value it replaced: uncapped, the slump's 10-20 ms late steps got alpha 0.5-1 and
  /// the pull on the thin sheet's deficient kernel sums held the spread at 695 mm at 20 s
  /// (0.1: 741 mm). That makes a1 = 0.75 affordable, but a particle then moves 0.75 spacings per
  /// step at every spacing, 9-12 mm in the coarse CI runs, and they lost volume: the coarse
  /// slump 14.5 % in the cone's collapse (a1 = 0.3: 5.9 %). So the step is also bounded in
  /// length, max_step_length_m = 4.5 mm (twelfth session: at the L-box's default 5.88 mm a1 r0
  /// = 4.41 mm binds, at the slump's 6.17 mm the 4.5 mm): the coarse J-ring's largest volume
  /// error is 5.2 % with it and the 30 mm plate layer (4.3 % at 28 mm; 3.75 mm: 2.9 %; bound
  /// 8 %), the coarse L-box's compression 1.8 % (1.6 %). The tenth session's 3.75 mm was set
  /// with the two-sided density term, which lost more volume (coarse J-ring 6.2 %; 4.5 / 4 mm:
  /// 8.0 / 7.3-7.7 %).
  /// Once the cone is away the flow is slow (under 0.06 m/s) and the caps set the time step:
  /// dt_max 10 ms and a3 = 0.35 (10 ms at the default resolution) instead of the solver's
  /// 5 ms and 0.25, half the steps of the slow spreading. At 11,688 particles a 10 ms step
  /// moved the spread at 5 s / 8 s by +1.1 / +1.4 % and t500 by -0.2 % against 5 ms
  /// (docs/sph.md); the body-force limit is Monaghan's for explicit schemes, here the viscous
  /// step is implicit.
  /// Next to the free surface the density term corrects compression only
  /// (PressureSettings::one_sided_near_surface): there the kernel sum is deficient because the
  /// support is cut, and the two-sided term read that as stretching and pulled the surface in,
  /// a tension that peeled the film off the L-box leg's walls as drops falling at 1.3-2.3 m/s
  /// (17,182 particles: 1,908 -> 1,172 steps to the level-off; default resolution: 2,451 ->
  /// 1,983 steps, level-off 7.70 -> 5.85 s; docs/sph.md, eleventh session).
  /// Thin parts, fewer than 36 fluid neighbours (half a full support's 73: sheets two spacings
  /// thick, strands, drops), move up to 1.5 r0 per step (SolverParams::isolated_neighbours,
  /// a1_isolated; the solver's default 8 / 1.0): they lie on the free surface (P = 0), coupled
  /// by gravity and the implicit viscous terms only, and at the default resolution the strands
  /// and drops that the L-box leg's film sheds set its late step at 2-3 ms (1.2-2 m/s). With
  /// both changes `sccmix simulate lbox mix4 --bars 3` takes 925 steps to the level-off instead
  /// of 1,983 (docs/sph.md, twelfth session).
  /// The viscous solve is warm-started from the last step's viscous acceleration, with its
  /// tolerance relative to the viscous and wall forces (the leading forces of a flow at
  /// Re < 10): L-box at 17,182 particles, first 3 s, 20.4 -> 3.6 CG iterations per step
  /// (docs/sph.md, seventh session).
  static SolverParams defaultSolver() {
    SolverParams s;
    s.a1 = 0.75;
    s.pressure.density_relaxation_rate_per_s = 50.0;
    s.pressure.density_relaxation_max = 0.1;
    s.pressure.one_sided_near_surface = true;
    s.max_step_length_m = 0.0045;
    s.isolated_neighbours = 36;
    s.a1_isolated = 1.5;
    s.a3 = 0.35;
    s.dt_max_s = 0.01;
    s.viscous_warm_start = true;
    s.viscous.tolerance_relative_to_viscous_force = true;
    return s;
  }
};

struct SpreadSample {
  double time_s;
  double spread_m;
  double diameter_x_m, diameter_y_m;
  double max_speed_m_s;
  double volume_error;  ///< relative (0.01 = 1 %); NaN once too few particles have a full support
};

struct SlumpProgress {
  double time_s, end_time_s;
  long steps;
  double wall_time_s;
  double spread_m;
  double max_speed_m_s;
  double dt_s;
};

/// Return false to stop the run (e.g. on Ctrl-C); results so far are still returned.
using SlumpProgressCallback = std::function<bool(const SlumpProgress&)>;
/// Called after every step (the caller decides which steps to write out).
using SnapshotCallback = std::function<void(const Solver&, long step)>;

/// J-ring heights at the end of the run (EN 12350-12, SPEC [2.3]): the concrete's surface
/// at the centre and at the four points just outside the ring; dh = bar top - surface.
struct JRingMeasure {
  double centre_height_m = 0;
  double outside_height_m[4] = {0, 0, 0, 0};  ///< +x, -x, +y, -y
  /// P_J = mean(dh_x1, dh_x2, dh_y1, dh_y2) - dh_0 = h_0 - mean(h_outside)  [2.3]
  double blocking_step_m = 0;
};

/// Results of one run: the hook for storing runs (database) and for the CLI's JSON.
struct SlumpResult {
  std::optional<double> t500_s;
  double spread_m = 0;                       ///< at the end of the run
  std::optional<double> final_spread_m;      ///< when stopped
  bool stopped = false;
  std::optional<double> stop_time_s;
  double simulated_time_s = 0;
  double wall_time_s = 0;
  int particles = 0;
  double spacing_m = 0;
  long steps = 0;
  std::optional<double> cone_removed_s;      ///< when the cone was taken away
  std::optional<double> late_step_from_s;    ///< when the slow-spreading time step began
  std::optional<JRingMeasure> jring;         ///< J-ring runs (ring_bars > 0)
  int cone_residue_particles = 0;            ///< particles that left with the cone
  double cone_residue_pct = 0;               ///< their share of the sample volume, %
  /// Compression of the particles with a full neighbourhood, S_0 / S - 1, at the last
  /// sample where at least 2 % of the particles (and 20) had one (a thin layer has none).
  double volume_error_pct = 0;
  double volume_error_time_s = 0;            ///< time of that sample
  double max_volume_error_pct = 0;           ///< largest |error| over the samples where measured
  double max_speed_m_s = 0;                  ///< at the end
  bool interrupted = false;
  std::vector<SpreadSample> history;
  std::vector<HeightProfilePoint> height_profile;  ///< at the end
  SolverStats stats;
  SlumpParams params;                        ///< as used
  /// Spread at time t (interpolated in history), nullopt outside.
  std::optional<double> spreadAt(double t_s) const;
};

/// Runs the slump-flow test.
SlumpResult runSlumpTest(const SlumpParams& params, const SlumpProgressCallback& progress = {},
                         const SnapshotCallback& snapshot = {});

}  // namespace sccmix::sim
