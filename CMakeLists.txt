# granularFoam: chute-flow DEM, synthetic side-view footage, PIV and granular profiles.
#
# Outline
#   1. Project, language standard, warnings, output folders
#   2. Options (GF_*: GF_BUILD_TESTS, GF_WITH_LAMMPS, GF_WITH_OPENMP, GF_WITH_MPI)
#   3. Dependencies: LAMMPS (pkg-config liblammps; only with GF_WITH_LAMMPS), FFTW3 single precision (pkg-config fftw3f),
#      Eigen3, OpenCV, VTK 9, OpenMP, MPI (optional), GoogleTest (tests only)
#   4. Helper functions gf_add_library / gf_add_executable (cmake/GranularFoam.cmake)
#   5. src/ libraries, solvers/, utilities/ (each folder with a CMakeLists.txt is picked up)
#   6. tests/ (unit, CLI, validation) when GF_BUILD_TESTS
cmake_minimum_required(VERSION 3.25)
project(granularFoam VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_DEBUG "-g -O0 -fsanitize=address,undefined -fno-omit-frame-pointer")
set(CMAKE_EXE_LINKER_FLAGS_DEBUG "-fsanitize=address,undefined")
set(CMAKE_SHARED_LINKER_FLAGS_DEBUG "-fsanitize=address,undefined")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

find_package(MPI QUIET COMPONENTS CXX)
option(GF_BUILD_TESTS "Build the unit, CLI and validation tests" ON)
# OFF: everything but the DEM stage (gf_dem, demChuteFoam and the tests that run it), for a
# user with only lab footage, on a machine without liblammps-dev
option(GF_WITH_LAMMPS "Build the DEM stage (demChuteFoam) against LAMMPS" ON)
option(GF_WITH_OPENMP "Thread PIV, rendering and profiles with OpenMP" ON)
if(MPI_CXX_FOUND)
  option(GF_WITH_MPI "Build the MPI-parallel paths (LAMMPS domain decomposition, PIV frame split)" ON)
else()
  option(GF_WITH_MPI "Build the MPI-parallel paths (LAMMPS domain decomposition, PIV frame split)" OFF)
endif()

# ccache (Debian's, installed by Allwmake) when present: the build without LAMMPS that CI makes
# after the full one compiles the same files with the same flags, and gets them from the cache
find_program(GF_CCACHE ccache)
if(GF_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${GF_CCACHE})
  set(CMAKE_C_COMPILER_LAUNCHER ${GF_CCACHE})
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(GranularFoam)

find_package(PkgConfig REQUIRED)
if(GF_WITH_LAMMPS)
  pkg_check_modules(LAMMPS REQUIRED IMPORTED_TARGET liblammps)
endif()
pkg_check_modules(FFTW3F REQUIRED IMPORTED_TARGET fftw3f)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(ZLIB REQUIRED)          # the PNG check of gf_footage (CRC32)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d)
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
if(GF_WITH_OPENMP)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
endif()
if(GF_WITH_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "GF_WITH_MPI is ON but no MPI was found (install libopenmpi-dev)")
endif()

if(GF_WITH_LAMMPS)
  # LAMMPS's pkg-config file points at /usr/include; its headers live one folder deeper.
  find_path(LAMMPS_LIBRARY_H library.h PATH_SUFFIXES lammps HINTS ${LAMMPS_INCLUDE_DIRS} REQUIRED)
  target_include_directories(PkgConfig::LAMMPS INTERFACE ${LAMMPS_LIBRARY_H})
else()
  message(STATUS "GF_WITH_LAMMPS is OFF: no gf_dem, no demChuteFoam, no test that runs the DEM")
endif()

gf_add_subdirectories(src)
gf_add_subdirectories(solvers)
gf_add_subdirectories(utilities)

if(GF_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
