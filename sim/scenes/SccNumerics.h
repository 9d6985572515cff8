// The numerics of the self-compacting-concrete scenes (slump flow, J-ring, L-box): the
// solver's defaults (sim/Solver.h) but for the values below, each chosen by a measurement on
// these scenes (docs/validation.md).
#pragma once

#include "sim/Solver.h"

namespace sccmix::sim {

/// SolverParams for the SCC scenes. The material fields keep the solver's defaults: a scene
/// takes its material from its SceneParams::solver (Scene.h).
inline SolverParams sccNumerics() {
  SolverParams s;
  // a1 = 0.75 (-): a particle moves up to 0.75 r0 per step [5.31]; with the density relaxation
  // per second below, the L-box's t400 varies by 2.8 % over a1 = 0.15-1.0.
  s.a1 = 0.75;
  // 4.5 mm (m): nothing but thin parts moves farther per step, whatever the spacing, so that
  // the coarse runs (r0 of 9-12 mm) keep their volume in the cone's collapse.
  s.max_step_length_m = 0.0045;
  // 50 /s: the PPE's density term corrects a fixed share of the density error per second,
  // alpha = min(0.1, 50/s dt), not per step, so that the flow does not follow the step's length.
  s.pressure.density_relaxation_rate_per_s = 50.0;
  // 0.1 (-): the cap of alpha; without it the slump's late 10-20 ms steps pull the thin sheet
  // in and hold the spread back.
  s.pressure.density_relaxation_max = 0.1;
  // Next to the free surface the density term corrects compression only: the cut support's
  // deficient kernel sum is not stretching, and pulling it in peels films off walls as drops.
  s.pressure.one_sided_near_surface = true;
  // 36 neighbours (-), 1.5 r0: thin parts (fewer fluid neighbours than half a full support's
  // 73: sheets, strands, drops) lie on the free surface, held by gravity and the implicit
  // viscous terms only, and may move farther per step; the L-box's drops then do not set its
  // step (half the steps to the level-off).
  s.isolated_neighbours = 36;
  s.a1_isolated = 1.5;
  // a3 = 0.35 (-), dt_max = 10 ms (s): the caps that set the step of the slow flow once the
  // cone is away (under 0.06 m/s); half the steps of the solver's 0.25 and 5 ms, the spread and
  // t500 within 1.5 % of theirs. The viscous step is implicit, so the body-force limit is loose.
  s.a3 = 0.35;
  s.dt_max_s = 0.01;
  // The viscous solve starts from the last step's viscous acceleration, its tolerance relative
  // to the viscous and wall forces (the leading forces at Re < 10): a fifth of the iterations.
  s.viscous_warm_start = true;
  s.viscous.tolerance_relative_to_viscous_force = true;
  return s;
}

}  // namespace sccmix::sim
