# The command-line application: configuration, run directories, progress, commands.
file(READ ${PROJECT_SOURCE_DIR}/configs/default.toml GRAINDRAG_DEFAULT_CONFIG)
configure_file(default_config.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/default_config.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/configs/default.toml)
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.hpp @ONLY)

add_library(graindrag_app STATIC
  config.cpp
  field_sampler.cpp
  progress.cpp
  run_directory.cpp
  commands/run.cpp
  commands/sweep.cpp
  commands/figures.cpp
  commands/fields.cpp
  csv_table.cpp
  sweep_plan.cpp
  sweep_report.cpp
  mpi_context.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/default_config.cpp)
target_include_directories(graindrag_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(graindrag_app PUBLIC graindrag::io graindrag::analysis PRIVATE fmt::fmt tomlplusplus::tomlplusplus
  nlohmann_json::nlohmann_json)

target_compile_definitions(graindrag_app PRIVATE GRAINDRAG_FIGURE_SCRIPTS="${PROJECT_SOURCE_DIR}/scripts/figures")
if(GRAINDRAG_ENABLE_MPI)
  target_link_libraries(graindrag_app PRIVATE MPI::MPI_CXX)
  target_compile_definitions(graindrag_app PRIVATE GRAINDRAG_MPI=1)
endif()

add_executable(graindrag main.cpp huge_pages.cpp)
target_link_libraries(graindrag PRIVATE graindrag_app CLI11::CLI11 fmt::fmt)
set_target_properties(graindrag PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
