// The projection ISPH time stepper (thesis Ch. 5): predictor with implicit Bingham
// viscosity [5.23-5.24], pressure Poisson equation [5.29], corrector [5.26, 5.30],
// adaptive time step [5.31], free surface, walls, shifting.
//
// References:
//   Chorin A.J. (1968) Numerical solution of the Navier-Stokes equations. Math. Comp. 22, 745-762.
//   Cummins S.J., Rudman M. (1999) J. Comput. Phys. 152, 584-607.
//   Shao S., Lo E.Y.M. (2003) Adv. Water Resour. 26, 787-800.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sim/FibreConstraint_Shake.h"
#include "sim/Kernel_CubicSpline.h"
#include "sim/NeighbourGrid.h"
#include "sim/Particles.h"
#include "sim/PressureSolver_ShaoLo2003.h"
#include "sim/Rheology_Papanastasiou1987.h"
#include "sim/RunState.h"
#include "sim/ShiftingMethod.h"
#include "sim/StepData.h"
#include "sim/ViscositySolver.h"
#include "sim/Walls.h"

namespace sccmix::sim {

struct SolverParams {
  double density_kg_m3 = 2454.0;
  double plastic_viscosity_pa_s = 9.69;
  double yield_stress_pa = 0.0;
  double papanastasiou_m_s = 1e5;  ///< m of [5.1]
  double eta_max_pa_s = 1e4;       ///< cap of eta_eff (implicit solve conditioning)
  double spacing_m = 0.006;        ///< r0 (particle spacing, cube root of the volume)
  double h_over_spacing = 1.3;     ///< h / r0; support 2h
  Vec3 gravity_m_s2 = Vec3(0, 0, -9.81);
  // Time step [5.31]: dt = min(a1 r0 / v_max, a2 r0^2 rho / eta, a3 sqrt(h/|g|), dt_max), and
  // max_step_length_m / v_max
  double a1 = 0.2;
  double a2 = 0.0;   ///< 0: no viscous limit (the viscous solve is implicit)
  double a3 = 0.25;  ///< body-force limit (Monaghan 1992), not in the thesis
  double dt_max_s = 5e-3;
  /// Fewer fluid neighbours: a thin part, e.g. a droplet (the time step's rule only).
  int isolated_neighbours = 8;
  double a1_isolated = 1.0;  ///< a thin part moves at most this * r0 per step
  /// > 0: no particle but thin parts moves more than this per step, whatever the
  /// spacing: dt <= max_step_length_m / v_max beside a1 r0 / v_max. a1 bounds the step by the
  /// spacing (the neighbour search, stability); this bounds it by the flow's own length scales,
  /// which do not shrink as the spacing grows, so that a coarse run does not take coarser
  /// steps in time than a fine one (see SlumpParams::defaultSolver). 0: none.
  double max_step_length_m = 0.0;
  std::string viscosity = "implicit";  ///< see Methods.h
  std::string shifting = "lind2012";   ///< "lind2012" or "none" (see Methods.h)
  /// A of D = A h |v| dt (Lind et al. 2012, Skillen et al. 2013). Larger values push the
  /// layer under the free surface outwards and let the geometric volume grow; 0.5 lets the
  /// dam break break up (docs/validation.md).
  double shifting_coefficient = 1.0;
  double shifting_max_fraction = 0.1;  ///< |dr| <= fraction * r0 per step
  /// S_a < threshold * S_ref -> free surface. Lower thresholds flag too few particles and
  /// let the dam break's volume grow (docs/validation.md).
  double surface_threshold = 0.9;
  double contact_fraction = 1.0;    ///< wall contact within this * r0 (friction: see WallContact)
  double clamp_fraction = 0.25;     ///< safeguard: no particle closer than this * r0 to a wall
  double max_pressure_shift = 0.5;  ///< safeguard: |dt^2 grad P / rho| <= this * r0 per step
  int reorder_every = 20;           ///< steps between reorderings of the particles by cell
  /// Warm start of the viscous solve from the last step's viscous acceleration (false: from
  /// v_n + (g + accel) dt). Only with ViscositySettings::tolerance_relative_to_viscous_force
  /// (else a start that carries the last viscous force over may pass unchanged for a
  /// solution, step after step): for viscous-dominated flows (the SCC scenes), where it cuts
  /// the viscous iterations several times; off for water-like flows (docs/validation.md).
  bool viscous_warm_start = false;
  /// Incremental pressure projection (predictor with -grad P_n / rho, PPE for the
  /// increment; Goda 1979 / Van Kan 1986): removes the splitting error at rest.
  bool incremental_projection = true;
  /// Incremental projection: a free-surface particle with fewer fluid neighbours than this
  /// takes no old pressure gradient into its predictor. Its neighbourhood is too incomplete
  /// for the corrected gradient of P_n (a drop, a strand). Not isolated_neighbours, which is
  /// the time step's thin-part rule and which the scenes raise.
  int old_pressure_min_neighbours = 8;
  /// omega of P_(n+1) = P_n + omega dP. The corrector always applies the full increment;
  /// omega < 1 damps the modes of the pressure update whose gain would exceed 2 (next to
  /// walls and corners, where the predictor's corrected gradient and the PPE Laplacian differ).
  double pressure_accumulation = 0.5;
  PressureSettings pressure;
  ViscositySettings viscous;
  /// The fibres' length constraint (Particles::fibre; length_m 0 when there are none).
  FibreConstraintSettings fibres;
  Domain domain;
};

/// Accumulated cost and solver behaviour, for benchmarks and reports.
struct SolverStats {
  /// The phases of Solver::step, in their order: the index of phase_s.
  enum Phase : int {
    kWallsAndNeighbours,         ///< walls moved to t_n, their dummies, the pair lists
    kCorrectionsAndFreeSurface,  ///< Bonet-Lok corrections [B.28-B.32], free surface
    kContactAndRheology,         ///< wall contact, eta_eff [5.12-5.15], grad P_n: one pass
    kPredictor,                  ///< implicit viscosity [5.23]
    kPressure,                   ///< pressure Poisson equation [5.29]
    kCorrector,                  ///< v = v* - dt grad P / rho [5.26]
    kPressureUpdate,             ///< P_(n+1) = P_n + omega dP
    kShiftingAndAdvection,       ///< shifting and position update [5.30]
    kFibres,                     ///< fibre lengths and walls (FibreConstraint_Shake)
    kTimeStep,                   ///< next time step [5.31]
    kPhaseCount
  };
  /// Name of a phase ("walls and neighbours", ...), for reports.
  static const char* phaseName(int phase);
  /// The rules of the time step [5.31], in the order computeDt applies them: the index of
  /// dt_limits.
  enum TimeStepRule : int {
    kCfl,         ///< a1 r0 / v_max
    kStepLength,  ///< max_step_length_m / v_max
    kThinPart,    ///< a1_isolated r0 / v_max of the thin parts
    kViscous,     ///< a2 r0^2 rho / eta
    kBodyForce,   ///< a3 sqrt(h / |g|)
    kCap,         ///< dt_max_s
    kRuleCount
  };
  /// Name of a rule ("cfl", "step_length", ...), for reports and JSON keys.
  static const char* ruleName(int rule);

  long steps = 0;
  /// Wall time, s: neighbour_s = kWallsAndNeighbours; correction_s = kCorrectionsAndFreeSurface
  /// and kContactAndRheology; viscosity_s = kPredictor; pressure_s = kPressure; rest_s = the
  /// phases from kCorrector on; total_s = all.
  double neighbour_s = 0, correction_s = 0, viscosity_s = 0, pressure_s = 0, rest_s = 0,
         total_s = 0;
  long pressure_iterations = 0, viscosity_iterations = 0;
  long pressure_nonconverged = 0, viscosity_nonconverged = 0;
  int last_pressure_iterations = 0, last_viscosity_iterations = 0;
  double last_pressure_error = 0, last_viscosity_error = 0;
  long neighbour_recounts = 0;        ///< searches that counted first (NeighbourLists::recounted)
  long neighbour_moved_rows = 0;      ///< rows that outgrew their slack (NeighbourLists::movedRows)
  long fibre_iterations = 0;          ///< passes of the fibre constraint, summed over the steps
  int fibre_max_iterations = 0;       ///< the most in one step
  long fibre_nonconverged = 0;        ///< steps after which a fibre did not hold
  long fibre_wall_moves = 0;          ///< fibres moved out of a wall (fibre-steps)
  double fibre_max_length_error = 0;  ///< largest |L - L0| / L0 after a step
  long clamps = 0;                    ///< wall safeguard activations (particle-steps)
  long limited = 0;              ///< pressure-correction safeguard activations (particle-steps)
  std::size_t wall_dummies = 0;  ///< dummy particles of the last step
  double mean_neighbours = 0;    ///< of the last step
  std::size_t surface_particles = 0;
  std::array<double, kPhaseCount> phase_s{};  ///< wall time of each phase, s
  std::array<long, kRuleCount> dt_limits{};   ///< steps whose time step each rule set
};

class Solver {
 public:
  Solver(const SolverParams& params, Particles fluid, std::vector<std::unique_ptr<Wall>> walls,
         double startTime_s = 0.0);
  ~Solver();

  /// Advances one time step.
  void step();

  double time_s() const { return time_; }
  double dt_s() const { return dt_; }
  const Particles& particles() const { return P_; }
  Particles& particles() { return P_; }
  const SolverStats& stats() const { return stats_; }
  const SolverParams& params() const { return params_; }
  const StepData& stepData() const { return d_; }
  /// The last step's pressure and viscous solvers (their operators, e.g. for bench/).
  const PressureSolver_ShaoLo2003& pressureSolver() const { return pressure_; }
  const ViscositySolver& viscositySolver() const { return *viscosity_; }
  const Kernel_CubicSpline& kernel() const { return kernel_; }
  Wall& wall(std::size_t i) { return *walls_[i]; }
  std::size_t wallCount() const { return walls_.size(); }
  double maxSpeed_m_s() const;
  /// Changes the body-force coefficient a3 and the cap dt_max of [5.31] from the next step
  /// on (a scene's schedule, e.g. the slow spreading after a slump's cone is gone).
  void setTimeStepCaps(double a3, double dtMax_s);
  /// Changes the thin-part rule of [5.31] from the next step on: particles with fewer than
  /// `neighbours` fluid neighbours move up to a1 r0 per step (SolverParams::isolated_neighbours,
  /// a1_isolated).
  void setIsolatedRule(int neighbours, double a1);
  /// Takes the particles with remove[i] != 0 out of the flow (e.g. the material that
  /// leaves with the lifted cone); returns how many. The next step rebuilds every list.
  std::size_t removeParticles(const std::vector<std::uint8_t>& remove);
  /// Mean kernel sum over the fluid particles with neither free surface nor wall in their
  /// support, last step, and their number (a thin layer has none: no check then).
  /// The fibres' end indices (FibreConstraint_Shake::ends), in the order of their numbers.
  const std::vector<std::array<int, 2>>& fibreEnds() const { return fibres_.ends(); }
  double meanInteriorKernelSum() const { return meanInteriorS_; }
  std::size_t interiorCount() const { return interiorCount_; }
  /// Reference kernel sum S_ref of a full lattice neighbourhood.
  double kernelSumRef() const { return d_.kernelSumRef; }

  /// Writes what the next step reads, at a step boundary: the particles, the time and time
  /// step, the statistics, the parameters a scene may change (the time-step caps and the
  /// thin-part rule) and the last step's fluid-neighbour counts (the time-step rule reads
  /// them). Everything else a step uses is rebuilt by the step from these.
  void saveState(StateWriter& w) const;
  /// Restores what saveState wrote into a solver built from the same parameters and walls;
  /// the walls are moved to the restored time.
  void loadState(StateReader& r);

 private:
  // The phases of step(), in order (SolverStats::Phase).
  void wallsAndNeighbours();
  void correctionsAndFreeSurface();
  void wallContactAndRheology();
  void predictor();
  void pressureSolve();
  void corrector();
  void pressureUpdate();
  void shiftingAndAdvection();
  void fibreConstraints();
  void timeStep();

  // Parts of the phases, per fluid particle a (ia = a as an index).
  void findWallContacts(std::size_t ia, double contactDist_m);
  Vec3 oldPressureAcceleration(int a, const Vec3& A1, double A0) const;
  void compressionCheck();
  Vec3 pressureCorrection(int a, bool& limited) const;
  void noInflowAtContactWalls(std::size_t ia, Vec3& v) const;
  int advect(std::size_t ia, double clampDist_m);
  void recordSolverStats();

  void reorder();
  void relativeDensities();
  /// The time step [5.31]; rule (if not null): the rule that set it (SolverStats::TimeStepRule).
  double computeDt(int* rule = nullptr) const;
  /// saveState's and loadState's one list of the state (Archive: StateWriter or StateReader).
  template <class Archive, class Self>
  static void visitState(Archive& a, Self& s);

  SolverParams params_;
  Particles P_;
  std::vector<std::unique_ptr<Wall>> walls_;
  std::vector<const Wall*> wallPtrs_;
  Kernel_CubicSpline kernel_;
  Rheology_Papanastasiou1987 rheology_;
  std::unique_ptr<ViscositySolver> viscosity_;
  std::unique_ptr<ShiftingMethod> shifting_;
  PressureSolver_ShaoLo2003 pressure_;
  FibreConstraint_Shake fibres_;
  NeighbourGrid grid_;
  StepData d_;
  SolverStats stats_;
  double time_ = 0.0, dt_ = 0.0;
  double meanInteriorS_ = 0.0;
  std::size_t interiorCount_ = 0;
  std::vector<Vec3> vStar_, dr_;
  std::vector<double> dP_;
};

/// Layers of wall dummies needed: a particle kept clamp_fraction r0 off the wall must find
/// the wall filled to one kernel support (2h) below it.
inline int wallLayersNeeded(const SolverParams& p) {
  constexpr double kRounding = 1e-9;  // a need of a whole number of layers up to rounding
  const double need = 2.0 * p.h_over_spacing - p.clamp_fraction - 0.5;
  return std::max(1, static_cast<int>(std::ceil(need - kRounding)));
}

/// Kernel sum of a full simple-cubic lattice neighbourhood (self included).
double latticeKernelSum(const Kernel_CubicSpline& kernel, double spacing_m);

}  // namespace sccmix::sim
