# bench_runtime: one controller tick (FK, Jacobians, β, repulsion, projection, guard) for
# 10+10 and 64+64 spheres, against FCL's exact mesh distance for the same posture.
# FCL is used here only (never in src/runtime), through its CMake package: its pkg-config
# file forces -std=c++11.
find_package(fcl REQUIRED)
add_executable(bench_runtime bench_runtime.cpp)
target_link_libraries(bench_runtime PRIVATE sphereguard::runtime benchmark::benchmark fcl)
target_include_directories(bench_runtime PRIVATE ${PROJECT_SOURCE_DIR}/tests)
set_target_properties(bench_runtime PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# projection_sweep: draws docs/projection_sweep.png, the bounded projection over a sweep of
# the planned speed (report's plots, so OpenCV, which the runtime itself never needs).
add_executable(projection_sweep projection_sweep.cpp)
target_link_libraries(projection_sweep PRIVATE sphereguard::runtime sphereguard::report)
target_include_directories(projection_sweep PRIVATE ${PROJECT_SOURCE_DIR}/tests)
set_target_properties(projection_sweep PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
