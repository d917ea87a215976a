# Reliability (issue 8): the bad-input table and the interrupted fit through the real
# `sphereguard` binary, and the replay of the fuzz targets' seed corpora.
sg_add_test(test_reliability
  SOURCES bad_input_test.cpp interrupted_fit_test.cpp unconfigured_robot_test.cpp
  LIBS sphereguard::common)
target_compile_definitions(test_reliability PRIVATE SPHEREGUARD_CLI="$<TARGET_FILE:sphereguard>")
add_dependencies(test_reliability sphereguard)

# fuzz/'s targets with a plain main that runs every file of tests/fuzz_corpus/<target>/
# once: how a gcc build (and CI) checks that no corpus input crashes. Under
# SPHEREGUARD_SANITIZE the replay runs with ASan and UBSan like everything else.
set(_sg_fuzz_dir ${PROJECT_SOURCE_DIR}/fuzz)
set(_sg_fuzz_libs_control_yaml sphereguard::config sphereguard::runtime)
set(_sg_fuzz_libs_urdf sphereguard::robot)
set(_sg_fuzz_libs_mesh sphereguard::robot)
foreach(target control_yaml urdf mesh)
  add_executable(fuzz_replay_${target} ${_sg_fuzz_dir}/${target}_fuzzer.cpp ${_sg_fuzz_dir}/replay_main.cpp)
  target_link_libraries(fuzz_replay_${target} PRIVATE ${_sg_fuzz_libs_${target}})
  add_test(NAME fuzz_corpus_replay_${target}
    COMMAND fuzz_replay_${target} ${PROJECT_SOURCE_DIR}/tests/fuzz_corpus/${target})
  set_tests_properties(fuzz_corpus_replay_${target} PROPERTIES LABELS fuzz TIMEOUT 600)
endforeach()
