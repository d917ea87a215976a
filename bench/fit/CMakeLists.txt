# bench_fit: whole-robot fits on the demo robot and the real robots of SPHEREGUARD_ROBOTS
# (skipped without it).
add_executable(bench_fit bench_fit.cpp)
target_link_libraries(bench_fit PRIVATE sphereguard::fit benchmark::benchmark)
target_compile_definitions(bench_fit PRIVATE SPHEREGUARD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(bench_fit PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
