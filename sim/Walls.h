// Walls made of dummy particles: a horizontal plate (generated lazily under the fluid),
// a box (for the verification scenes) and the moving Abrams cone.
//
// Boundary method (see docs/sph.md): a few layers (ceil(2h / r0)) of dummy particles at
// spacing r0 behind each wall surface complete the kernel support of fluid particles near
// walls. They take part in the kernel sums, the velocity divergence (with the wall's
// velocity) and the viscous term (no slip, free slip, or slip with friction); the
// pressure gradient uses fluid neighbours only with the Bonet-Lok correction, i.e. the
// wall pressure is mirrored from the fluid (homogeneous Neumann for the Laplacian), so
// the wall acts through the velocity divergence it induces in the PPE source [5.29].
//
// References:
//   Shao S., Lo E.Y.M. (2003) Incompressible SPH method for simulating Newtonian and
//   non-Newtonian flows with a free surface. Adv. Water Resour. 26, 787-800.
//   Lee E.-S., Moulinec C., Xu R., Violeau D., Laurence D., Stansby P. (2008) Comparisons
//   of weakly compressible and truly incompressible algorithms for the SPH mesh free
//   particle method. J. Comput. Phys. 227, 8417-8436.
#pragma once

#include <array>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "sim/Types.h"

namespace sccmix::sim {

/// Dummy particles of all walls for the current step.
struct WallDummies {
  std::vector<Vec3> x, v, n;  ///< position, velocity, unit normal into the fluid
  std::vector<int> wall;      ///< index of the wall that owns each dummy
  void clear() {
    x.clear();
    v.clear();
    n.clear();
    wall.clear();
  }
};

/// Bounding box of the fluid grown by margin_m on every side (which dummies can matter).
void fluidBounds(const std::vector<Vec3>& fluidX, double margin_m, Vec3& lo, Vec3& hi);

/// How fluid slides along a wall.
struct WallContact {
  double no_slip_fraction = 0.0;  ///< 1: no slip (viscous stress of a wall at rest), 0: free slip
  double friction_n_s_m = 0.0;    ///< slip with friction: F = -c v_t per contact particle
  /// > 0: the friction acts on the fluid within this distance of the wall (a friction layer,
  /// see detail::wallTerms); 0: within SolverParams::contact_fraction r0.
  double friction_layer_m = 0.0;
  /// Contact friction only (friction_layer_m 0): true reads the slip law tau_w = k u_wall
  /// (k = c / r0_ref^2) at the wall surface instead of at the contact particle's centre, the
  /// particle at distance d then sees k / (1 + k d / eta) (the film between it and the wall
  /// sheared at tau_w / eta). false: the thesis's law, F = -c v on the contact particle, which
  /// holds a film back by about d / h (FallingFilm test, docs/sph.md tenth session). Needs the
  /// particle's viscosity: the explicit operator's friction-only pass keeps the thesis's law.
  bool friction_at_surface = false;
};

class Wall {
 public:
  static constexpr double kFar = std::numeric_limits<double>::infinity();
  virtual ~Wall() = default;
  virtual std::string name() const = 0;
  /// Signed distance from the wall surface, > 0 on the fluid side; kFar where the wall
  /// does not bound the point.
  virtual double signedDistance(const Vec3& x) const = 0;
  /// Unit normal into the fluid at a point near the wall.
  virtual Vec3 normal(const Vec3& x) const = 0;
  virtual Vec3 velocity() const { return Vec3::Zero(); }
  /// Moves the wall to time_s.
  virtual void advance(double /*time_s*/) {}
  /// Appends the dummy particles that can be within `support_m` of the fluid.
  virtual void appendDummies(const std::vector<Vec3>& fluidX, double support_m, int wallIndex,
                             WallDummies& out) const = 0;
  const WallContact& contact() const { return contact_; }
  void setContact(const WallContact& c) { contact_ = c; }

 protected:
  WallContact contact_;
};

/// Infinite horizontal plate z = z0 with the fluid above; dummy particles on a square
/// lattice (spacing r0, `layers` layers below z0) are generated only in the columns
/// within one kernel support of fluid particles, so the plate costs nothing far from
/// the fluid.
class Wall_Plate : public Wall {
 public:
  Wall_Plate(double z0_m, double spacing_m, int layers) : z0_(z0_m), s_(spacing_m), layers_(layers) {}
  std::string name() const override { return "plate"; }
  double signedDistance(const Vec3& x) const override { return x.z() - z0_; }
  Vec3 normal(const Vec3&) const override { return Vec3::UnitZ(); }
  void appendDummies(const std::vector<Vec3>& fluidX, double support_m, int wallIndex,
                     WallDummies& out) const override;

 private:
  double z0_, s_;
  int layers_;
};

/// Axis-aligned box [lo, hi]; `faces` says which of the six faces exist (order
/// x-lo, x-hi, y-lo, y-hi, z-lo, z-hi). Dummies are generated once on a lattice aligned
/// with lo; on periodic axes they span the periodic domain.
class Wall_Box : public Wall {
 public:
  Wall_Box(const Vec3& lo, const Vec3& hi, const std::array<bool, 6>& faces, double spacing_m,
           int layers, const Domain& domain);
  std::string name() const override { return "box"; }
  double signedDistance(const Vec3& x) const override;
  Vec3 normal(const Vec3& x) const override;
  void appendDummies(const std::vector<Vec3>& fluidX, double support_m, int wallIndex,
                     WallDummies& out) const override;
  std::size_t dummyCount() const { return x_.size(); }

 private:
  Vec3 lo_, hi_;
  std::array<bool, 6> faces_;
  std::vector<Vec3> x_, n_;
};

/// Frustum (Abrams cone) standing on z = 0, axis along z through the origin, inner radius
/// r_bottom at its lower rim and r_top at its upper rim, wall thickness `layers` r0.
/// Dummy particles sit on rings along the slant in layers behind the inner surface.
/// The cone rises at lift_speed_m_s from time lift_start_s. Only the inner surface is a
/// wall (fluid leaves under the rising rim). Once its rim reaches the removal height the
/// cone is taken away, as in the lab: from then on it bounds nothing and has no dummies.
class Wall_Cone : public Wall {
 public:
  Wall_Cone(double r_bottom_m, double r_top_m, double height_m, double spacing_m, int layers,
            double lift_speed_m_s, double lift_start_s);
  std::string name() const override { return "cone"; }
  double signedDistance(const Vec3& x) const override;
  Vec3 normal(const Vec3& x) const override;
  Vec3 velocity() const override { return Vec3(0, 0, lifting_ && !removed_ ? liftSpeed_ : 0.0); }
  void advance(double time_s) override;
  void appendDummies(const std::vector<Vec3>& fluidX, double support_m, int wallIndex,
                     WallDummies& out) const override;
  double bottomZ() const { return zb_; }
  /// signedDistance() of the cone where it is (or was, once taken away).
  double innerDistance(const Vec3& x) const;
  /// Rim height above the plate at which the cone is taken away (default: never).
  void setRemovalHeight(double rim_height_m) { removalHeight_ = rim_height_m; }
  bool removed() const { return removed_; }
  std::size_t dummyCount() const { return base_.size(); }

 private:
  double r1_, r2_, H_, s_, T_, liftSpeed_, liftStart_;
  double zb_ = 0.0;
  bool lifting_ = false;
  double removalHeight_ = kFar;
  bool removed_ = false;
  double nr_, nz_;  // inward unit normal of the inner surface in the (r, z) plane
  std::vector<Vec3> base_, baseN_;
};

}  // namespace sccmix::sim
