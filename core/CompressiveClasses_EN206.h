#pragma once
// EN 206 compressive-strength classes of normal and heavy-weight concrete
// (EN 206, Table 12): C f_ck,cyl / f_ck,cube, the characteristic 28-day
// strengths of 150 x 300 mm cylinders and 150 mm cubes, MPa, from C8/10 to
// C100/115. Kept as data (data/classes.json, "compressive_strength_classes").
//
// Cylinder from cube: between two classes, f_ck,cyl is linear in f_ck,cube
// through the classes' pairs; below the lowest class and above the highest,
// the end class's ratio f_ck,cyl / f_ck,cube holds (0.80 and 0.87).
// The class a concrete meets: the highest whose f_ck,cube and f_ck,cyl are both
// at most the concrete's characteristic strengths.
#include <optional>
#include <string>
#include <vector>

namespace sccmix::core {

struct CompressiveClass {
  std::string name;  ///< "C50/60"
  double cylinder_mpa = 0;
  double cube_mpa = 0;
};

/// EN 206 Table 12, the same as data/classes.json.
std::vector<CompressiveClass> en206CompressiveClasses();

/// Checks names and strictly increasing pairs with cylinder < cube; throws InputError.
void validateCompressiveClasses(const std::vector<CompressiveClass>& classes);

/// Characteristic cylinder strength of a characteristic cube strength (MPa).
double cylinderFromCubeMpa(const std::vector<CompressiveClass>& classes, double cube_mpa);
/// d f_ck,cyl / d f_ck,cube at cube_mpa (for the uncertainty).
double cylinderPerCube(const std::vector<CompressiveClass>& classes, double cube_mpa);

/// The highest class met by characteristic strengths (cube, cylinder); none below the lowest.
std::optional<std::string> compressiveClassMet(const std::vector<CompressiveClass>& classes,
                                               double cube_mpa, double cylinder_mpa);

/// A class by name ("C55/67", "c55/67", "C 55/67"); throws InputError listing the classes.
const CompressiveClass& findCompressiveClass(const std::vector<CompressiveClass>& classes,
                                             const std::string& name);

}  // namespace sccmix::core
