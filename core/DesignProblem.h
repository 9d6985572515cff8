#pragma once
// core::DesignProblem: the design search's problem (DesignSearch.h) in the
// masses x (kg/m3) of cement and the grade's solid phases: the variables and
// their bounds, the linear forms of volume, paste/solids and the phases'
// volume fractions [4.2], ln(eta_NF) with each phase on a fixed law
// ([4.1], [4.3]/[4.4]), the objectives, and one check of every constraint.
// Water and SP follow from the masses (w/b and SP/w of the grade), so every
// volume is linear in x.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "DesignSearch.h"
#include "Materials.h"
#include "PasteViscosity.h"
#include "Recipe.h"
#include "Viscosity_GhanbariKarihaloo2009.h"

namespace sccmix::core {

/// The concrete volume every mix fills, m3.
constexpr double kDesignVolumeM3 = 1.0;
/// Relative slack on the mass bounds, for the solver's round-off at an
/// active bound.
constexpr double kBoundRelTol = 1e-9;
/// Share of the request's volume tolerance a solver's end point may use, so
/// that the recipe's own check (the whole tolerance) holds with margin.
constexpr double kVolumeCheckShare = 0.1;
/// Relative slack on the paste/solids band for a candidate mix.
constexpr double kPasteToSolidsRelTol = 1e-9;
/// Looser relative slack on the band for the end of a viscosity-only solve,
/// which only has to be a start point for the next solve.
constexpr double kPasteToSolidsStartRelTol = 1e-7;
/// Slack on a phase's law row, m3 per m3 of concrete.
constexpr double kBranchRowTolM3 = 1e-9;
/// An Einstein phase keeps phi below the Einstein limit by this much.
constexpr double kEinsteinInset = 1e-6;
/// phi_i of a candidate stays below this share of phi_m: [4.4] is finite
/// there and the library's estimateViscosity accepts it.
constexpr double kPackingShare = 0.999;

/// One variable: the mass of a constituent, kg/m3.
struct DesignVariable {
  std::string name;
  const Material* material = nullptr;
  double lb = 0, ub = 0;  ///< the grade's bounds, kg/m3
  double scale = 1;       ///< the solver works on x / scale (the upper bound), kg/m3
  double reference = 0;   ///< kg/m3 in the reference mix (0: none)
};

/// Which constraints hold at a point (DesignProblem::check).
struct ConstraintCheck {
  bool finite = true;           ///< every mass is a finite number
  bool bounds = true;           ///< within the bounds, kBoundRelTol
  bool volume = true;           ///< |V - 1 m3| <= kVolumeCheckShare x the request's tolerance
  bool paste_to_solids = true;  ///< within the band, the given relative slack
  bool branches = true;         ///< every phase on its law's side (only if laws are given)
  bool packing = true;          ///< phi_i < kPackingShare phi_m

  /// The linear constraints: what a solver's end point must meet.
  bool linearHold() const { return bounds && volume && paste_to_solids && branches; }
  /// Every constraint checked here (the viscosity is the library's to check).
  bool allHold() const { return finite && linearHold() && packing; }
};

/// The design problem in the masses x (kg/m3); a solver works on y = x / scale.
class DesignProblem {
 public:
  /// Validates the request (throws InputError) and builds the linear forms.
  explicit DesignProblem(const DesignRequest& request);

  const DesignRequest& request() const { return rq_; }
  size_t n() const { return vars_.size(); }
  const std::vector<DesignVariable>& vars() const { return vars_; }
  const std::vector<std::string>& phases() const { return phases_; }
  double target() const { return target_; }
  /// Evaluations of ln(eta_NF) so far.
  int evaluations() const { return evals_; }

  // Linear forms (volumes in m3 per m3 of concrete).
  double dot(const std::vector<double>& a, const double* x) const;
  double volume(const double* x) const { return dot(aVol_, x) + fixedVolume_; }
  double volumeTarget() const { return kDesignVolumeM3; }
  const std::vector<double>& aVol() const { return aVol_; }
  /// Paste volume / solids volume; infinite without solids.
  double pasteToSolids(const double* x) const;
  /// phi_i of [4.2]: the phase's volume over itself and all before it.
  double phi(size_t i, const double* x) const;
  double psMin() const { return psMin_; }
  double psMax() const { return psMax_; }
  double einsteinLimit() const { return rq_.suspension.einstein_limit; }

  /// Paste viscosity at x, Pa s; nullopt where the paste model does not apply.
  std::optional<double> pasteViscosity(const double* x) const;
  /// ln eta_NF at x with phase i on law br[i] ([4.1], ln of [4.3]/[4.4]);
  /// kOutside where the paste model does not apply.
  double lnEta(const double* x, const std::vector<SuspensionLaw>& br) const;
  /// The law each phase follows at x.
  std::vector<SuspensionLaw> branchesAt(const double* x) const;
  /// Phases within the request's branch_window of the Einstein limit at x.
  std::vector<size_t> nearSwitch(const double* x) const;

  /// Whether the request holds a strength constraint (min_cube_strength_mpa).
  bool hasStrengthConstraint() const { return strengthModel_ != nullptr; }
  double minCubeStrength() const { return minStrength_; }
  /// Predicted mean cube strength at x, MPa (the default strength model).
  double cubeStrength(const double* x) const;

  /// The solver's objective at x and, if grad_x, its gradient in x.
  double objective(const double* x, double* grad_x) const;
  /// The objective in its own unit, for the report: rms relative deviation
  /// from the reference, kg/m3 of cement, EUR/m3 or kg CO2/m3.
  double objectiveReport(const double* x) const;
  double cost(const double* x) const { return dot(aCost_, x) + fixedCost_; }
  double co2(const double* x) const { return dot(aCo2_, x) + fixedCo2_; }

  // Linear inequality rows (row . x <= 0).
  std::vector<double> psUpperRow() const;
  std::vector<double> psLowerRow() const;
  /// Keeps phase i on law b: phi_i <= L - kEinsteinInset or phi_i >= L.
  std::vector<double> branchRow(size_t i, SuspensionLaw b) const;

  /// Evaluates every constraint at x within the bounds [lb, ub] (masses);
  /// the laws' rows only if `laws` is not empty.
  ConstraintCheck check(const std::vector<double>& x, const std::vector<double>& lb,
                        const std::vector<double>& ub, const std::vector<SuspensionLaw>& laws,
                        double paste_to_solids_rel_tol) const;

  /// The recipe of masses x with paste viscosity eta_p.
  Recipe recipeOf(const double* x, double eta_p) const;
  /// The reference mix (else the middle of the bounds), scaled to the volume
  /// and clipped to the bounds.
  std::vector<double> startPoint() const;
  const std::optional<Fibres>& fibres() const { return fibres_; }

  /// ln eta (ln Pa s) where the paste model does not apply: far above any
  /// target, so that the solver turns back.
  static constexpr double kOutside = 50.0;
  /// EUR or kg CO2 per unit of the solver's min-cost / min-co2 objective,
  /// which keeps it of order 1 like the scaled masses.
  static constexpr double kLinearObjectiveUnit = 100.0;

 private:
  void validateRequest();
  void setUpMaterials();
  void setUpVariables();
  void setUpPhases();
  void setUpLinearForms();
  void setUpStrength();

  const DesignRequest& rq_;
  Viscosity_GhanbariKarihaloo2009 model_;
  std::vector<DesignVariable> vars_;
  std::vector<bool> isBinder_;
  std::vector<std::string> phases_;
  const Material* water_ = nullptr;
  const Material* sp_ = nullptr;
  const Material* fibreMaterial_ = nullptr;
  std::optional<Fibres> fibres_;
  const PasteViscosityModel* pasteModel_ = nullptr;
  std::unique_ptr<PasteViscosityModel> ownPasteModel_;
  double target_ = 0;
  double psMin_ = 0, psMax_ = 0;
  double fixedVolume_ = 0, fixedCost_ = 0, fixedCo2_ = 0;
  std::vector<double> aVol_, aPaste_, aSolids_, aPv_, aCost_, aCo2_;
  std::vector<std::vector<double>> aPhase_, aBefore_;
  const CalibratedStrengthModel* strengthModel_ = nullptr;
  std::vector<double> strengthValues_;
  double minStrength_ = 0;
  mutable int evals_ = 0;
};

}  // namespace sccmix::core
