// Interface of the viscous (predictor) step [5.23]: v* = v_n + (g + div tau / rho) dt.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/StepData.h"

namespace sccmix::sim {

struct ViscositySettings {
  /// CG stops at |b - A v*| <= tolerance * reference; reference = the residual of the naive
  /// start v_n + (g + accel) dt (the viscous and wall forces) when
  /// tolerance_relative_to_viscous_force, else |b| (dominated by rho v / dt).
  double tolerance = 1e-4;
  bool tolerance_relative_to_viscous_force = false;
  int max_iterations = 300;
  double friction_reference_spacing_m = 0.006152;  ///< r0 at which friction_n_s_m applies
  /// > 0: the implicit solve's preconditioner adds a coarse correction on cells of this many
  /// spacings to its block Jacobi (CoarseCorrection_Aggregation, the PPE's, on the scalar part
  /// of the operator, each velocity component alike); 0: block Jacobi alone.
  double coarse_cell_spacings = 0.0;
};

class ViscositySolver {
 public:
  virtual ~ViscositySolver() = default;
  virtual std::string name() const = 0;
  /// eta: effective viscosity per fluid particle. vIn = v_n, vOut = v*.
  virtual void predict(const StepData& d, const std::vector<double>& eta,
                       const std::vector<Vec3>& vIn, std::vector<Vec3>& vOut) = 0;
  /// y = A x (3 unknowns per particle) with the last predict's operator, the rows in the
  /// blocks its CG applies them in; false for a method without one (explicit). For measuring
  /// the operator (bench/).
  virtual bool applyOperator(const std::vector<double>& /*x*/, std::vector<double>& /*y*/) const {
    return false;
  }
  Eigen::ComputationInfo info() const { return info_; }
  int iterations() const { return iterations_; }
  double error() const { return error_; }
  ViscositySettings settings;

 protected:
  Eigen::ComputationInfo info_ = Eigen::Success;
  int iterations_ = 0;
  double error_ = 0;
};

}  // namespace sccmix::sim
