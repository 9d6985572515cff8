add_library(sccmix_core
  Errors.cpp
  BatchTicket.cpp
  Materials.cpp
  Recipe.cpp
  Viscosity_GhanbariKarihaloo2009.cpp
  PasteViscosity.cpp
  Viscosity.cpp
  Proportioning_DeebKarihaloo2013.cpp
  Correlation.cpp
  FlowTimeSurrogate.cpp
  Surrogate_GaussianProcess.cpp
  Surrogate_Quadratic.cpp
  Surrogate_Monotone1D.cpp
  FlowTargetInversion.cpp
  Classes_EN206.cpp
  CompressiveClasses_EN206.cpp
  Strength.cpp
  Strength_Feret1892.cpp
  Strength_Bolomey1935.cpp
  StrengthFit_NLopt.cpp
  Grades.cpp
  GradeInterpolation.cpp
  DesignProblem.cpp
  DesignSolver_NLopt.cpp
  DesignSearch.cpp
)
add_library(sccmix::core ALIAS sccmix_core)
target_include_directories(sccmix_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_features(sccmix_core PUBLIC cxx_std_17)
target_link_libraries(sccmix_core
  PUBLIC Eigen3::Eigen NLopt::nlopt
  PRIVATE sccmix::warnings sccmix::optimise)
