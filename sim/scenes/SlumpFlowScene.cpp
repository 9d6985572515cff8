#include "sim/scenes/SlumpFlowScene.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <utility>

#include "sim/ParticleGenerator.h"
#include "sim/measure/Connectivity.h"
#include "sim/scenes/SceneRunner.h"

namespace sccmix::sim {

double coneVolume_m3(const AbramsCone& cone) {
  const double R = 0.5 * cone.bottom_diameter_m, r = 0.5 * cone.top_diameter_m;
  return M_PI / 3.0 * cone.height_m * (R * R + R * r + r * r);
}

std::optional<double> SlumpFlowResult::spreadAt(double t) const {
  for (std::size_t i = 1; i < history.size(); ++i) {
    if (history[i].time_s >= t && history[i - 1].time_s <= t) {
      const double dt = history[i].time_s - history[i - 1].time_s;
      const double f = dt > 0 ? (t - history[i - 1].time_s) / dt : 0.0;
      return history[i - 1].spread_m + f * (history[i].spread_m - history[i - 1].spread_m);
    }
  }
  return std::nullopt;
}

SlumpFlowScene::SlumpFlowScene(const SlumpFlowParams& params) : p_(params) {
  res_.params = p_;
}

SceneSetup SlumpFlowScene::build() {
  const double H = p_.cone.height_m;
  double r1 = 0.5 * p_.cone.bottom_diameter_m, r2 = 0.5 * p_.cone.top_diameter_m;
  if (p_.inverted) std::swap(r1, r2);
  // the fill, from the radii as the cone stands (r1 on the plate); every particle's volume is
  // this over their count
  const double volume = M_PI * H / 3.0 * (r1 * r1 + r1 * r2 + r2 * r2);
  const double Ls = std::hypot(r2 - r1, H);
  const double nr = -H / Ls, nz = (r2 - r1) / Ls;
  RegionSdf sdf = [=](const Vec3& x) {
    const double r = std::hypot(x.x(), x.y());
    return std::min({x.z(), H - x.z(), (r - r1) * nr + x.z() * nz});
  };
  const double rmax = std::max(r1, r2);
  const Vec3 lo(-rmax, -rmax, 0), hi(rmax, rmax, H);
  SceneSetup s;
  s.inclusions = p_.inclusions;
  s.seed = p_.seed;
  s.particles =
      generateFluid(sdf, lo, hi, volume, p_.generation, p_.particles, p_.spacing_m, p_.seed);
  r0_ = std::cbrt(s.particles.volume_m3);
  particles0_ = s.particles.size();
  front_.edge_m = 0.5 * r0_;
  front_.max_height_m = 2.0 * r0_;

  s.solver = p_.solver;
  s.solver.spacing_m = r0_;
  const int layers = wallLayersNeeded(s.solver);
  // the friction layer on the plate only: on the cone it would lift a layer of that thickness
  auto plate = std::make_unique<Wall_Plate>(0.0, r0_, layers);
  const double plateFriction =
      p_.plate_friction_n_s_m >= 0 ? p_.plate_friction_n_s_m : p_.wall_friction_n_s_m;
  if (p_.wall_law == WallLaw::NoSlip)
    plate->setContact({1.0, 0.0, 0.0});
  else if (p_.wall_law == WallLaw::FreeSlip)
    plate->setContact({0.0, 0.0, 0.0});
  else if (p_.wall_law == WallLaw::NavierSlip)
    plate->setContact({0.0, plateFriction, 0.0, true});
  else
    plate->setContact({p_.plate_no_slip_fraction, plateFriction, p_.wall_friction_layer_m});
  auto cone = std::make_unique<Wall_Cone>(r1, r2, H, r0_, layers, p_.lift_speed_m_s, 0.0);
  cone->setContact({0.0, p_.wall_friction_n_s_m});
  if (p_.cone_removal_height_m > 0) cone->setRemovalHeight(p_.cone_removal_height_m);
  cone_ = cone.get();
  s.walls.push_back(std::move(plate));
  s.walls.push_back(std::move(cone));
  if (p_.ring) {
    auto ring = std::make_unique<Wall_Cylinders>(ringBars(), r0_, layers);
    ring->setContact({0.0, p_.wall_friction_n_s_m});
    s.walls.push_back(std::move(ring));
  }
  return s;
}

std::vector<Cylinder> SlumpFlowScene::ringBars() const {
  const JRing& g = *p_.ring;
  if (g.bars <= 0 || g.bar_diameter_m <= 0 || g.bar_height_m <= 0 ||
      g.diameter_m <= g.bar_diameter_m)
    throw std::invalid_argument(
        "J-ring: bar count, diameter, height and ring diameter must be positive, ring wider than "
        "a bar");
  std::vector<Cylinder> bars;
  for (int k = 0; k < g.bars; ++k) {
    const double phi = 2 * M_PI * (k + 0.5) / g.bars;
    Cylinder c{Vec3(0.5 * g.diameter_m * std::cos(phi), 0.5 * g.diameter_m * std::sin(phi), 0.0),
               Vec3::UnitZ(), g.bar_height_m, 0.5 * g.bar_diameter_m};
    c.capped_base = false;  // stands on the plate
    bars.push_back(c);
  }
  return bars;
}

void SlumpFlowScene::afterStep(Solver& solver, double t) {
  if (sRef_ == 0) sRef_ = solver.meanInteriorKernelSum();
  if (cone_->removed() && !res_.cone_removed_s) takeAwayCone(solver, t);
  if (coneClear_ < 0) {
    double zmax = 0;
    for (const Vec3& x : solver.particles().x) zmax = std::max(zmax, x.z());
    if (cone_->bottomZ() > zmax) coneClear_ = t;
  }
}

void SlumpFlowScene::takeAwayCone(Solver& solver, double t) {
  res_.cone_removed_s = t;
  // what hangs on the cone leaves with it: particles not connected to the spread that touch
  // the cone's wall, and what hangs from them; drops in free fall stay
  const auto& x = solver.particles().x;
  const auto loose = notConnectedToGround(x, 1.5 * r0_, r0_);
  std::vector<std::uint8_t> onWall(x.size(), 0);
  for (std::size_t i = 0; i < x.size(); ++i)
    onWall[i] = loose[i] && cone_->innerDistance(x[i]) < 1.5 * r0_;
  const auto onCone = reachableFrom(x, 1.5 * r0_, onWall, loose);
  res_.cone_residue_particles = static_cast<int>(solver.removeParticles(onCone));
  res_.cone_residue_pct = 100.0 * res_.cone_residue_particles / static_cast<double>(particles0_);
  if (coneClear_ < 0) coneClear_ = t;
}

SampleFigures SlumpFlowScene::sample(const Solver& solver, double t) {
  const SpreadMeasure m = measureSpread(solver.particles(), front_);
  SpreadSample s;
  s.time_s = t;
  s.spread_m = m.spread_m;
  s.diameter_x_m = m.diameter_x_m;
  s.diameter_y_m = m.diameter_y_m;
  s.max_speed_m_s = solver.maxSpeed_m_s();
  // the volume (compression) check while enough particles have a full neighbourhood
  const double S = solver.meanInteriorKernelSum();
  const std::size_t minInterior = std::max<std::size_t>(20, solver.particles().size() / 50);
  s.volume_error = std::numeric_limits<double>::quiet_NaN();
  if (S > 0 && sRef_ > 0 && solver.interiorCount() >= minInterior) {
    s.volume_error = sRef_ / S - 1.0;
    res_.max_volume_error_pct =
        std::max(res_.max_volume_error_pct, 100.0 * std::abs(s.volume_error));
    res_.volume_error_pct = 100.0 * s.volume_error;
    res_.volume_error_time_s = t;
  }
  res_.history.push_back(s);
  spreadSeries_.push_back({t, m.spread_m});
  return {m.spread_m, s.max_speed_m_s};
}

void SlumpFlowScene::schedule(Solver& solver, double t) {
  if (p_.late_front_speed_m_s > 0 && res_.cone_removed_s && !res_.late_step_from_s &&
      t >= *res_.cone_removed_s + p_.late_window_s) {
    const auto slope = trailingSlope(spreadSeries_, spreadSeries_.size() - 1, p_.late_window_s);
    if (slope && 0.5 * *slope < p_.late_front_speed_m_s) {
      solver.setTimeStepCaps(p_.late_a3, p_.late_dt_max_s);
      res_.late_step_from_s = t;
    }
  }
}

bool SlumpFlowScene::done(const Solver& /*solver*/, double t) {
  if (p_.end_spread_m > 0 && !spreadSeries_.empty() &&
      spreadSeries_.back().value >= p_.end_spread_m)
    return true;
  if (coneClear_ < 0 || res_.stopped) return false;
  if (!stoppedAt(spreadSeries_, spreadSeries_.size() - 1, p_.stop_front_speed_m_s, p_.stop_window_s,
                 coneClear_))
    return false;
  res_.stopped = true;
  res_.stop_time_s = t;
  res_.final_spread_m = spreadSeries_.back().value;
  return true;
}

void SlumpFlowScene::finish(const Solver& solver) {
  res_.t500_s = firstCrossing(spreadSeries_, kT500Spread_m);
  res_.spread_m = measureSpread(solver.particles(), front_).spread_m;
  res_.max_speed_m_s = solver.maxSpeed_m_s();
  res_.height_profile = heightProfile(solver.particles(), 2.0 * r0_, 0.5 * r0_);
  if (p_.ring) res_.jring = ringHeights(solver.particles());
  if (hasAggregates(solver.particles())) res_.segregation = segregation(solver.particles());
}

SegregationMeasure SlumpFlowScene::segregation(const Particles& P) const {
  const double R = 0.5 * std::max(res_.spread_m, 2 * r0_);
  // everything beyond the front belongs to the outermost region
  const double far = std::numeric_limits<double>::max();
  if (p_.ring) {
    const double inner = 0.5 * (p_.ring->diameter_m - p_.ring->bar_diameter_m);
    return measureRadial(P, 0, 0, {0, inner, far}, {"inside ring", "outside ring"}, r0_);
  }
  return measureRadial(P, 0, 0, {0, R / 3, 2 * R / 3, far}, {"centre", "middle", "rim"}, r0_);
}

JRingMeasure SlumpFlowScene::ringHeights(const Particles& P) const {
  // the surface's heights over discs of 2 r0 radius (the 3rd highest particle + r0/2)
  const JRing& g = *p_.ring;
  JRingMeasure jr;
  const double R = 0.5 * g.diameter_m + 0.5 * g.bar_diameter_m + g.outside_offset_m;
  jr.centre_height_m = surfaceHeightAt(P, 0.0, 0.0, 2.0 * r0_, 0.5 * r0_);
  const double px[4] = {R, -R, 0, 0}, py[4] = {0, 0, R, -R};
  double mean = 0;
  for (int q = 0; q < 4; ++q) {
    jr.outside_height_m[q] = surfaceHeightAt(P, px[q], py[q], 2.0 * r0_, 0.5 * r0_);
    mean += 0.25 * jr.outside_height_m[q];
  }
  jr.blocking_step_m = jr.centre_height_m - mean;
  return jr;
}

template <class Archive, class Self>
void SlumpFlowScene::visitState(Archive& a, Self& s) {
  a.io(s.res_.cone_removed_s);
  a.io(s.res_.cone_residue_particles);
  a.io(s.res_.cone_residue_pct);
  a.io(s.res_.late_step_from_s);
  a.io(s.res_.stopped);
  a.io(s.res_.stop_time_s);
  a.io(s.res_.final_spread_m);
  a.io(s.res_.volume_error_pct);
  a.io(s.res_.volume_error_time_s);
  a.io(s.res_.max_volume_error_pct);
  a.io(s.res_.history);
  a.io(s.spreadSeries_);
  a.io(s.sRef_);
  a.io(s.coneClear_);
}

void SlumpFlowScene::saveState(StateWriter& w) const {
  visitState(w, *this);
}

void SlumpFlowScene::loadState(StateReader& r) {
  visitState(r, *this);
}

SlumpFlowResult runSlumpFlow(const SlumpFlowParams& params, const ProgressCallback& progress,
                             const SnapshotCallback& snapshot, const RunCheckpoints& checkpoints) {
  SlumpFlowScene scene(params);
  return runSceneResult(scene, progress, snapshot, checkpoints);
}

}  // namespace sccmix::sim
