# The sphereguard command. Each subcommand is one <name>_command.cpp.
find_package(CLI11 REQUIRED)
add_executable(sphereguard
  main.cpp
  inspect_command.cpp
  make_demo_robot_command.cpp
  fit_command.cpp
  init_command.cpp
  compare_command.cpp
  export_command.cpp
  import_command.cpp
  console.cpp
  exit_codes.cpp
  setup_options.cpp
  sim_command.cpp
  validate_command.cpp
  report_command.cpp
  provenance.cpp
  tune_command.cpp)
target_link_libraries(sphereguard PRIVATE CLI11::CLI11 sphereguard::common sphereguard::robot sphereguard::fit
  sphereguard::config sphereguard::model sphereguard::sim sphereguard::report)
# The command's own code parses flags and prints; every heavy loop is in the libraries. At
# -O1 -g1 its files compile in half the time (CLI11 is header-only and instantiated in each).
if(CMAKE_BUILD_TYPE MATCHES "Rel")
  target_compile_options(sphereguard PRIVATE -O1 -g1)
endif()
# The executable sits at build/sphereguard, where the README and scripts expect it.
set_target_properties(sphereguard PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The report's provenance names the version and the commit this build was configured from.
find_package(Git QUIET)
set(SG_COMMIT "")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    OUTPUT_VARIABLE SG_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()
set_source_files_properties(provenance.cpp PROPERTIES
  COMPILE_DEFINITIONS "SG_VERSION=\"${PROJECT_VERSION}\";SG_COMMIT=\"${SG_COMMIT}\"")
