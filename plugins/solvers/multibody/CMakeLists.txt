# The multibody engine (README.md): flexible beams (floating frame + Craig-Bampton modes)
# joined by viscous-elastic elements, circle-in-cylinder wellbore contact with friction,
# Park's implicit method with Newton on analytic (forward-mode exact) Jacobians.
add_library(tdsim_multibody_model STATIC
  beam_modes.cpp
  flexible_beam.cpp
  connection_element.cpp
  model_builder.cpp
  system_assembly.cpp
  park_integrator.cpp
  static_newton.cpp
  consistent_update.cpp
  eigen_sparse_solver.cpp
  block_tridiagonal_solver.cpp
  static_start.cpp
  multibody_run.cpp)
target_include_directories(tdsim_multibody_model PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(tdsim_multibody_model PUBLIC tdsim::tdsim Eigen3::Eigen OpenMP::OpenMP_CXX)
target_compile_options(tdsim_multibody_model PRIVATE ${TDSIM_WARNING_FLAGS})
set_target_properties(tdsim_multibody_model PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Step 1 of the three-step algorithm: the static chain (its folder is configured after
# this one; the target name resolves at generate time).
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/../static-chain/static_chain_solver.h")
  target_link_libraries(tdsim_multibody_model PUBLIC tdsim_static_chain_solver)
  target_compile_definitions(tdsim_multibody_model PUBLIC TDSIM_MULTIBODY_HAVE_STATIC_CHAIN=1)
endif()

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
      tests/test_multibody_block_solver.cpp
      tests/multibody_test_support.cpp
    LIBRARIES tdsim_multibody_model)
endif()
