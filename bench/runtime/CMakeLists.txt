# bench_runtime: one controller tick (FK, Jacobians, β, repulsion, projection, guard) for
# 10+10 and 64+64 spheres, against FCL's exact mesh distance for the same posture.
# FCL is used here only (never in src/runtime), through its CMake package: its pkg-config
# file forces -std=c++11.
find_package(fcl REQUIRED)
add_executable(bench_runtime bench_runtime.cpp)
target_link_libraries(bench_runtime PRIVATE sphereguard::runtime benchmark::benchmark fcl)
target_include_directories(bench_runtime PRIVATE ${PROJECT_SOURCE_DIR}/tests)
set_target_properties(bench_runtime PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
