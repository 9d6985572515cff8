// Flow-time surrogates: the Gaussian process interpolates its rows, recovers a known smooth
// function on held-out points, its closed-form leave-one-out equals refitting, its sd grows
// away from the rows, and a fit is reproducible; the quadratic surface is exact on quadratic
// data; the monotone wrapper is today's pchip; inputs sampled at one value are dropped and
// flagged; the inverse gives the viscosity of a flow target.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "core/Correlation.h"
#include "core/Errors.h"
#include "core/FlowTargetInversion.h"
#include "core/FlowTimeSurrogate.h"
#include "core/GaussianProcessKernels.h"
#include "core/Surrogate_GaussianProcess.h"
#include "core/Surrogate_Monotone1D.h"
#include "core/Surrogate_Quadratic.h"

namespace {

using namespace sccmix::core;

/// t = a eta^b rho^c exp(d tau) (times in s), smooth and positive.
double knownTime(double eta, double rho, double tau) {
  return 0.05 * std::pow(eta, 0.8) * std::pow(rho / 2400, 1.5) * std::exp(0.02 * tau);
}

/// Curved in the viscosity and the yield stress: no power law.
double curvedTime(double eta, double rho, double tau) {
  return 0.2 * eta * (1 + 0.02 * (eta - 10) * (eta - 10)) * (rho / 2400) * (1 + 0.0004 * tau * tau);
}

/// A table of several families: 5 viscosities x 3 densities x 4 yield stresses.
CorrelationTable gridTable(double (*f)(double, double, double)) {
  CorrelationTable t;
  t.name = "grid";
  for (double rho : {2300.0, 2425.0, 2550.0})
    for (double tau : {5.0, 20.0, 35.0, 50.0})
      for (double eta : {6.0, 8.0, 10.0, 12.0, 14.0}) {
        t.plastic_viscosity_pa_s.push_back(eta);
        t.density_rows_kg_m3.push_back(rho);
        t.yield_stress_rows_pa.push_back(tau);
        t.t500_s.push_back(f(eta, rho, tau));
      }
  return t;
}

/// Deterministic points inside the grid's ranges.
std::vector<FlowInputs> heldOut(int n) {
  std::vector<FlowInputs> q;
  for (int i = 0; i < n; ++i) {
    const double u = std::fmod(0.6180339887 * (i + 1), 1.0),
                 v = std::fmod(0.41421356 * (i + 1), 1.0), w = std::fmod(0.7320508 * (i + 1), 1.0);
    q.push_back({6 + 8 * u, 2300 + 250 * v, 5 + 45 * w});
  }
  return q;
}

TEST(SurrogateGP, InterpolatesItsRowsWithinTheNoise) {
  const auto gp = Surrogate_GaussianProcess(samplesFromTables({thesisMix4Table()}));
  const CorrelationTable t = thesisMix4Table();
  const std::array<const std::vector<double>*, 4> cols = {&t.t500_s, &t.t200_s, &t.t400_s,
                                                          &t.level_off_s};
  for (int k = 0; k < kFlowOutputs; ++k) {
    double noise = 0;
    for (const auto& [name, v] : gp.fits()[k].parameters)
      if (name == "noise_sd_ln_t") noise = v;
    for (std::size_t i = 0; i < t.plastic_viscosity_pa_s.size(); ++i) {
      const auto p = gp.predict(t.plastic_viscosity_pa_s[i], t.density_kg_m3, t.yield_stress_pa);
      const double y = (*cols[k])[i];
      // within 3 noise sd, and the thesis's two-decimal rounding (half a unit of the last digit)
      EXPECT_LE(std::abs(std::log(*predictionMean(p, k) / y)), 3 * noise + 0.005 / y)
          << flowOutputNames()[k] << " row " << i;
      EXPECT_FALSE(p.extrapolated);
    }
  }
}

TEST(SurrogateGP, RecoversAKnownSmoothFunctionOnHeldOutPoints) {
  const FlowTimeSamples s = samplesFromTables({gridTable(knownTime)});
  for (bool linear : {true, false}) {
    SurrogateOptions o;
    o.gp_linear_mean = linear;
    const Surrogate_GaussianProcess gp(s, o);
    double worst = 0;
    for (const auto& q : heldOut(50)) {
      const double t = knownTime(q[0], q[1], q[2]);
      worst = std::max(worst, std::abs(*gp.predict(q[0], q[1], q[2]).t500_s / t - 1));
    }
    // linear mean: the function is linear in (ln eta, ln rho, tau); constant mean: the kernel
    // carries it
    EXPECT_LT(worst, linear ? 1e-3 : 1e-2) << "linear mean " << linear;
  }
}

TEST(SurrogateGP, RecoversACurvedFunctionWithinItsStatedSd) {
  const Surrogate_GaussianProcess gp(samplesFromTables({gridTable(curvedTime)}));
  double worst = 0;
  for (const auto& q : heldOut(50)) {
    const auto p = gp.predict(q[0], q[1], q[2]);
    const double t = curvedTime(q[0], q[1], q[2]);
    worst = std::max(worst, std::abs(*p.t500_s / t - 1));
    EXPECT_LE(std::abs(*p.t500_s - t), 3 * *p.t500_sd_s) << q[0] << " " << q[1] << " " << q[2];
  }
  EXPECT_LT(worst, 0.03);
}

TEST(SurrogateGP, ClosedFormLeaveOneOutEqualsRefitting) {
  for (const auto& t : {thesisMix4Table(), gridTable(knownTime)}) {
    const Surrogate_GaussianProcess gp(samplesFromTables({t}));
    for (int k = 0; k < kFlowOutputs; ++k) {
      if (!gp.fits()[k].fitted) continue;
      const auto refit = gp.leaveOneOutByRefit(k);
      const auto& closed = gp.fits()[k].loo.predicted_s;
      ASSERT_EQ(refit.size(), closed.size());
      for (std::size_t i = 0; i < refit.size(); ++i)
        EXPECT_NEAR(closed[i] / refit[i], 1.0, 1e-7) << t.name << " output " << k << " row " << i;
      EXPECT_TRUE(gp.fits()[k].loo.closed_form);
    }
  }
}

TEST(SurrogateGP, SdGrowsAwayFromTheRows) {
  const Surrogate_GaussianProcess gp(samplesFromTables({thesisMix4Table()}));
  auto sd = [&](double eta) { return *gp.predict(eta, 2454, 200).t500_sd_s; };
  EXPECT_LT(sd(10), sd(11));  // a row, then between rows
  EXPECT_LT(sd(11), sd(17));  // beyond the rows
  EXPECT_LT(sd(17), sd(25));  // further beyond
  EXPECT_TRUE(gp.predict(17, 2454, 200).extrapolated);
}

TEST(SurrogateGP, AFitIsReproducible) {
  const FlowTimeSamples s = samplesFromTables({gridTable(knownTime)});
  const Surrogate_GaussianProcess a(s), b(s);
  for (const auto& q : heldOut(10)) {
    const auto pa = a.predict(q[0], q[1], q[2]), pb = b.predict(q[0], q[1], q[2]);
    EXPECT_EQ(*pa.t500_s, *pb.t500_s);
    EXPECT_EQ(*pa.t500_sd_s, *pb.t500_sd_s);
  }
  EXPECT_EQ(a.hyperparameters(0)->log_length_scales, b.hyperparameters(0)->log_length_scales);
}

/// The grid with four outputs of different shapes (each output its own hyperparameters), each
/// with a little deterministic scatter, as an engine's table has.
CorrelationTable fourOutputTable() {
  CorrelationTable t = gridTable(curvedTime);
  for (std::size_t i = 0; i < t.t500_s.size(); ++i) {
    const double eta = t.plastic_viscosity_pa_s[i], rho = t.density_rows_kg_m3[i],
                 tau = t.yield_stress_rows_pa[i], x = static_cast<double>(i);
    auto scatter = [x](double phase) {  // a hash of the row in [-1, 1]: no pattern over rows
      return 1 + 0.02 * std::fmod(43758.5453 * std::sin(12.9898 * x + 78.233 * phase), 1.0);
    };
    t.t500_s[i] *= scatter(0);
    t.t200_s.push_back(0.3 * knownTime(eta, rho, tau) * scatter(1));
    t.t400_s.push_back(0.1 * curvedTime(eta, rho, 50 - tau) * scatter(2));
    t.level_off_s.push_back(std::pow(eta, 1.3) * std::exp(0.01 * tau) * rho / 2400 * scatter(3));
  }
  return t;
}

/// One output's process computed directly from the formulas of docs/tables.md: the rows'
/// inputs scaled, A = K + g I at the fitted hyperparameters, beta by generalised least
/// squares, s2; at a query the mean h^T beta + k^T alpha and the variance
/// s2 [1 + g - v^T v + u^T (H^T A^-1 H)^-1 u], L v = k by forward substitution.
struct ReferenceGP {
  Eigen::MatrixXd Z, H;
  Eigen::VectorXd y, ell, alpha, beta;
  Eigen::LLT<Eigen::MatrixXd> llt;
  Eigen::MatrixXd hah;
  double g = 0, s2 = 0;
  std::vector<int> dims;
  FlowInputs lo{}, span{};
  bool linear = false;

  ReferenceGP(const CorrelationTable& t, const Surrogate_GaussianProcess& gp, int output,
              bool linearMean) {
    const FlowTimeSamples s = samplesFromTables({t});
    const auto hp = *gp.hyperparameters(output);
    for (int d = 0; d < kFlowInputs; ++d) {
      double a = s.x.front()[d], b = a;  // the input's range over the rows
      for (const auto& x : s.x) {
        a = std::min(a, x[d]);
        b = std::max(b, x[d]);
      }
      if (b - a > 1e-6 * std::max(std::abs(b), 1.0)) dims.push_back(d);
      if (d < 2) {  // viscosity and density on a log scale
        a = std::log(a);
        b = std::log(b);
      }
      lo[d] = a;
      span[d] = b > a ? b - a : 1.0;
    }
    const auto rows = s.rowsOf(output);
    const auto n = static_cast<Eigen::Index>(rows.size()),
               D = static_cast<Eigen::Index>(dims.size());
    Z.resize(n, D);
    y.resize(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      Z.row(i) = scaled(s.x[rows[static_cast<std::size_t>(i)]]).transpose();
      y[i] = std::log(*s.y[rows[static_cast<std::size_t>(i)]][output]);
    }
    ell.resize(D);
    for (Eigen::Index d = 0; d < D; ++d)
      ell[d] = std::exp(hp.log_length_scales[static_cast<std::size_t>(d)]);
    g = std::exp(hp.log_noise_ratio);
    linear = linearMean;
    H.resize(n, linear ? D + 1 : 1);
    H.col(0).setOnes();
    if (linear) H.rightCols(D) = Z;
    Eigen::MatrixXd A(n, n);
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < n; ++j)
        A(i, j) = kernel(Z.row(i).transpose(), Z.row(j).transpose());
    A.diagonal().array() += g;
    llt.compute(A);
    hah = H.transpose() * llt.solve(H);
    beta = hah.ldlt().solve(H.transpose() * llt.solve(y));
    alpha = llt.solve(y - H * beta);
    s2 = (y - H * beta).dot(alpha) / static_cast<double>(n);
  }
  Eigen::VectorXd scaled(const FlowInputs& x) const {
    Eigen::VectorXd z(static_cast<Eigen::Index>(dims.size()));
    for (std::size_t i = 0; i < dims.size(); ++i) {
      const int d = dims[i];
      z[static_cast<Eigen::Index>(i)] = ((d < 2 ? std::log(x[d]) : x[d]) - lo[d]) / span[d];
    }
    return z;
  }
  double kernel(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
    const double r = std::sqrt(((a - b).array() / ell.array()).square().sum());
    return (1 + std::sqrt(5.0) * r + 5.0 / 3.0 * r * r) * std::exp(-std::sqrt(5.0) * r);
  }
  /// Mean and sd of ln t at x.
  std::pair<double, double> at(const FlowInputs& x) const {
    const Eigen::VectorXd z = scaled(x);
    Eigen::VectorXd k(Z.rows());
    for (Eigen::Index i = 0; i < Z.rows(); ++i) k[i] = kernel(Z.row(i).transpose(), z);
    Eigen::VectorXd h(H.cols());
    h[0] = 1;
    if (linear) h.tail(z.size()) = z;
    const Eigen::VectorXd v = llt.matrixL().solve(k);
    const Eigen::VectorXd u = h - H.transpose() * llt.solve(k);
    const double var = s2 * std::max(1 + g - v.squaredNorm() + u.dot(hah.ldlt().solve(u)), g);
    return {h.dot(beta) + k.dot(alpha), std::sqrt(var)};
  }
};

// The times to 1e-10 (relative; ln t to 1e-10); the variance of ln t to 1e-10 of the signal
// variance s2, the scale of the bracket 1 + g - k^T A^-1 k + ... in which terms of order 1 cancel;
// the sds to 1e-10 (relative) where the noise ratio g is 1e-4 or more. With g at its bound of 1e-6
// (a smooth column without scatter: the thesis's level-off) A's condition number approaches
// 1e6 / n and two exact methods (a solve with L, a product with L^-1) differ by about 1e-9
// in a small sd.
TEST(SurrogateGP, PredictionEqualsTheFormulasComputedDirectly) {
  const CorrelationTable thesis = thesisMix4Table(), grid = fourOutputTable();
  int relativeSds = 0;
  for (const auto& [table, linear] : std::vector<std::pair<CorrelationTable, bool>>{
           {grid, false}, {grid, true}, {thesis, false}}) {
    SurrogateOptions o;
    o.gp_linear_mean = linear;
    const Surrogate_GaussianProcess gp(samplesFromTables({table}), o);
    std::vector<FlowInputs> queries = heldOut(25);
    for (std::size_t i = 0; i < table.plastic_viscosity_pa_s.size(); i += 7)  // at rows
      queries.push_back(
          {table.plastic_viscosity_pa_s[i],
           table.density_rows_kg_m3.empty() ? table.density_kg_m3 : table.density_rows_kg_m3[i],
           table.yield_stress_rows_pa.empty() ? table.yield_stress_pa
                                              : table.yield_stress_rows_pa[i]});
    queries.push_back({20, 2700, 80});  // beyond every row
    std::array<double, kFlowOutputs> lengths{};
    for (int k = 0; k < kFlowOutputs; ++k) {
      ASSERT_TRUE(gp.fits()[k].fitted) << table.name << " output " << k;
      lengths[static_cast<std::size_t>(k)] = gp.hyperparameters(k)->log_length_scales[0];
      const ReferenceGP ref(table, gp, k, linear && table.name == "grid");
      const bool conditioned = ref.g >= 1e-4;
      relativeSds += conditioned ? 1 : 0;
      for (const FlowInputs& q : queries) {
        const auto [m, sd] = ref.at(q);
        const auto p = gp.predict(q[0], q[1], q[2]);
        const auto log = *gp.predictLog(k, q);
        const std::string where = table.name + (linear ? " linear" : "") + " output " +
                                  std::to_string(k) + " at " + std::to_string(q[0]) + " " +
                                  std::to_string(q[1]) + " " + std::to_string(q[2]);
        EXPECT_NEAR(*predictionMean(p, k) / std::exp(m), 1.0, 1e-10) << where;
        EXPECT_NEAR(log.first, m, 1e-10) << where;  // ln t: t to 1e-10 (relative)
        EXPECT_NEAR(log.second * log.second, sd * sd, 1e-10 * ref.s2) << where;
        if (!conditioned) continue;
        const double v = sd * sd;
        EXPECT_NEAR(*predictionSd(p, k) / (std::exp(m + 0.5 * v) * std::sqrt(std::expm1(v))), 1.0,
                    1e-10)
            << where;
        EXPECT_NEAR(log.second / sd, 1.0, 1e-10) << where;
      }
    }
    if (table.name == "grid") {  // the outputs' processes differ: nothing shared by chance
      EXPECT_NE(lengths[0], lengths[1]);
    }
  }
  EXPECT_GE(relativeSds, 6) << "too few fits with g >= 1e-4 to check the sds relatively";
}

// The prediction's loops at every vector width this processor runs, against Eigen and std::exp:
// the sizes around the panels' and the vectors' widths, and distances from 0 to beyond exp's
// range.
TEST(SurrogateGP, KernelsAtEveryVectorWidthEqualTheirFormulas) {
  int widths = 0;
  for (GpSimd simd : {GpSimd::Width2, GpSimd::Avx2, GpSimd::Avx512}) {
    if (!runsGpSimd(simd)) continue;
    ++widths;
    for (Eigen::Index n : {1, 3, 7, 8, 9, 61, 200}) {
      Eigen::MatrixXd L = Eigen::MatrixXd::Random(n, n);
      const Eigen::VectorXd x = Eigen::VectorXd::Random(n);
      const LowerTriangularPanels panels(L);
      L.triangularView<Eigen::StrictlyUpper>().setZero();
      EXPECT_NEAR(panels.squaredNormOfProduct(x.data(), simd) / (L * x).squaredNorm(), 1.0, 1e-13)
          << n << " rows, " << gpSimdName(simd);
      for (int dims = 1; dims <= kFlowInputs; ++dims) {
        // scaled inputs 0..3, the last row 400 away (exp(-sqrt5 r) below its range)
        Eigen::MatrixXd Zw = 1.5 * (Eigen::MatrixXd::Random(n, dims).array() + 1).matrix();
        Zw(n - 1, 0) = 400;
        const double zw[kFlowInputs] = {0.7, 1.9, 0.1};
        std::vector<double> k(static_cast<std::size_t>(n));
        matern52Vector(Zw.data(), n, dims, zw, k.data(), simd);
        for (Eigen::Index i = 0; i < n; ++i) {
          double r2 = 0;
          for (int d = 0; d < dims; ++d) r2 += (Zw(i, d) - zw[d]) * (Zw(i, d) - zw[d]);
          const double r = std::sqrt(r2), a = std::sqrt(5.0) * r;
          const double expected = (1 + a + a * a / 3) * std::exp(-a);
          EXPECT_NEAR(k[static_cast<std::size_t>(i)], expected, 1e-15 * (1 + expected) + 1e-300)
              << gpSimdName(simd) << " " << n << " rows, " << dims << " inputs, row " << i;
          if (expected > 1e-300) {
            EXPECT_NEAR(k[static_cast<std::size_t>(i)] / expected, 1.0, 1e-14)
                << gpSimdName(simd) << " row " << i << " r " << r;
          }
        }
      }
    }
  }
  EXPECT_GE(widths, 1);
  EXPECT_TRUE(runsGpSimd(widestGpSimd()));
}

TEST(SurrogateGP, InputsSampledAtOneValueAreDroppedAndFlagged) {
  const Surrogate_GaussianProcess gp(samplesFromTables({thesisMix4Table()}));
  EXPECT_EQ(gp.hyperparameters(0)->log_length_scales.size(), 1u);  // viscosity only
  const auto same = gp.predict(9, 2454, 200);
  EXPECT_FALSE(same.extrapolated);
  EXPECT_TRUE(same.extrapolated_inputs.empty());
  const auto other = gp.predict(9, 2380, 200);
  EXPECT_TRUE(other.extrapolated);
  ASSERT_EQ(other.extrapolated_inputs.size(), 1u);
  EXPECT_EQ(other.extrapolated_inputs[0], "density_kg_m3");
  EXPECT_EQ(other.model, "gp");
  EXPECT_EQ(other.table, "thesis_mix4");
}

// A grid of slump runs (t500 over viscosity, density and yield stress) beside a one-family
// table with the L-box: each output takes the inputs that vary over its own rows, so the L-box's
// times do not depend on the density they were never sampled at, and a query at another
// density is extrapolated for the L-box's outputs alone.
TEST(SurrogateGP, EachOutputTakesTheInputsOfItsOwnRows) {
  CorrelationTable lbox = thesisMix4Table();
  lbox.t500_s.clear();
  lbox.yield_stress_pa = 20;
  const auto samples = samplesFromTables({gridTable(knownTime), lbox});
  const Surrogate_GaussianProcess gp(samples);
  const Surrogate_Quadratic quad(samples);
  EXPECT_EQ(gp.hyperparameters(0)->log_length_scales.size(), 3u);  // t500: the grid's three
  EXPECT_EQ(gp.hyperparameters(3)->log_length_scales.size(), 1u);  // level-off: viscosity
  for (const FlowTimeSurrogate* s :
       {static_cast<const FlowTimeSurrogate*>(&gp), static_cast<const FlowTimeSurrogate*>(&quad)}) {
    const auto at = s->predict(9, 2454, 20), off = s->predict(9, 2380, 20);
    EXPECT_TRUE(at.extrapolated_outputs.empty()) << s->model();
    EXPECT_FALSE(at.extrapolated) << s->model();
    EXPECT_EQ(off.extrapolated_inputs, std::vector<std::string>({"density_kg_m3"})) << s->model();
    EXPECT_EQ(off.extrapolated_outputs,
              std::vector<std::string>({"t200_s", "t400_s", "level_off_s"}))
        << s->model();
    EXPECT_FALSE(off.outputExtrapolated(0));
    EXPECT_TRUE(off.outputExtrapolated(3));
    EXPECT_EQ(*at.level_off_s, *off.level_off_s) << s->model();
    EXPECT_EQ(*at.level_off_sd_s, *off.level_off_sd_s) << s->model();
    EXPECT_NE(*at.t500_s, *off.t500_s) << s->model();
  }
}

TEST(SurrogateQuadratic, ExactOnQuadraticData) {
  // ln t quadratic in (ln eta, ln rho, tau), with cross terms
  auto f = [](double eta, double rho, double tau) {
    const double a = std::log(eta), b = std::log(rho / 2400), c = tau / 50;
    return std::exp(-1 + 0.9 * a + 1.2 * b + 0.3 * c + 0.1 * a * a - 2 * b * b + 0.05 * c * c +
                    0.2 * a * b - 0.1 * a * c + 0.3 * b * c);
  };
  const Surrogate_Quadratic q(samplesFromTables({gridTable(f)}));
  for (const auto& x : heldOut(20))
    EXPECT_NEAR(*q.predict(x[0], x[1], x[2]).t500_s / f(x[0], x[1], x[2]), 1.0, 1e-9);
  EXPECT_LT(q.fits()[0].loo.max_abs_pct, 1e-7);
  EXPECT_LT(*q.predict(10, 2400, 20).t500_sd_s, 1e-6);  // no residual: no spread
}

TEST(SurrogateQuadratic, ClosedFormLeaveOneOutEqualsRefitting) {
  const Surrogate_Quadratic q(samplesFromTables({gridTable(knownTime)}));
  const auto refit = q.leaveOneOutByRefit(0);
  const auto& closed = q.fits()[0].loo.predicted_s;
  ASSERT_EQ(refit.size(), closed.size());
  for (std::size_t i = 0; i < refit.size(); ++i) EXPECT_NEAR(closed[i] / refit[i], 1.0, 1e-9);
  const Surrogate_Quadratic thesis(samplesFromTables({thesisMix4Table()}));
  EXPECT_TRUE(thesis.fits()[3].fitted);
  EXPECT_TRUE(thesis.predict(10, 2454, 200).t500_sd_s);
}

TEST(SurrogateMonotone1D, EqualsTodaysPchip) {
  const CorrelationTable t = thesisMix4Table();
  const Surrogate_Monotone1D m(t);
  for (double eta = 3; eta <= 18; eta += 0.37) {
    const auto p = m.predict(eta, 2380, 12);
    const auto ref = predictFlowTimes(t, eta);
    EXPECT_EQ(*p.t500_s, *ref.t500_s);
    EXPECT_EQ(*p.t200_s, *ref.t200_s);
    EXPECT_EQ(*p.t400_s, *ref.t400_s);
    EXPECT_EQ(*p.level_off_s, *ref.level_off_s);
    EXPECT_EQ(p.extrapolated, ref.extrapolated);
    EXPECT_FALSE(p.uncertainty_known);
    EXPECT_FALSE(p.t500_sd_s);
    EXPECT_EQ(p.inputs_not_modelled.size(), 2u);  // density and yield stress: the family's
  }
  EXPECT_FALSE(m.fits()[0].loo.closed_form);
  EXPECT_EQ(m.fits()[0].loo.rows, 5);
  EXPECT_GT(m.fits()[0].loo.rms_s, 0);
}

TEST(SurrogateRegistry, PicksTheModelByName) {
  const CorrelationTable t = thesisMix4Table();
  EXPECT_EQ(makeFlowTimeSurrogate("gp", {t})->model(), "gp");
  EXPECT_EQ(makeFlowTimeSurrogate("quadratic", {t})->model(), "quadratic");
  EXPECT_EQ(makeFlowTimeSurrogate("monotone", {t})->model(), "monotone");
  EXPECT_EQ(makeFlowTimeSurrogate("pchip", {t})->model(), "monotone");
  EXPECT_EQ(makeFlowTimeSurrogate("auto", {t})->model(), "monotone");
  EXPECT_EQ(makeFlowTimeSurrogate("auto", {gridTable(knownTime)})->model(), "gp");
  EXPECT_THROW(makeFlowTimeSurrogate("kriging", {t}), InputError);
  EXPECT_THROW(makeFlowTimeSurrogate("monotone", {gridTable(knownTime)}), InputError);
  EXPECT_THROW(makeFlowTimeSurrogate("monotone", {t, t}), InputError);
  EXPECT_EQ(makeFlowTimeSurrogate("gp", {t, gridTable(knownTime)})->source(), "thesis_mix4+grid");
}

TEST(SurrogateTables, PerRowInputsAreChecked) {
  CorrelationTable t = gridTable(knownTime);
  EXPECT_NO_THROW(validateCorrelationTable(t));
  EXPECT_FALSE(isOneFamily(t));
  EXPECT_THROW(predictFlowTimes(t, 10), InputError);
  t.density_rows_kg_m3.pop_back();
  EXPECT_THROW(validateCorrelationTable(t), InputError);
  t = gridTable(knownTime);
  t.yield_stress_rows_pa[3] = -1;
  EXPECT_THROW(validateCorrelationTable(t), InputError);
}

TEST(FlowTargetInversion, MonotoneEqualsTheTablesInverse) {
  const Surrogate_Monotone1D m(thesisMix4Table());
  for (double t500 : {1.8, 2.2, 2.5, 2.85}) {
    FlowTarget target;
    target.t500_s = t500;
    const auto r = viscosityForFlowTarget(m, target, 2454, 200);
    EXPECT_EQ(r.plastic_viscosity_pa_s, viscosityForT500(thesisMix4Table(), t500));
    EXPECT_FALSE(r.low_pa_s);  // no stated uncertainty
  }
  FlowTarget out;
  out.t500_s = 4;
  EXPECT_THROW(viscosityForFlowTarget(m, out, 2454, 200), InputError);
}

TEST(FlowTargetInversion, GpGivesTheViscosityAndItsRange) {
  const Surrogate_GaussianProcess gp(samplesFromTables({gridTable(curvedTime)}));
  FlowTarget target;
  target.t500_s = curvedTime(9, 2400, 20);
  const auto r = viscosityForFlowTarget(gp, target, 2400, 20);
  EXPECT_NEAR(r.plastic_viscosity_pa_s, 9, 0.1);
  EXPECT_NEAR(*r.predicted.t500_s, *target.t500_s, 1e-9);
  ASSERT_TRUE(r.low_pa_s && r.high_pa_s);
  EXPECT_LT(*r.low_pa_s, r.plastic_viscosity_pa_s);
  EXPECT_GT(*r.high_pa_s, r.plastic_viscosity_pa_s);
  // Two targets of one mix: the same viscosity.
  const Surrogate_GaussianProcess thesis(samplesFromTables({thesisMix4Table()}));
  FlowTarget two;
  two.t500_s = 2.2;
  two.level_off_s = 6.9;
  EXPECT_NEAR(viscosityForFlowTarget(thesis, two, 2454, 200).plastic_viscosity_pa_s, 10, 0.3);
  FlowTarget none;
  EXPECT_THROW(viscosityForFlowTarget(gp, none, 2400, 20), InputError);
  FlowTarget lbox;
  lbox.t400_s = 0.6;  // the grid has no L-box column
  EXPECT_THROW(viscosityForFlowTarget(gp, lbox, 2400, 20), InputError);
}

}  // namespace
