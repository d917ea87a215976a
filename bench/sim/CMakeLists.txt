# bench_sim: one simulated tick with the mesh ground truth, one whole run, and a validate
# batch on both cores (a smaller batch, extrapolated to the 200-run default), on the demo
# robot and, when SPHEREGUARD_ROBOTS is set, Baxter.
add_executable(bench_sim bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE sphereguard::sim benchmark::benchmark)
target_compile_definitions(bench_sim PRIVATE SPHEREGUARD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(bench_sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
