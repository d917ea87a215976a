cmake_minimum_required(VERSION 3.22)
project(sphereguard VERSION 0.1.0 LANGUAGES CXX)

# Optimized with debug info unless the caller chose otherwise: fits and simulations are
# slow in Debug, and a backtrace from a user's crash should still be readable.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SPHEREGUARD_BUILD_TESTS "Build the test suite" ON)
option(SPHEREGUARD_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(SPHEREGUARD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SPHEREGUARD_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(SPHEREGUARD_RUNTIME_ONLY "Build only the runtime library (kinematics, config, runtime)" OFF)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# The checking builds (sanitizers, fuzzing) compile at -O1 with line tables only, which the
# sanitizers' reports need and which takes 40% of the time -O2 -g does: the CI builds the
# project three times on two cores. They also keep assert() and Eigen's index checks on
# (-UNDEBUG), so that an out-of-range read fails where it happens, not as a NaN later.
if(SPHEREGUARD_SANITIZE)
  add_compile_options(-O1 -g1 -UNDEBUG -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SPHEREGUARD_FUZZ)
  # libFuzzer's coverage instrumentation (and the sanitizers) in every library the fuzz
  # targets link, not only in the targets themselves; fuzz/ adds -fsanitize=fuzzer's main.
  add_compile_options(-O1 -g1 -UNDEBUG -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)

# Every project header is included by its library's path under the prefix the installed
# ones keep: #include "sphereguard/runtime/controller.h" in the tree is
# <sphereguard/runtime/controller.h> installed. The build tree's include root holds one
# symbolic link, sphereguard -> src/, so the sources stay in src/<library>/.
set(SG_INCLUDE_ROOT ${PROJECT_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${SG_INCLUDE_ROOT})
if(NOT EXISTS ${SG_INCLUDE_ROOT}/sphereguard)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/src ${SG_INCLUDE_ROOT}/sphereguard SYMBOLIC)
endif()

# One library target per folder of src/, in the order of DESIGN.md section 3 (lowest first).
add_subdirectory(src/common)
add_subdirectory(src/kinematics)
add_subdirectory(src/config)
add_subdirectory(src/runtime)
if(NOT SPHEREGUARD_RUNTIME_ONLY)
  # NLopt for the fitter (src/fit) and the tuner (src/sim), each only inside its .cpp files.
  # Debian ships the C library (NLopt::nlopt) and the one built with its C++ algorithms
  # (NLopt::nlopt_cxx); both export the C API used here.
  find_package(NLopt REQUIRED CONFIG)
  if(TARGET NLopt::nlopt)
    set(SG_NLOPT_TARGET NLopt::nlopt)
  else()
    set(SG_NLOPT_TARGET NLopt::nlopt_cxx)
  endif()
  add_subdirectory(src/robot)
  add_subdirectory(src/geometry)
  add_subdirectory(src/fit)
  add_subdirectory(src/model)
  add_subdirectory(src/sim)
  add_subdirectory(src/report)
  add_subdirectory(src/cli)
endif()

if(SPHEREGUARD_BUILD_TESTS AND NOT SPHEREGUARD_RUNTIME_ONLY)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SPHEREGUARD_BUILD_BENCHMARKS AND NOT SPHEREGUARD_RUNTIME_ONLY)
  add_subdirectory(bench)
endif()
if(SPHEREGUARD_FUZZ)
  add_subdirectory(fuzz)
endif()

include(cmake/install.cmake)
include(cmake/docs.cmake)
