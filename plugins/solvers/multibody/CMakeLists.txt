# The multibody engine (README.md): flexible beams (floating frame + Craig-Bampton modes)
# joined by viscous-elastic elements, circle-in-cylinder wellbore contact with friction,
# Park's implicit method with Newton on analytic (forward-mode exact) Jacobians.
add_library(tdsim_multibody_model STATIC
  beam_modes.cpp
  flexible_beam.cpp
  connection_law.cpp
  model_builder.cpp
  beam_element.cpp
  connection_element.cpp
  contact_element.cpp
  block_elimination.cpp
  block_tridiagonal_matrix.cpp
  system_assembly.cpp
  park_integrator.cpp
  static_newton.cpp
  static_descent.cpp
  consistent_update.cpp
  eigen_sparse_solver.cpp
  block_tridiagonal_solver.cpp
  static_start.cpp
  tangent_stiffness.cpp
  symmetric_block_cholesky.cpp
  bit_load_stiffness.cpp
  stability_analysis.cpp
  stable_equilibrium.cpp
  buckled_shape.cpp
  imperfection.cpp
  lockup_analysis.cpp
  multibody_run.cpp)
target_include_directories(tdsim_multibody_model PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
# Spectra (libspectra-dev, header-only): the lowest eigenvalues of the tangent stiffness
# for the stability of each equilibrium found (stability_analysis.h).
find_package(spectra CONFIG REQUIRED)
target_link_libraries(tdsim_multibody_model PUBLIC tdsim::tdsim Eigen3::Eigen OpenMP::OpenMP_CXX Spectra::Spectra)
target_compile_options(tdsim_multibody_model PRIVATE ${TDSIM_WARNING_FLAGS})
set_target_properties(tdsim_multibody_model PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The engine's inner loops (dual numbers of 6 to 18 derivatives, 12 x 12 blocks) run 13 %
# faster with AVX2 and FMA (erd-10km rotary drilling, three-step, 1 thread: 30.6 s against
# 26.6 s, the same iterations). Used when the build machine has them (the program is built
# where it runs); the engine's Eigen types never cross the plugin seam (tdsim/vec3.h), so
# the rest of the build need not match. PUBLIC: the engine's tests share its Eigen types.
option(TDSIM_MULTIBODY_AVX2 "Build the multibody engine for AVX2 and FMA when the build machine has them" ON)
if(TDSIM_MULTIBODY_AVX2 AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  include(CheckCXXSourceRuns)
  set(CMAKE_REQUIRED_FLAGS "-mavx2 -mfma")
  check_cxx_source_runs("int main() { __builtin_cpu_init(); return __builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\") ? 0 : 1; }"
                        TDSIM_HOST_HAS_AVX2_FMA)
  unset(CMAKE_REQUIRED_FLAGS)
  if(TDSIM_HOST_HAS_AVX2_FMA)
    target_compile_options(tdsim_multibody_model PUBLIC -mavx2 -mfma)
  endif()
endif()
# Step 1 of the three-step algorithm: the static chain library (its folder is configured
# after this one; the target name resolves at generate time).
target_link_libraries(tdsim_multibody_model PUBLIC tdsim_static_chain_solver)

tdsim_add_plugin(multibody
  SOURCES multibody_engine.cpp
  LIBRARIES tdsim_multibody_model)

if(TDSIM_BUILD_TESTS)
  tdsim_add_gtest(test_multibody
    SOURCES
      tests/test_multibody_jacobians.cpp
      tests/test_multibody_beam.cpp
      tests/test_multibody_engine.cpp
      tests/test_multibody_consistent_update.cpp
      tests/test_multibody_static_start.cpp
      tests/test_multibody_static_newton.cpp
      tests/test_multibody_block_solver.cpp
      tests/test_multibody_stability.cpp
      tests/test_multibody_buckling.cpp
      tests/test_multibody_buckled_shape.cpp
      tests/multibody_test_support.cpp
    LIBRARIES tdsim_multibody_model tdsim_host)
  # Friction states (LuGre) integrated: the lugre model compiled in, as its own tests do.
  tdsim_add_gtest(test_multibody_stateful_friction
    SOURCES tests/test_multibody_stateful_friction.cpp tests/multibody_test_support.cpp
            ${PROJECT_SOURCE_DIR}/plugins/friction/lugre/lugre.cpp
    LIBRARIES tdsim_multibody_model tdsim_host)
  if(TARGET test_multibody_stateful_friction)
    target_include_directories(test_multibody_stateful_friction PRIVATE ${PROJECT_SOURCE_DIR}/plugins/friction/lugre)
  endif()
  # Longer validations (tens of seconds): their own program, label "long" (ctest -L long).
  tdsim_add_gtest(test_multibody_long
    SOURCES tests/test_multibody_long.cpp tests/multibody_test_support.cpp
    LIBRARIES tdsim_multibody_model tdsim_host)
  if(TARGET test_multibody_long)
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${CMAKE_CURRENT_BINARY_DIR}/test_multibody_long_labels.cmake")
    file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/test_multibody_long_labels.cmake"
         "set_tests_properties(MultibodyBucklingLong.StaticNewtonAgreesWithThreeStepOnHorizontalBuckling PROPERTIES LABELS long)\n")
  endif()
endif()
