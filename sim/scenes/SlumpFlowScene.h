// The slump-flow test (EN 12350-8) as a scene: the Abrams cone, upright or inverted, on a
// plate, lifted and taken away; spread, t500, stop, height profile. With a ring of bars around
// the cone it is the J-ring test (EN 12350-12), which adds the blocking step P_J [2.3].
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "sim/Wall_Cylinders.h"
#include "sim/measure/FlowFront.h"
#include "sim/measure/Segregation.h"
#include "sim/scenes/Scene.h"

namespace sccmix::sim {

/// The spread whose first crossing is t500 (EN 12350-8), m.
inline constexpr double kT500Spread_m = 0.5;

/// The Abrams cone (EN 12350-8), in m.
struct AbramsCone {
  double bottom_diameter_m = 0.200;  ///< upright: on the plate
  double top_diameter_m = 0.100;
  double height_m = 0.300;
};

/// The volume the cone holds, pi/3 h (R^2 + R r + r^2) (e.g. for Roussel and Coussot's
/// relation between the yield stress and the spread).
double coneVolume_m3(const AbramsCone& cone);

/// The J-ring (EN 12350-12): smooth bars standing on a circle around the cone, at the angles
/// (k + 1/2) 360/bars, so that none is on the axes where the heights are taken.
struct JRing {
  int bars = 16;
  double diameter_m = 0.300;      ///< of the circle of the bar centres
  double bar_diameter_m = 0.018;  ///< EN 12350-12: 18 mm; the thesis: 16 mm
  double bar_height_m = 0.100;
  /// The heights outside the ring for P_J [2.3] are taken on +x, -x, +y, -y at the circle's
  /// radius + a bar's radius + this.
  double outside_offset_m = 0.010;
};

/// The scene's defaults are Mix 4's test: 23,581 particles (the thesis's), and a friction layer
/// of 30 mm on the plate, calibrated on Mix 4's t500 (docs/validation.md). The layer lies on the
/// plate only (on the cone it would lift a layer of that thickness with it); the cone and the
/// bars have the one-spacing contact friction.
struct SlumpFlowParams : SceneParams {
  SlumpFlowParams() {
    particles = 23581;
    wall_friction_layer_m = 0.030;
  }
  double plate_no_slip_fraction = 0.0;  ///< 1: no-slip plate (as Roussel and Coussot assume)
  /// The plate's friction coefficient in N s/m; < 0: wall_friction_n_s_m, as on the other walls.
  double plate_friction_n_s_m = -1.0;
  bool inverted = false;  ///< the narrow end on the plate
  AbramsCone cone;
  double lift_speed_m_s = 0.15;
  /// The cone is taken away when its rim is this high (2 s at 0.15 m/s, in the middle of
  /// EN 12350-8's 1-3 s of lifting). What then hangs on it (not connected to the spread,
  /// touching the cone's wall or hanging from what does) leaves with it; drops in free fall
  /// stay. Material held by the cone's friction would otherwise rise with it and drip from
  /// ever higher, setting the time step of the whole flow. <= 0: never.
  double cone_removal_height_m = 0.3;
  /// Stopped: the front radius moves slower than stop_front_speed_m_s by a least-squares
  /// fit over stop_window_s (FlowFront.h), once the cone has cleared the fluid.
  double stop_front_speed_m_s = 1e-3;
  double stop_window_s = 2.0;
  /// > 0: the run ends at the first sample whose spread reaches this, e.g. 0.5 m for a
  /// correlation table that reads only t500 (the t500 is the same as the whole run's: the same
  /// samples up to it); 0: off.
  double end_spread_m = 0.0;
  /// Slow spreading: once the cone is away and the front radius moves slower than
  /// late_front_speed_m_s (least-squares slope over late_window_s), the time step may grow
  /// to late_dt_max_s with the body-force coefficient late_a3 (docs/validation.md). <= 0: never.
  double late_front_speed_m_s = 0.01;
  double late_window_s = 0.5;
  double late_dt_max_s = 0.02;
  double late_a3 = 0.7;
  std::optional<JRing> ring;  ///< the J-ring; none: the plain slump flow
};

struct SpreadSample {
  double time_s;
  double spread_m;
  double diameter_x_m, diameter_y_m;
  double max_speed_m_s;
  double volume_error;  ///< relative (0.01 = 1 %); NaN while too few particles have a full support
};

/// The J-ring's heights at the end of the run (EN 12350-12 [2.3]): the concrete's surface at
/// the centre and at the four points just outside the ring; dh = bar top - surface.
struct JRingMeasure {
  double centre_height_m = 0;
  double outside_height_m[4] = {0, 0, 0, 0};  ///< +x, -x, +y, -y
  /// P_J = mean(dh_x1, dh_x2, dh_y1, dh_y2) - dh_0 = h_0 - mean(h_outside)  [2.3]
  double blocking_step_m = 0;
};

struct SlumpFlowResult : RunResult {
  std::optional<double> t500_s;
  double spread_m = 0;                   ///< at the end of the run
  std::optional<double> final_spread_m;  ///< when stopped
  bool stopped = false;
  std::optional<double> stop_time_s;
  std::optional<double> cone_removed_s;    ///< when the cone was taken away
  std::optional<double> late_step_from_s;  ///< when the slow-spreading time step began
  std::optional<JRingMeasure> jring;       ///< with a ring
  int cone_residue_particles = 0;          ///< particles that left with the cone
  double cone_residue_pct = 0;             ///< their share of the sample's volume, %
  /// Compression of the particles with a full neighbourhood, S_0 / S - 1, at the last sample
  /// where at least 2 % of the particles (and 20) had one (a thin layer has none).
  double volume_error_pct = 0;
  double volume_error_time_s = 0;   ///< time of that sample
  double max_volume_error_pct = 0;  ///< largest |error| over the samples where measured
  double max_speed_m_s = 0;         ///< at the end
  std::vector<SpreadSample> history;
  std::vector<HeightProfilePoint> height_profile;  ///< at the end
  /// With aggregates, at the end: rings of a third of the spread's radius each (slump), or
  /// inside and outside the bars (J-ring); the planes x = 0 and y = 0.
  std::optional<SegregationMeasure> segregation;
  SlumpFlowParams params;  ///< as used
  /// The spread at time t (interpolated in the history); nullopt outside it.
  std::optional<double> spreadAt(double t_s) const;
};

class SlumpFlowScene final : public Scene {
 public:
  explicit SlumpFlowScene(const SlumpFlowParams& params);
  const RunControl& control() const override { return p_.run; }
  SceneSetup build() override;
  void afterStep(Solver& solver, double t) override;
  SampleFigures sample(const Solver& solver, double t) override;
  void schedule(Solver& solver, double t) override;
  bool done(const Solver& solver, double t) override;
  void finish(const Solver& solver) override;
  void saveState(StateWriter& w) const override;
  void loadState(StateReader& r) override;
  /// The scene's results (the common part is the runner's).
  const SlumpFlowResult& result() const { return res_; }

 private:
  /// saveState's and loadState's one list of the state (Archive: StateWriter or StateReader).
  template <class Archive, class Self>
  static void visitState(Archive& a, Self& s);
  std::vector<Cylinder> ringBars() const;
  void takeAwayCone(Solver& solver, double t);
  JRingMeasure ringHeights(const Particles& P) const;
  SegregationMeasure segregation(const Particles& P) const;

  SlumpFlowParams p_;
  SlumpFlowResult res_;
  Wall_Cone* cone_ = nullptr;  ///< owned by the solver
  double r0_ = 0;              ///< the particle spacing
  std::size_t particles0_ = 0;
  FrontSettings front_;
  std::vector<TimeValue> spreadSeries_;
  double sRef_ = 0;        ///< the interior kernel sum at time 0 (the volume error's reference)
  double coneClear_ = -1;  ///< when the cone's rim cleared the fluid; < 0: not yet
};

/// Runs the slump-flow (or J-ring) scene.
SlumpFlowResult runSlumpFlow(const SlumpFlowParams& params, const ProgressCallback& progress = {},
                             const SnapshotCallback& snapshot = {},
                             const RunCheckpoints& checkpoints = {});

}  // namespace sccmix::sim
