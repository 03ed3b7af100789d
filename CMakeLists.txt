cmake_minimum_required(VERSION 3.18)
project(synth VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SYNTH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SYNTH_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)

# Eigen before CGAL: CGAL ships a FindEigen3 module that would hide the target.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(CGAL REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
pkg_check_modules(DXFLIB REQUIRED IMPORTED_TARGET dxflib)

add_compile_options(-Wall -Wextra)

# --- common: error types shared by every layer -------------------------------
add_library(synth_common INTERFACE)
target_include_directories(synth_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(synth_common INTERFACE SYNTH_VERSION="${PROJECT_VERSION}")

# --- geometry: planar kinematics; the only code that includes CGAL -----------
add_library(synth_geometry STATIC
  geometry/fourbar.cc
  geometry/ordered_match.cc
  geometry/cognates.cc
  geometry/curve_topology.cc
  geometry/function_basis.cc
  geometry/cam.cc
  geometry/cam_region.cc)
target_link_libraries(synth_geometry PUBLIC synth_common Eigen3::Eigen PRIVATE CGAL::CGAL)

# --- solvers: generic constrained least squares with Ceres and Ipopt backends -
add_library(synth_solvers STATIC
  solvers/constrained_lsq.cc
  solvers/ceres_backend.cc
  solvers/ipopt_backend.cc
  solvers/equality_lsq.cc)
target_link_libraries(synth_solvers PUBLIC synth_common Ceres::ceres Eigen3::Eigen PRIVATE PkgConfig::IPOPT)

# --- embedded default data ---------------------------------------------------
set(SYNTH_DEFAULT_GAIT ${CMAKE_CURRENT_SOURCE_DIR}/data/normative_gait_young.json)
file(READ ${SYNTH_DEFAULT_GAIT} SYNTH_DEFAULT_GAIT_JSON)
configure_file(data/embedded_data.cc.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_data.cc @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SYNTH_DEFAULT_GAIT})

# --- problems: one file pair per problem --------------------------------------
add_library(synth_problems STATIC
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_data.cc
  problems/gait_data.cc
  problems/ankle_trajectory.cc
  problems/path_synthesis_problem.cc
  problems/path_synthesis_search.cc
  problems/linkage_evaluation.cc
  problems/linkage_json.cc
  problems/cycle_fit.cc
  problems/timing_map.cc
  problems/timing_function.cc
  problems/follower_profile.cc
  problems/gear_train.cc
  problems/timing_json.cc
  problems/cam_design.cc
  problems/cam_json.cc
  problems/cam_simulation.cc
  problems/pedalling_motion.cc
  problems/sensor_error.cc
  problems/sensor_placement.cc
  problems/recording.cc)
target_link_libraries(synth_problems PUBLIC synth_geometry synth_solvers nlohmann_json::nlohmann_json)

# --- synth: the command line --------------------------------------------------
add_library(synth_app STATIC synth/linkage_command.cc synth/timing_command.cc synth/cam_command.cc synth/cam_drawing.cc synth/accel_command.cc synth/kinematics_command.cc synth/design_command.cc synth/csv_table.cc synth/points_file.cc synth/atomic_file.cc)
target_link_libraries(synth_app PUBLIC synth_problems PRIVATE PkgConfig::DXFLIB)
add_executable(synth synth/main.cc)
target_link_libraries(synth PRIVATE synth_app CLI11::CLI11)

if(SYNTH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SYNTH_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
