cmake_minimum_required(VERSION 3.20)
project(tpfit VERSION 0.1.0 LANGUAGES CXX)

# tpfit: tolerance-banded cubic B-spline fitting of G01 tool paths.
# The library is split into one static library per pipeline layer so that the
# link graph enforces the dependency direction:
#   apps/experiments -> pipeline -> solvers -> problems -> geometry
#   io, evaluation   -> toolpath -> geometry -> base

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TPFIT_WITH_OCC "Build the OpenCASCADE baselines (solvers/occ)" ON)
option(TPFIT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TPFIT_BUILD_BENCHMARKS "Build the Google Benchmark binaries" ON)
option(TPFIT_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres 2.1 REQUIRED)
find_package(gflags REQUIRED)
find_package(glog REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)

include(GNUInstallDirs)
include(cmake/TpfitModule.cmake)

add_compile_options(-Wall -Wextra)

tpfit_module(base DEPS glog::glog Threads::Threads)
tpfit_module(geometry DEPS tpfit_base Eigen3::Eigen)
tpfit_module(toolpath DEPS tpfit_geometry)
tpfit_module(io DEPS tpfit_toolpath)
tpfit_module(evaluation DEPS tpfit_toolpath)
tpfit_module(problems DEPS tpfit_geometry Ceres::ceres)
tpfit_module(solvers EXCLUDE occ DEPS tpfit_problems tpfit_evaluation)
set(TPFIT_PIPELINE_DEPS tpfit_solvers tpfit_io tpfit_evaluation)

if(TPFIT_WITH_OCC)
  find_package(TBB QUIET)  # Debian's OCCT CMake files name libtbb.so
  # The package's version file accepts only an exact match, so check by hand.
  find_package(OpenCASCADE REQUIRED
               COMPONENTS FoundationClasses ModelingData ModelingAlgorithms)
  if(OpenCASCADE_VERSION VERSION_LESS 7.6)
    message(FATAL_ERROR "OpenCASCADE 7.6 or newer needed, found ${OpenCASCADE_VERSION}")
  endif()
  tpfit_module(occ DIR solvers/occ
               DEPS tpfit_solvers TKGeomAlgo TKGeomBase TKG3d TKMath TKernel
               SYSTEM_INCLUDES ${OpenCASCADE_INCLUDE_DIR}
               DEFINES TPFIT_WITH_OCC=1)
  list(APPEND TPFIT_PIPELINE_DEPS tpfit_occ)
endif()

tpfit_module(pipeline DEPS ${TPFIT_PIPELINE_DEPS})
tpfit_module(experiments DEPS tpfit_pipeline yaml-cpp)

# The one library target that apps, tests, benchmarks and other projects link.
add_library(tpfit INTERFACE)
target_link_libraries(tpfit INTERFACE tpfit_experiments)
add_library(tpfit::tpfit ALIAS tpfit)

# Where the project finds its bundled data and scripts at run time (tests, apps).
set(TPFIT_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
set(TPFIT_SCRIPTS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/scripts")

add_subdirectory(apps)

if(TPFIT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(TPFIT_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()
if(TPFIT_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

# Install the library, headers and an exported package so that another
# project can find_package(tpfit) and link tpfit::tpfit.
install(TARGETS tpfit ${TPFIT_MODULE_TARGETS} EXPORT tpfitTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tpfit)
install(EXPORT tpfitTargets NAMESPACE tpfit:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tpfit)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/tpfitConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/tpfitConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tpfit)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/tpfitConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/tpfitConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/tpfitConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tpfit)
