cmake_minimum_required(VERSION 3.25)
project(icesim VERSION 0.1.0 LANGUAGES C CXX)

# icesim: time-domain simulation of ships in broken ice and waves (see README.md, docs/).

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ICESIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ICESIM_BUILD_TESTS "Build the test suite" ON)
option(ICESIM_BUILD_BENCHMARKS "Build the benchmarks (Google Benchmark)" ON)
# The MPI sweep scheduler (icesim sweep --mpi): AUTO builds it when OpenMPI is found, so the default
# build (and CI) tests it; ICESIM_WITH_MPI=ON (preset mpi) requires it.
set(ICESIM_MPI AUTO CACHE STRING "Build the MPI sweep scheduler: AUTO (when OpenMPI is found), ON, OFF")
option(ICESIM_WITH_MPI "Require the MPI sweep scheduler (same as ICESIM_MPI=ON)" OFF)

# Every dependency comes from Debian 12 packages; nothing is downloaded.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS arkode cvode nvecserial)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(yaml-cpp REQUIRED)
find_package(fcl REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
pkg_check_modules(CCD REQUIRED IMPORTED_TARGET ccd)
find_package(Threads REQUIRED)
set(ICESIM_MPI_ENABLED OFF)
if(ICESIM_WITH_MPI OR ICESIM_MPI STREQUAL "ON")
  find_package(MPI REQUIRED COMPONENTS CXX)
  set(ICESIM_MPI_ENABLED ON)
elseif(ICESIM_MPI STREQUAL "AUTO")
  find_package(MPI QUIET COMPONENTS CXX)
  # Only OpenMPI: the tests drive it with OpenMPI's mpirun flags (--oversubscribe).
  if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
    execute_process(COMMAND ${MPIEXEC_EXECUTABLE} --version OUTPUT_VARIABLE mpiexec_version
                    ERROR_QUIET RESULT_VARIABLE mpiexec_status)
    if(mpiexec_status EQUAL 0 AND mpiexec_version MATCHES "Open MPI|OpenRTE")
      set(ICESIM_MPI_ENABLED ON)
    endif()
  endif()
endif()
message(STATUS "icesim: MPI sweep scheduler ${ICESIM_MPI_ENABLED}")

include(cmake/IcesimWarnings.cmake)

execute_process(
  COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  OUTPUT_VARIABLE ICESIM_GIT_HASH
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT ICESIM_GIT_HASH)
  set(ICESIM_GIT_HASH "unknown")
endif()

add_subdirectory(core)
add_subdirectory(hydro)
add_subdirectory(ice)
add_subdirectory(vessel)
add_subdirectory(gear)
add_subdirectory(tools)

if(ICESIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
