# The runtime controller: formulas by hand, the controller end to end, the guard's promise,
# allocation counting, a fuzz run, and the installed package built by a user project.
sg_add_test(test_runtime_controller
  SOURCES formulas_test.cpp controller_test.cpp orthogonal_case_test.cpp yaml_factory_test.cpp projection_test.cpp
    nullspace_test.cpp yielding_test.cpp one_arm_test.cpp pair_scan_test.cpp
  LIBS sphereguard::runtime)

# Own executable: it replaces the global operator new/delete to count allocations.
sg_add_test(test_runtime_allocations SOURCES allocation_test.cpp LIBS sphereguard::runtime)

sg_add_test(test_runtime_guard SOURCES guard_test.cpp guard_property_test.cpp LIBS sphereguard::runtime)

sg_add_test(test_runtime_fuzz SOURCES fuzz_test.cpp LIBS sphereguard::runtime)

# The installed package works for a user project: install (component runtime) to a temp
# prefix, build examples/runtime_loop with find_package(sphereguard), run it.
set(_sg_consumer_flags "")
if(SPHEREGUARD_SANITIZE)
  set(_sg_consumer_flags "-fsanitize=address,undefined")
endif()
add_test(NAME runtime_install_consumer
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
    ${CMAKE_GENERATOR} ${CMAKE_CXX_COMPILER} "${_sg_consumer_flags}")
set_tests_properties(runtime_install_consumer PROPERTIES TIMEOUT 600)
