find_package(GTest REQUIRED)
include(GoogleTest)

# Shared helpers for tests: where the real robots are, temporary folders.
add_library(sphereguard_test_support INTERFACE)
target_include_directories(sphereguard_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(sphereguard_test_support INTERFACE
  SPHEREGUARD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SPHEREGUARD_BINARY_DIR="${PROJECT_BINARY_DIR}")
target_link_libraries(sphereguard_test_support INTERFACE GTest::gtest GTest::gtest_main sphereguard::common)
# Tests need file:line in a failure or a backtrace, not full debug info, which makes their
# Eigen-heavy translation units compile 1.6 times slower.
target_compile_options(sphereguard_test_support INTERFACE $<$<CONFIG:RelWithDebInfo>:-g1>)

# sg_add_test(NAME SOURCES ... LIBS ... [LABELS ...]): one gtest executable registered with ctest.
function(sg_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE sphereguard_test_support ${ARG_LIBS})
  set(_sg_properties TIMEOUT 1500)
  if(ARG_LABELS)
    list(APPEND _sg_properties LABELS "${ARG_LABELS}")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES ${_sg_properties})
endfunction()

# One folder per src/ target; each is optional while the project grows.
foreach(area common kinematics robot geometry fit config model runtime sim report cli reliability)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
