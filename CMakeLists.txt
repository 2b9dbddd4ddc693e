cmake_minimum_required(VERSION 3.22)
# C is enabled because PCL's CMake config pulls in VTK, whose targets name MPI::MPI_C.
project(touchgrasp VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TOUCHGRASP_BUILD_TESTS "Build the unit and golden-file tests" ON)
option(TOUCHGRASP_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(TOUCHGRASP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TOUCHGRASP_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

# The fuzz targets' build is sanitized as well (fuzz/, scripts/ci-fuzz.sh).
if(TOUCHGRASP_SANITIZE OR TOUCHGRASP_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # GCC's ASan instrumentation gives false -Wmaybe-uninitialized inside <regex>.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()
if(TOUCHGRASP_FUZZ)
  # libFuzzer's coverage feedback (-fsanitize=fuzzer-no-link, see
  # touchgrasp_module) only in the modules whose readers the fuzz targets
  # drive: its comparison hooks doubled the time of the physics and geometry
  # tests that scripts/ci-sanitize.sh runs in the same build, where no fuzz
  # input ever goes.
  set(TOUCHGRASP_FUZZ_COVERAGE_MODULES core scene hand robot faces grasp)
endif()

# Third-party libraries, each through its own CMake config (Debian 12 packages,
# installed by scripts/install-deps.sh).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(MPI COMPONENTS C)
find_package(PCL 1.12 REQUIRED COMPONENTS common io kdtree search features segmentation)
find_package(CGAL REQUIRED)
find_package(ompl REQUIRED)
# ODE ships only a pkg-config file on Debian 12.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
find_package(urdfdom REQUIRED)
find_package(tinyobjloader REQUIRED CONFIG)  # Debian's libtinyobjloader-dev: the OBJ reader
if(TOUCHGRASP_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(TOUCHGRASP_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# Warnings apply to our code only (third-party headers are included as SYSTEM).
set(TOUCHGRASP_WARNINGS -Wall -Wextra)

# Version string compiled into every tool (--version).
set(TOUCHGRASP_VERSION_STRING "${PROJECT_VERSION}")

include(cmake/touchgrasp.cmake)

add_subdirectory(lib)
add_subdirectory(tools)
if(TOUCHGRASP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TOUCHGRASP_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(TOUCHGRASP_FUZZ)
  add_subdirectory(fuzz)
endif()
