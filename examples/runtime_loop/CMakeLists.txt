# A user's control loop built against an installed sphereguard:
#   cmake -S examples/runtime_loop -B build-example -DCMAKE_PREFIX_PATH=<install prefix>
cmake_minimum_required(VERSION 3.22)
project(sphereguard_runtime_loop LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(sphereguard 0.1 REQUIRED)
add_executable(runtime_loop main.cpp)
target_link_libraries(runtime_loop PRIVATE sphereguard::runtime)
