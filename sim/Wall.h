// Base class of the walls, their dummy particles and their contact law.
//
// Boundary method (docs/sph.md): a few layers (ceil(2h / r0)) of dummy particles at spacing
// r0 behind each wall surface complete the kernel support of fluid particles near walls.
// They take part in the kernel sums, the velocity divergence (with the wall's velocity) and
// the viscous term (no slip, free slip, or slip with friction); the pressure gradient uses
// fluid neighbours only with the Bonet-Lok correction, i.e. the wall pressure is mirrored
// from the fluid (homogeneous Neumann for the Laplacian), so the wall acts through the
// velocity divergence it induces in the PPE source [5.29].
//
// References:
//   Shao S., Lo E.Y.M. (2003) Incompressible SPH method for simulating Newtonian and
//   non-Newtonian flows with a free surface. Adv. Water Resour. 26, 787-800.
//   Lee E.-S., Moulinec C., Xu R., Violeau D., Laurence D., Stansby P. (2008) Comparisons
//   of weakly compressible and truly incompressible algorithms for the SPH mesh free
//   particle method. J. Comput. Phys. 227, 8417-8436.
#pragma once

#include <limits>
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
  /// holds a film back by about d / h (FallingFilm test, docs/validation.md). Needs the
  /// particle's viscosity: the explicit operator's friction-only pass keeps the thesis's law.
  bool friction_at_surface = false;
};

/// A wall: its geometry (signed distance, normal), motion and dummy particles.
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

}  // namespace sccmix::sim
