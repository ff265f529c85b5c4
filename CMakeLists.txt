cmake_minimum_required(VERSION 3.25)
project(graindrag VERSION 0.1.0 LANGUAGES CXX)

option(GRAINDRAG_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GRAINDRAG_BUILD_BENCHMARKS "Build Google Benchmark micro-benchmarks" OFF)
option(GRAINDRAG_ENABLE_OPENMP "Parallelise the force and integration loops with OpenMP" ON)
option(GRAINDRAG_WERROR "Treat warnings as errors" OFF)
option(GRAINDRAG_ENABLE_MPI "Let sweeps scale out over MPI ranks (needs OpenMPI)" ON)
option(GRAINDRAG_NATIVE "Tune for the build machine (-march=native); OFF gives a portable binary" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(fmt REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
if(GRAINDRAG_ENABLE_OPENMP)
  find_package(OpenMP REQUIRED)
endif()
if(GRAINDRAG_ENABLE_MPI)
  find_package(MPI COMPONENTS CXX)
  if(NOT MPI_CXX_FOUND)
    message(STATUS "MPI not found: sweeps run on one machine only")
    set(GRAINDRAG_ENABLE_MPI OFF)
  endif()
endif()

# Common compile settings for every graindrag target.
add_library(graindrag_options INTERFACE)
target_compile_features(graindrag_options INTERFACE cxx_std_20)
# -fno-math-errno: sqrt never sets errno, so it is one instruction and loops with it vectorise
# (results are unchanged: only the errno side effect of sqrt of a negative number goes).
target_compile_options(graindrag_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -fno-math-errno
  $<$<BOOL:${GRAINDRAG_WERROR}>:-Werror>
  $<$<AND:$<CONFIG:Release>,$<BOOL:${GRAINDRAG_NATIVE}>>:-O3 -march=native>
  $<$<AND:$<CONFIG:Release>,$<NOT:$<BOOL:${GRAINDRAG_NATIVE}>>>:-O3>)
if(GRAINDRAG_ENABLE_OPENMP)
  target_link_libraries(graindrag_options INTERFACE OpenMP::OpenMP_CXX)
  target_compile_definitions(graindrag_options INTERFACE GRAINDRAG_OPENMP=1)
endif()

execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  OUTPUT_VARIABLE GRAINDRAG_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT GRAINDRAG_GIT_REVISION)
  set(GRAINDRAG_GIT_REVISION "unknown")
endif()

add_subdirectory(src)

if(GRAINDRAG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GRAINDRAG_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
