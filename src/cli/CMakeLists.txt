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
  curobo_export.cpp
  import_command.cpp
  control_model_builder.cpp
  control_model_source.cpp
  setup_options.cpp
  sim_command.cpp
  validate_command.cpp
  report_command.cpp
  report_writer.cpp
  tune_command.cpp)
target_link_libraries(sphereguard PRIVATE CLI11::CLI11 sphereguard::common sphereguard::robot sphereguard::fit
  sphereguard::config sphereguard::sim sphereguard::report)
# The executable sits at build/sphereguard, where the README and scripts expect it.
set_target_properties(sphereguard PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
