# One static library per layer; each links only the layers below it (docs/ARCHITECTURE.md).

add_library(graindrag_core INTERFACE)
add_library(graindrag::core ALIAS graindrag_core)
target_include_directories(graindrag_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(graindrag_core INTERFACE graindrag_options)

add_library(graindrag_geometry STATIC
  graindrag/geometry/ellipse_closest_point.cpp
  graindrag/geometry/disk_ellipse_contact.cpp)
add_library(graindrag::geometry ALIAS graindrag_geometry)
target_link_libraries(graindrag_geometry PUBLIC graindrag::core)

add_library(graindrag_contact STATIC
  graindrag/contact/contact_params.cpp)
add_library(graindrag::contact ALIAS graindrag_contact)
target_link_libraries(graindrag_contact PUBLIC graindrag::geometry)

add_library(graindrag_engine STATIC
  graindrag/engine/neighbor_list.cpp
  graindrag/engine/forces.cpp
  graindrag/engine/integrator.cpp
  graindrag/engine/packing.cpp
  graindrag/engine/system_builder.cpp
  graindrag/engine/team_balance.cpp
  graindrag/engine/simulation.cpp
  graindrag/engine/simulation_wavefront.cpp
  graindrag/engine/window_snapshot.cpp
  graindrag/engine/contact_records.cpp)
add_library(graindrag::engine ALIAS graindrag_engine)
# The kicks must round the same in kick_disks and in the fused kick-drift (Simulation::run(n) ==
# n × step(), bit for bit): no fused multiply-adds chosen differently per loop by the compiler.
set_source_files_properties(graindrag/engine/integrator.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# Without AVX-512 (a portable build, or a CPU without it) the contact law is a plain loop
# (contact_law in forces.cpp) that GCC vectorises only if it may compute a division or an
# addition whose result a select then drops: it sinks the Coulomb cap's spring reset into a
# branch, and -ftrapping-math keeps the branch. graindrag never unmasks FP exceptions, and every
# value still rounds as IEEE 754 says. +39% (disk-only) and +23% (paper's bed) with
# -march=x86-64-v3 (AVX2), +16% and +12% in the portable build (docs/performance.md, session 8).
# The AVX-512 build keeps
# the default: its kernels are intrinsics, and the flag would change how GCC fuses the scalar
# intruder contacts' multiply-adds, i.e. the last bits of the paper's trajectories.
include(CheckCXXSourceCompiles)
unset(GRAINDRAG_AVX512_KERNELS CACHE)  # checked anew at every configure: it follows GRAINDRAG_NATIVE
if(GRAINDRAG_NATIVE)
  set(CMAKE_REQUIRED_FLAGS "-march=native")
else()
  set(CMAKE_REQUIRED_FLAGS "")
endif()
check_cxx_source_compiles("
#if !defined(__AVX512F__) || !defined(__AVX512VL__)
#error no AVX-512 contact kernels
#endif
int main() { return 0; }" GRAINDRAG_AVX512_KERNELS)
unset(CMAKE_REQUIRED_FLAGS)
if(NOT GRAINDRAG_AVX512_KERNELS)
  set_source_files_properties(graindrag/engine/forces.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
endif()
target_link_libraries(graindrag_engine PUBLIC graindrag::contact PRIVATE fmt::fmt)

add_library(graindrag_io STATIC
  graindrag/io/lammps_data.cpp
  graindrag/io/csv_state.cpp
  graindrag/io/snapshot_writer.cpp
  graindrag/io/contact_network.cpp
  graindrag/io/checkpoint.cpp
  graindrag/io/timeseries.cpp)
add_library(graindrag::io ALIAS graindrag_io)
target_link_libraries(graindrag_io PUBLIC graindrag::engine PRIVATE fmt::fmt)

add_library(graindrag_theory STATIC
  graindrag/theory/collision_model.cpp
  graindrag/theory/flow_past_ellipse.cpp
  graindrag/theory/airy_ellipse.cpp)
add_library(graindrag::theory ALIAS graindrag_theory)
target_link_libraries(graindrag_theory PUBLIC graindrag::core PRIVATE fmt::fmt)

add_library(graindrag_analysis STATIC
  graindrag/analysis/steady_state.cpp
  graindrag/analysis/drag_fit.cpp
  graindrag/analysis/coarse_grain.cpp
  graindrag/analysis/streamlines.cpp
  graindrag/analysis/airy_fit.cpp)
add_library(graindrag::analysis ALIAS graindrag_analysis)
target_link_libraries(graindrag_analysis PUBLIC graindrag::theory PRIVATE Eigen3::Eigen fmt::fmt)
# GCC 12 reports false -Wmaybe-uninitialized inside its own AVX-512 intrinsics when Eigen is
# inlined with -march=native; the warning is not about our code.
target_compile_options(graindrag_analysis PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)

add_subdirectory(app)
