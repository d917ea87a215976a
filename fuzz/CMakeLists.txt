# libFuzzer targets (clang only, SPHEREGUARD_FUZZ=ON; scripts/fuzz.sh builds and runs them):
#   fuzz_control_yaml  the control-point YAML reader, then the runtime model and one tick
#   fuzz_urdf          the URDF reader (structural pass + urdfdom)
#   fuzz_mesh          the mesh loader (assimp) on bytes, first byte = claimed format
# Seed corpora: tests/fuzz_corpus/<target minus "fuzz_">/. The same sources are replayed
# over those corpora in every build by tests/reliability (fuzz_corpus_replay_*).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SPHEREGUARD_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

function(sg_add_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()

sg_add_fuzzer(fuzz_control_yaml control_yaml_fuzzer.cpp sphereguard::config sphereguard::runtime)
sg_add_fuzzer(fuzz_urdf urdf_fuzzer.cpp sphereguard::robot)
sg_add_fuzzer(fuzz_mesh mesh_fuzzer.cpp sphereguard::robot)
