#include "FlowTargetInversion.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "Errors.h"

namespace sccmix::core {

namespace {

constexpr int kGrid = 200;           // viscosities on the sampled range for several targets
constexpr int kBisectionSteps = 60;  // far below any printed digit
constexpr int kGoldenSteps = 80;
constexpr const char* kShortNames[] = {"t500", "t200", "t400", "level-off"};

struct Aim {
  int output;  ///< index as flowOutputNames()
  double target_s;
};

class Misfit {
 public:
  Misfit(const FlowTimeSurrogate& s, std::vector<Aim> aims, double rho, double tau)
      : s_(s), aims_(std::move(aims)), rho_(rho), tau_(tau) {}
  FlowTimePrediction at(double eta) const { return s_.predict(eta, rho_, tau_); }
  double mean(double eta, int k) const { return *predictionMean(at(eta), k); }
  double chi2(double eta) const {
    const FlowTimePrediction p = at(eta);
    double c = 0;
    for (const Aim& a : aims_) {
      const double sd = predictionSd(p, a.output).value_or(a.target_s);
      const double r = (*predictionMean(p, a.output) - a.target_s) / sd;
      c += r * r;
    }
    return c;
  }
  const std::vector<Aim>& aims() const { return aims_; }

 private:
  const FlowTimeSurrogate& s_;
  std::vector<Aim> aims_;
  double rho_, tau_;
};

/// The root of f on [lo, hi] where f(lo) and f(hi) differ in sign (f increasing or not).
template <class F>
double bisect(F&& f, double lo, double hi) {
  const bool rising = f(lo) < f(hi);
  for (int i = 0; i < kBisectionSteps; ++i) {
    const double mid = 0.5 * (lo + hi);
    ((f(mid) < 0) == rising ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

std::vector<Aim> aimsOf(const FlowTimeSurrogate& s, const FlowTarget& t) {
  std::vector<Aim> aims;
  const std::pair<const std::optional<double>*, int> given[] = {
      {&t.t500_s, 0}, {&t.t400_s, 2}, {&t.level_off_s, 3}};
  for (const auto& [v, k] : given) {
    if (!*v) continue;
    const std::string field = std::string("target_") + flowOutputNames()[k];
    if (!(**v > 0) || !std::isfinite(**v))
      throw InputError(field, formatNumber(**v), "must be > 0 s");
    if (!s.fits()[static_cast<std::size_t>(k)].fitted)
      throw InputError(field, formatNumber(**v), "source " + s.source() + " has no such column");
    aims.push_back({k, **v});
  }
  if (aims.empty()) throw InputError("flow target", "none", "give t500, t400 or level-off");
  return aims;
}

/// The one-sigma range around eta where chi2 <= chi2(eta) + 1, on [lo, hi].
void sigmaRange(const Misfit& m, double lo, double hi, FlowTargetViscosity& r) {
  const double limit = r.chi2 + 1;
  auto edge = [&](double end) -> double {
    if (m.chi2(end) <= limit) {
      r.range_clipped = true;
      return end;
    }
    return bisect([&](double e) { return m.chi2(e) - limit; }, r.plastic_viscosity_pa_s, end);
  };
  r.low_pa_s = edge(lo);
  r.high_pa_s = edge(hi);
}

}  // namespace

FlowTargetViscosity viscosityForFlowTarget(const FlowTimeSurrogate& s, const FlowTarget& target,
                                           double rho, double tau) {
  const Misfit m(s, aimsOf(s, target), rho, tau);
  const double lo = s.ranges().min[0], hi = s.ranges().max[0];
  FlowTargetViscosity r;
  if (m.aims().size() == 1) {
    const Aim a = m.aims().front();
    const double tlo = m.mean(lo, a.output), thi = m.mean(hi, a.output);
    if (!(tlo < thi) || !(a.target_s >= tlo && a.target_s <= thi))
      throw InputError(
          std::string("target_") + flowOutputNames()[a.output], formatNumber(a.target_s),
          "outside the " + std::string(kShortNames[a.output]) + " range " + formatNumber(tlo) +
              "-" + formatNumber(thi) + " s of table " + s.source() + " (" + formatNumber(lo) +
              "-" + formatNumber(hi) + " Pa s)");
    r.plastic_viscosity_pa_s =
        bisect([&](double e) { return m.mean(e, a.output) - a.target_s; }, lo, hi);
  } else {
    int best = 0;
    double bestChi2 = m.chi2(lo);
    for (int i = 1; i <= kGrid; ++i) {
      const double c = m.chi2(lo + (hi - lo) * i / kGrid);
      if (c < bestChi2) bestChi2 = c, best = i;
    }
    double a = lo + (hi - lo) * std::max(0, best - 1) / kGrid;
    double b = lo + (hi - lo) * std::min(kGrid, best + 1) / kGrid;
    const double phi = 0.5 * (std::sqrt(5.0) - 1);
    for (int i = 0; i < kGoldenSteps; ++i) {
      const double c = b - phi * (b - a), d = a + phi * (b - a);
      if (m.chi2(c) < m.chi2(d))
        b = d;
      else
        a = c;
    }
    r.plastic_viscosity_pa_s = 0.5 * (a + b);
  }
  r.chi2 = m.chi2(r.plastic_viscosity_pa_s);
  r.predicted = m.at(r.plastic_viscosity_pa_s);
  if (r.predicted.uncertainty_known) sigmaRange(m, lo, hi, r);
  return r;
}

}  // namespace sccmix::core
