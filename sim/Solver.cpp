#include "sim/Solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "sim/Correction_BonetLok1999.h"
#include "sim/FreeSurface_LeeEtAl2008.h"
#include "sim/Methods.h"

namespace sccmix::sim {

namespace {
using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

/// Particles per chunk of the dynamically scheduled pair loops. A particle's work is its
/// neighbour count (full supports at the bottom of the cell order, surfaces at the top);
/// its result does not depend on which thread computes it
/// (LBox.SameResultToTheBitOnOneAndTwoThreads).
constexpr int kPairChunk = 512;

/// Time points at the start of a step and at the end of each of its phases.
class PhaseClock {
 public:
  PhaseClock() { mark_[0] = Clock::now(); }
  /// Ends `phase` (phases end in their order).
  void lap(int phase) { mark_[static_cast<std::size_t>(phase) + 1] = Clock::now(); }
  /// Wall time from the start of phase `first` to the end of phase `last`, s.
  double span(int first, int last) const {
    return seconds(mark_[static_cast<std::size_t>(first)],
                   mark_[static_cast<std::size_t>(last) + 1]);
  }

 private:
  std::array<Clock::time_point, SolverStats::kPhaseCount + 1> mark_;
};

void addTimes(const PhaseClock& clock, SolverStats& s) {
  using S = SolverStats;
  for (int i = 0; i < S::kPhaseCount; ++i)
    s.phase_s[static_cast<std::size_t>(i)] += clock.span(i, i);
  s.neighbour_s += clock.span(S::kWallsAndNeighbours, S::kWallsAndNeighbours);
  s.correction_s += clock.span(S::kCorrectionsAndFreeSurface, S::kContactAndRheology);
  s.viscosity_s += clock.span(S::kPredictor, S::kPredictor);
  s.pressure_s += clock.span(S::kPressure, S::kPressure);
  s.rest_s += clock.span(S::kCorrector, S::kTimeStep);
  s.total_s += clock.span(S::kWallsAndNeighbours, S::kTimeStep);
}

/// Sums over the fluid neighbours of one particle a (raw, uncorrected):
/// B = sum V (v_b - v_a) (x) grad W, c0 = sum V (v_b - v_a) W (the velocity gradient),
/// A1 = sum V (P_b - P_a) grad W, A0 = sum V (P_b - P_a) W (the old pressure gradient),
/// near: a on the free surface or with a free-surface neighbour.
struct FluidPairSums {
  Mat3 B = Mat3::Zero();
  Vec3 c0 = Vec3::Zero();
  Vec3 A1 = Vec3::Zero();
  double A0 = 0;
  std::uint8_t near = 0;
};

FluidPairSums fluidPairSums(const StepData& d, const Particles& P, int a) {
  const std::size_t ia = static_cast<std::size_t>(a);
  const double V = P.volume_m3;
  const NeighbourRow row = d.nl.row(a);
  FluidPairSums s;
  s.near = d.surface[ia];
  const double pa = P.p[ia];
  OuterSum B;
  for (int k = 0; k < row.fluid(); ++k) {
    const std::size_t jb = static_cast<std::size_t>(row.j(k));
    const Vec3 g = row.grad(k);
    const Vec3 dv = P.v[jb] - P.v[ia];
    B.add(V * dv, g);
    s.c0 += V * row.W(k) * dv;
    const double dp = P.p[jb] - pa;
    s.A1 += V * dp * g;
    s.A0 += V * dp * row.W(k);
    s.near |= d.surface[jb];
  }
  s.B = B.matrix();
  return s;
}
}  // namespace

const char* SolverStats::phaseName(int phase) {
  static const char* const kNames[kPhaseCount] = {"walls and neighbours",
                                                  "corrections and free surface",
                                                  "wall contact and rheology",
                                                  "predictor",
                                                  "pressure",
                                                  "corrector",
                                                  "pressure update",
                                                  "shifting and advection",
                                                  "fibre constraints",
                                                  "time step"};
  return phase >= 0 && phase < kPhaseCount ? kNames[phase] : "unknown";
}

const char* SolverStats::ruleName(int rule) {
  static const char* const kNames[kRuleCount] = {"cfl",     "step_length", "thin_part",
                                                 "viscous", "body_force",  "cap"};
  return rule >= 0 && rule < kRuleCount ? kNames[rule] : "unknown";
}

double latticeKernelSum(const Kernel_CubicSpline& kernel, double spacing_m) {
  const int R = static_cast<int>(std::ceil(kernel.support() / spacing_m)) + 1;
  const double V = spacing_m * spacing_m * spacing_m;
  double S = 0;
  for (int i = -R; i <= R; ++i)
    for (int j = -R; j <= R; ++j)
      for (int k = -R; k <= R; ++k)
        S += V * kernel.W(spacing_m * std::sqrt(static_cast<double>(i * i + j * j + k * k)));
  return S;
}

Solver::Solver(const SolverParams& params, Particles fluid,
               std::vector<std::unique_ptr<Wall>> walls, double startTime_s)
    : params_(params),
      P_(std::move(fluid)),
      walls_(std::move(walls)),
      kernel_(params.h_over_spacing * params.spacing_m),
      rheology_(params.plastic_viscosity_pa_s, params.yield_stress_pa, params.papanastasiou_m_s,
                params.eta_max_pa_s),
      viscosity_(makeViscositySolver(params.viscosity)),
      time_(startTime_s) {
  if (params.viscous_warm_start && !params.viscous.tolerance_relative_to_viscous_force)
    throw std::invalid_argument(
        "viscous_warm_start needs viscous.tolerance_relative_to_viscous_force");
  shifting_ =
      makeShifting(params.shifting, params.shifting_coefficient, params.shifting_max_fraction);
  if (P_.volume_m3 <= 0) throw std::invalid_argument("particle volume must be positive");
  for (auto& w : walls_) wallPtrs_.push_back(w.get());
  P_.dp.resize(P_.size(), 0.0);
  P_.aVisc.resize(P_.size(), Vec3::Zero());
  viscosity_->settings = params.viscous;
  pressure_.settings = params.pressure;
  d_.volume_m3 = P_.volume_m3;
  d_.density_kg_m3 = params.density_kg_m3;
  d_.spacing_m = params.spacing_m;
  d_.gravity = params.gravity_m_s2;
  d_.walls = &wallPtrs_;
  d_.kernelSumRef = latticeKernelSum(kernel_, std::cbrt(P_.volume_m3));
  for (std::size_t i = 0; i < P_.size(); ++i) P_.eta[i] = params.plastic_viscosity_pa_s;
  if (!P_.rho.empty()) {
    if (P_.rho.size() != P_.size()) throw std::invalid_argument("one density per particle");
    for (double r : P_.rho)
      if (!(r > 0 && std::isfinite(r))) throw std::invalid_argument("densities must be positive");
  }
  fibres_.settings = params.fibres;
  fibres_.bind(P_);
  if (!fibres_.empty() && !(params.fibres.length_m > 0))
    throw std::invalid_argument("fibres need a length");
  for (auto& w : walls_) w->advance(time_);
  dt_ = computeDt();
}

Solver::~Solver() = default;

double Solver::maxSpeed_m_s() const {
  double vmax = 0;
  for (const Vec3& v : P_.v) vmax = std::max(vmax, v.squaredNorm());
  return std::sqrt(vmax);
}

template <class Archive, class Self>
void Solver::visitState(Archive& a, Self& s) {
  for (auto* v : {&s.P_.x, &s.P_.v, &s.P_.aVisc}) a.io(*v);
  for (auto* v : {&s.P_.p, &s.P_.dp, &s.P_.eta}) a.io(*v);
  a.io(s.P_.surface);
  a.io(s.P_.tag);
  a.io(s.P_.id);
  a.io(s.P_.rho);
  a.io(s.P_.kind);
  a.io(s.P_.fibre);
  a.io(s.P_.volume_m3);
  a.io(s.time_);
  a.io(s.dt_);
  a.io(s.stats_);
  a.io(s.params_.a3);
  a.io(s.params_.dt_max_s);
  a.io(s.params_.isolated_neighbours);
  a.io(s.params_.a1_isolated);
  a.io(s.meanInteriorS_);
  a.io(s.interiorCount_);
  a.io(s.d_.nl.count);
  a.io(s.d_.nl.countFluid);
}

void Solver::saveState(StateWriter& w) const {
  visitState(w, *this);
}

void Solver::loadState(StateReader& r) {
  visitState(r, *this);
  const std::size_t n = P_.x.size();
  for (std::size_t m : {P_.v.size(), P_.p.size(), P_.dp.size(), P_.eta.size(), P_.aVisc.size(),
                        P_.surface.size(), P_.tag.size(), P_.id.size()})
    if (m != n) throw std::runtime_error("run state damaged (particle arrays of unequal size)");
  if (!d_.nl.countFluid.empty() && d_.nl.countFluid.size() != n)
    throw std::runtime_error("run state damaged (neighbour counts)");
  for (std::size_t m : {P_.rho.size(), P_.kind.size(), P_.fibre.size()})
    if (m != 0 && m != n) throw std::runtime_error("run state damaged (particle kinds)");
  fibres_.bind(P_);
  for (auto& w : walls_) w->advance(time_);
}

void Solver::setTimeStepCaps(double a3, double dtMax_s) {
  if (!(a3 >= 0) || !(dtMax_s > 0)) throw std::invalid_argument("time-step caps must be positive");
  params_.a3 = a3;
  params_.dt_max_s = dtMax_s;
  dt_ = computeDt();
}

void Solver::setIsolatedRule(int neighbours, double a1) {
  if (neighbours < 0 || !(a1 > 0))
    throw std::invalid_argument("drop rule: neighbours >= 0 and a1 > 0");
  params_.isolated_neighbours = neighbours;
  params_.a1_isolated = a1;
  dt_ = computeDt();
}

std::size_t Solver::removeParticles(const std::vector<std::uint8_t>& remove) {
  const std::size_t before = P_.size();
  // a fibre leaves whole: an end that goes takes the other with it
  std::vector<std::uint8_t> mask = remove;
  for (const auto& e : fibres_.ends())
    if (mask[static_cast<std::size_t>(e[0])] || mask[static_cast<std::size_t>(e[1])])
      mask[static_cast<std::size_t>(e[0])] = mask[static_cast<std::size_t>(e[1])] = 1;
  P_.erase(mask);
  fibres_.bind(P_);
  // the last step's lists refer to the old indices
  d_.nl.count.clear();
  d_.nl.countFluid.clear();
  dt_ = computeDt();
  return before - P_.size();
}

double Solver::computeDt(int* rule) const {
  // Thin parts (fewer than isolated_neighbours fluid neighbours: droplets, e.g. dropping off
  // the rising cone, strands and sheets a few spacings thick) lie on the free surface, where
  // P = 0: no pressure couples them, only gravity and the implicit viscous terms, which hold at
  // any step. They may move up to a1_isolated r0 per step instead of a1 r0 (and
  // max_step_length_m), so that a few of them in free fall do not set the time step of the
  // whole flow; the bound is the neighbour lists' (a thin particle coming from outside the
  // support of a slow one stays (2 h / r0 - a1_isolated) r0 clear of it after the step).
  double vmax = 0, vIso = 0;
  const bool haveCounts = d_.nl.countFluid.size() == P_.size();
  for (std::size_t i = 0; i < P_.size(); ++i) {
    const double v2 = P_.v[i].squaredNorm();
    if (haveCounts && d_.nl.countFluid[i] < params_.isolated_neighbours)
      vIso = std::max(vIso, v2);
    else
      vmax = std::max(vmax, v2);
  }
  vmax = std::sqrt(vmax);
  vIso = std::sqrt(vIso);
  for (const auto& w : walls_) vmax = std::max(vmax, w->velocity().norm());
  const double r0 = params_.spacing_m;
  double dt = params_.dt_max_s;
  int by = SolverStats::kCap;
  auto limit = [&](double candidate, int r) {
    if (candidate < dt) {
      dt = candidate;
      by = r;
    }
  };
  if (vmax > 0) limit(params_.a1 * r0 / vmax, SolverStats::kCfl);
  if (vmax > 0 && params_.max_step_length_m > 0)
    limit(params_.max_step_length_m / vmax, SolverStats::kStepLength);
  if (vIso > 0) limit(params_.a1_isolated * r0 / vIso, SolverStats::kThinPart);
  if (params_.a2 > 0)
    limit(params_.a2 * r0 * r0 * params_.density_kg_m3 / params_.plastic_viscosity_pa_s,
          SolverStats::kViscous);
  const double g = params_.gravity_m_s2.norm();
  if (g > 0 && params_.a3 > 0)
    limit(params_.a3 * std::sqrt(kernel_.h() / g), SolverStats::kBodyForce);
  if (rule) *rule = by;
  return dt;
}

void Solver::reorder() {
  const std::size_t n = P_.size();
  if (n == 0) return;
  Vec3 lo = P_.x[0], hi = P_.x[0];
  for (const Vec3& x : P_.x) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  const double c = kernel_.support();
  const long nx = static_cast<long>((hi.x() - lo.x()) / c) + 1;
  const long ny = static_cast<long>((hi.y() - lo.y()) / c) + 1;
  std::vector<long> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 q = (P_.x[i] - lo) / c;
    key[i] =
        (static_cast<long>(q.z()) * ny + static_cast<long>(q.y())) * nx + static_cast<long>(q.x());
  }
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return key[static_cast<std::size_t>(a)] < key[static_cast<std::size_t>(b)];
  });
  P_.permute(order);
  fibres_.bind(P_);
  // the last search's counts follow their particles: the next search lays its rows out by them
  for (std::vector<int>* counts : {&d_.nl.count, &d_.nl.countFluid}) {
    if (counts->size() != n) continue;
    std::vector<int> b(n);
    for (std::size_t i = 0; i < n; ++i) b[i] = (*counts)[static_cast<std::size_t>(order[i])];
    counts->swap(b);
  }
}

// One projection step (thesis Ch. 5), each phase timed (SolverStats::phase_s).
void Solver::step() {
  using S = SolverStats;
  PhaseClock clock;
  // clang-format off
  wallsAndNeighbours();         clock.lap(S::kWallsAndNeighbours);
  correctionsAndFreeSurface();  clock.lap(S::kCorrectionsAndFreeSurface);  // [B.28-B.32]
  wallContactAndRheology();     clock.lap(S::kContactAndRheology);         // [5.12-5.15]
  predictor();                  clock.lap(S::kPredictor);                  // [5.23]
  pressureSolve();              clock.lap(S::kPressure);                   // [5.29]
  corrector();                  clock.lap(S::kCorrector);                  // [5.26]
  pressureUpdate();             clock.lap(S::kPressureUpdate);
  shiftingAndAdvection();       clock.lap(S::kShiftingAndAdvection);       // [5.30]
  fibreConstraints();           clock.lap(S::kFibres);
  timeStep();                   clock.lap(S::kTimeStep);                   // [5.31]
  // clang-format on
  addTimes(clock, stats_);
  recordSolverStats();
}

// Walls at t_n, their dummies, and the pair lists of the fluid over fluid and dummies.
void Solver::wallsAndNeighbours() {
  if (params_.reorder_every > 0 && stats_.steps % params_.reorder_every == 0) reorder();
  const int n = static_cast<int>(P_.size());
  d_.dt_s = dt_;
  d_.nF = n;
  relativeDensities();
  for (auto& w : walls_) w->advance(time_);
  d_.dummies.clear();
  for (std::size_t i = 0; i < walls_.size(); ++i)
    walls_[i]->appendDummies(P_.x, kernel_.support(), static_cast<int>(i), d_.dummies);
  d_.xAll.resize(static_cast<std::size_t>(n) + d_.dummies.x.size());
  std::copy(P_.x.begin(), P_.x.end(), d_.xAll.begin());
  std::copy(d_.dummies.x.begin(), d_.dummies.x.end(), d_.xAll.begin() + n);
  d_.nAll = static_cast<int>(d_.xAll.size());
  grid_.build(d_.xAll, kernel_.support(), params_.domain);
  grid_.findNeighbours(d_.xAll, n, n, kernel_, d_.nl);
  if (d_.nl.recounted) ++stats_.neighbour_recounts;
  stats_.neighbour_moved_rows += d_.nl.movedRows;
}

// rho_a / rho_ref of every particle (StepData::rhoRel), none when all have rho_ref.
void Solver::relativeDensities() {
  d_.rhoRel.clear();
  const double ref = params_.density_kg_m3;
  bool uniform = true;
  for (double r : P_.rho) uniform = uniform && r == ref;
  if (uniform) return;
  d_.rhoRel.resize(P_.size());
  for (std::size_t i = 0; i < P_.size(); ++i) d_.rhoRel[i] = P_.rho[i] / ref;
}

// Bonet-Lok corrections [B.28-B.32] and the free surface (P = 0, the Dirichlet part of [5.29]).
void Solver::correctionsAndFreeSurface() {
  const int n = d_.nF;
  const double w0 = kernel_.W(0.0);
  Correction_BonetLok1999::computeBoth(d_.nl, n, P_.volume_m3, w0, d_.corrAll, d_.corrFluid);
  FreeSurface_LeeEtAl2008(params_.surface_threshold).detect(d_);
  std::size_t nsurf = 0;
  for (int a = 0; a < n; ++a) {
    P_.surface[static_cast<std::size_t>(a)] = d_.surface[static_cast<std::size_t>(a)];
    if (d_.surface[static_cast<std::size_t>(a)]) {
      ++nsurf;
      P_.p[static_cast<std::size_t>(a)] = 0.0;  // P = 0 on the free surface
    }
  }
  stats_.surface_particles = nsurf;
}

// Wall contact, eta_eff [5.12-5.15], near-surface flag and grad P_n: one pass over the pairs.
void Solver::wallContactAndRheology() {
  const int n = d_.nF;
  d_.contact.assign(static_cast<std::size_t>(n), StepData::ContactInfo{});
  d_.nWalls = static_cast<int>(walls_.size());
  d_.wallDistance.resize(static_cast<std::size_t>(n) * walls_.size());
  d_.nearSurface.assign(static_cast<std::size_t>(n), 0);
  d_.accel.resize(static_cast<std::size_t>(n));
  const double contactDist = params_.contact_fraction * params_.spacing_m;
  // One pass over the fluid neighbours for wall contact, rheology, the near-surface flag and
  // the incremental projection's old pressure gradient (each pass streams the whole list).
#pragma omp parallel for schedule(dynamic, kPairChunk)
  for (int a = 0; a < n; ++a) {
    const std::size_t ia = static_cast<std::size_t>(a);
    findWallContacts(ia, contactDist);
    // velocity gradient (fluid neighbours, corrected) -> shear rate -> eta_eff [5.12-5.15]
    const FluidPairSums s = fluidPairSums(d_, P_, a);
    const Mat3 G = Correction_BonetLok1999::gradient(d_.corrFluid, a, s.B, s.c0);
    const Mat3 D = 0.5 * (G + G.transpose());
    const double gdot = std::sqrt(2.0 * D.squaredNorm());
    P_.eta[ia] = rheology_.effectiveViscosity(gdot);
    d_.nearSurface[ia] = s.near;
    d_.accel[ia] = params_.incremental_projection ? oldPressureAcceleration(a, s.A1, s.A0)
                                                  : Vec3(Vec3::Zero());
  }
  compressionCheck();
}

// The walls within contact distance of particle ia (at most ContactInfo::kMaxWalls), and its
// distance from every wall.
void Solver::findWallContacts(std::size_t ia, double contactDist_m) {
  StepData::ContactInfo& c = d_.contact[ia];
  int q = 0;
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const double sd = walls_[w]->signedDistance(P_.x[ia]);
    d_.wallDistance[ia * walls_.size() + w] = sd;
    const double layer = walls_[w]->contact().friction_layer_m;
    if (sd < std::max(contactDist_m, layer) && q < StepData::ContactInfo::kMaxWalls) {
      c.wall[q] = static_cast<int>(w);
      c.n[q] = walls_[w]->normal(P_.x[ia]);
      ++q;
    }
  }
}

// Incremental projection: the predictor carries -grad P_n / rho (fluid neighbours,
// corrected), the PPE solves for the increment dP = P_(n+1) - P_n.
Vec3 Solver::oldPressureAcceleration(int a, const Vec3& A1, double A0) const {
  const std::size_t ia = static_cast<std::size_t>(a);
  const double rho = d_.rho(a);
  const double r0 = params_.spacing_m;
  const double dt = dt_;
  Vec3 acc = -Correction_BonetLok1999::gradient(d_.corrFluid, a, A1, A0) / rho;
  // same safeguard as the corrector: at most max_pressure_shift r0 per step
  const double aMax = params_.max_pressure_shift * r0 / (dt * dt);
  const double an = acc.norm();
  if (an > aMax) acc *= aMax / an;
  // isolated particles (incomplete, uncorrected neighbourhoods) take no old pressure
  if (d_.surface[ia] && d_.nl.countFluid[ia] < params_.old_pressure_min_neighbours)
    acc = Vec3::Zero();
  return acc;
}

// Compression check: mean kernel sum of the particles whose support holds neither free
// surface nor wall (a full fluid neighbourhood, so a change of S is a change of spacing).
void Solver::compressionCheck() {
  double sSum = 0;
  std::size_t sCount = 0;
  for (int a = 0; a < d_.nF; ++a) {
    const std::size_t ia = static_cast<std::size_t>(a);
    if (d_.nearSurface[ia] || d_.nl.count[ia] != d_.nl.countFluid[ia]) continue;
    sSum += d_.corrAll.S[ia];
    ++sCount;
  }
  meanInteriorS_ = sCount ? sSum / static_cast<double>(sCount) : 0.0;
  interiorCount_ = sCount;
}

// Predictor [5.23]: v* from the implicit viscous solve.
void Solver::predictor() {
  const int n = d_.nF;
  const double dt = dt_;
  // warm start from the last step's viscous acceleration; v* - v_n = dt (g + accel +
  // div tau / rho) gives the next one
  d_.viscousAccelGuess = params_.viscous_warm_start ? &P_.aVisc : nullptr;
  viscosity_->predict(d_, P_.eta, P_.v, vStar_);
  if (params_.viscous_warm_start) {
#pragma omp parallel for schedule(static)
    for (int a = 0; a < n; ++a) {
      const std::size_t ia = static_cast<std::size_t>(a);
      P_.aVisc[ia] = (vStar_[ia] - P_.v[ia]) / dt - d_.gravity - d_.accel[ia];
    }
  }
}

// Pressure Poisson equation [5.29] for the increment dP (for P without incremental projection).
void Solver::pressureSolve() {
  // warm start: the last step's solution
  dP_ = params_.incremental_projection ? P_.dp : P_.p;
  dP_.resize(static_cast<std::size_t>(d_.nF), 0.0);
  pressure_.solve(d_, vStar_, dP_);
  if (params_.incremental_projection) P_.dp = dP_;
}

// Corrector [5.26]: v = v* - dt grad dP / rho (corrected gradient, walls P_w = P_a + dP_aw).
void Solver::corrector() {
  const int n = d_.nF;
  long limited = 0;
#pragma omp parallel for schedule(dynamic, kPairChunk) reduction(+ : limited)
  for (int a = 0; a < n; ++a) {
    const std::size_t ia = static_cast<std::size_t>(a);
    bool wasLimited = false;
    Vec3 v = vStar_[ia] + pressureCorrection(a, wasLimited);
    if (wasLimited) ++limited;
    if (d_.surface[ia]) noInflowAtContactWalls(ia, v);
    P_.v[ia] = v;
  }
  stats_.limited += limited;
}

// -dt grad dP / rho of particle a, at most max_pressure_shift r0 / dt (limited: capped).
Vec3 Solver::pressureCorrection(int a, bool& limited) const {
  const std::size_t ia = static_cast<std::size_t>(a);
  const double V = P_.volume_m3;
  const double rho = d_.rho(a);
  const double dt = dt_;
  const double r0 = params_.spacing_m;
  const NeighbourRow row = d_.nl.row(a);
  // the sums in scalars, fluid then wall neighbours (the entries' order): a Vec3 carried
  // across the two kinds of entry is kept on the stack, each addition a store and a load
  double A1x = 0, A1y = 0, A1z = 0, A0 = 0;
  auto add = [&](double dp, const Vec3& r, int k) {
    const Vec3 g = row.grad(r, k);
    const double Vdp = V * dp;
    A1x += Vdp * g[0];
    A1y += Vdp * g[1];
    A1z += Vdp * g[2];
    A0 += Vdp * row.W(k);
  };
  const double pa = dP_[ia];
  const int nf = row.fluid();
  // free-surface particles: fluid neighbours only (walls act on them kinematically)
  const bool surf = d_.surface[ia] != 0;
  const int nk = surf ? nf : row.size();
  for (int k = 0; k < nf; ++k) add(dP_[static_cast<std::size_t>(row.j(k))] - pa, row.r(k), k);
  for (int k = nf; k < nk; ++k) {
    const Vec3 r = row.r(k);
    add(wallPressureJump(d_, a, vStar_[ia], row.j(k), r), r, k);
  }
  const Vec3 A1(A1x, A1y, A1z);
  const Vec3 gradP = Correction_BonetLok1999::gradient(surf ? d_.corrFluid : d_.corrAll, a, A1, A0);
  Vec3 dv = -dt / rho * gradP;
  // safeguard: the pressure correction may not move a particle by more than
  // max_pressure_shift r0 in one step (counted in SolverStats::limited)
  const double dvMax = params_.max_pressure_shift * r0 / dt;
  const double dvn = dv.norm();
  if (dvn > dvMax) {
    dv *= dvMax / dvn;
    limited = true;
  }
  return dv;
}

// Free-surface particles touching a wall get no PPE support: no inward normal velocity.
void Solver::noInflowAtContactWalls(std::size_t ia, Vec3& v) const {
  const double contactDist = params_.contact_fraction * params_.spacing_m;
  const StepData::ContactInfo& c = d_.contact[ia];
  for (int q = 0; q < StepData::ContactInfo::kMaxWalls; ++q) {
    if (c.wall[q] < 0) continue;
    const std::size_t wq = static_cast<std::size_t>(c.wall[q]);
    if (d_.wallDistance[ia * walls_.size() + wq] >= contactDist) continue;
    const Vec3 vw = walls_[wq]->velocity();
    const double vn = (v - vw).dot(c.n[q]);
    if (vn < 0) v -= vn * c.n[q];
  }
}

// Pressure update: P_(n+1) = P_n + omega dP (incremental projection), P = 0 on the surface.
void Solver::pressureUpdate() {
  for (int a = 0; a < d_.nF; ++a) {
    const std::size_t ia = static_cast<std::size_t>(a);
    P_.p[ia] = params_.incremental_projection && !d_.surface[ia]
                   ? P_.p[ia] + params_.pressure_accumulation * dP_[ia]
                   : dP_[ia];
  }
}

// Shifting and position update [5.30]: x_(n+1) = x_n + dt v_(n+1) + dr, walls at t_(n+1).
void Solver::shiftingAndAdvection() {
  const int n = d_.nF;
  shifting_->compute(d_, kernel_.h(), P_.v, dr_);
  const double clampDist = params_.clamp_fraction * params_.spacing_m;
  long clamps = 0;
  const double tNext = time_ + dt_;
  fibres_.recordBonds(P_);
  for (auto& w : walls_) w->advance(tNext);
#pragma omp parallel for schedule(static) reduction(+ : clamps)
  for (int a = 0; a < n; ++a) clamps += advect(static_cast<std::size_t>(a), clampDist);
  time_ = tNext;
  stats_.clamps += clamps;
}

// The fibres' lengths and walls after the position update (FibreConstraint_Shake).
void Solver::fibreConstraints() {
  if (fibres_.empty()) return;
  fibres_.apply(P_, wallPtrs_, dt_, params_.clamp_fraction * params_.spacing_m);
  stats_.fibre_iterations += fibres_.iterations();
  stats_.fibre_max_iterations = std::max(stats_.fibre_max_iterations, fibres_.iterations());
  if (!fibres_.converged()) ++stats_.fibre_nonconverged;
  stats_.fibre_wall_moves += fibres_.wallMoves();
  stats_.fibre_max_length_error = std::max(stats_.fibre_max_length_error, fibres_.maxLengthError());
}

// Moves particle ia; safeguard: a particle closer than clampDist_m to a wall is put back to
// that distance and loses its velocity into the wall. Returns the number of such clamps.
int Solver::advect(std::size_t ia, double clampDist_m) {
  int clamps = 0;
  Vec3 x = P_.x[ia] + dt_ * P_.v[ia] + dr_[ia];
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const double sd = walls_[w]->signedDistance(x);
    if (sd < clampDist_m) {
      const Vec3 nw = walls_[w]->normal(x);
      x += (clampDist_m - sd) * nw;
      const double vn = (P_.v[ia] - walls_[w]->velocity()).dot(nw);
      if (vn < 0) P_.v[ia] -= vn * nw;
      ++clamps;
    }
  }
  params_.domain.wrap(x);
  P_.x[ia] = x;
  return clamps;
}

// Time step [5.31] of the next step.
void Solver::timeStep() {
  ++stats_.steps;
  int rule = SolverStats::kCap;
  dt_ = computeDt(&rule);
  ++stats_.dt_limits[static_cast<std::size_t>(rule)];
}

void Solver::recordSolverStats() {
  const int n = d_.nF;
  stats_.pressure_iterations += pressure_.iterations();
  stats_.viscosity_iterations += viscosity_->iterations();
  stats_.last_pressure_iterations = pressure_.iterations();
  stats_.last_viscosity_iterations = viscosity_->iterations();
  stats_.last_pressure_error = pressure_.error();
  stats_.last_viscosity_error = viscosity_->error();
  if (pressure_.info() != Eigen::Success) ++stats_.pressure_nonconverged;
  if (viscosity_->info() != Eigen::Success) ++stats_.viscosity_nonconverged;
  stats_.wall_dummies = d_.dummies.x.size();
  stats_.mean_neighbours = n ? static_cast<double>(d_.nl.totalPairs()) / n : 0.0;
}

}  // namespace sccmix::sim
