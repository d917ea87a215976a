# Error vocabulary and atomic file output, shared by every layer (see README "Architecture").
add_library(sphereguard_common error.cpp atomic_file.cpp sha256.cpp)
add_library(sphereguard::common ALIAS sphereguard_common)
target_include_directories(sphereguard_common PUBLIC
  $<BUILD_INTERFACE:${SG_INCLUDE_ROOT}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(sphereguard_common PROPERTIES EXPORT_NAME common OUTPUT_NAME sphereguard_common)

# The one parallel loop of the tool side (fit, sim, report), on oneTBB. Its own target, not
# part of the installed runtime, so that a robot controller never needs TBB.
find_package(TBB REQUIRED)
add_library(sphereguard_parallel parallel_for.cpp)
add_library(sphereguard::parallel ALIAS sphereguard_parallel)
target_include_directories(sphereguard_parallel PUBLIC $<BUILD_INTERFACE:${SG_INCLUDE_ROOT}>)
target_link_libraries(sphereguard_parallel PRIVATE TBB::tbb)
