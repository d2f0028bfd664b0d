# A downstream project: uses an installed gridnav through find_package only.
#   cmake -S tests/consumer -B build/consumer -DCMAKE_PREFIX_PATH=<gridnav install prefix>
cmake_minimum_required(VERSION 3.18)
project(gridnav_consumer LANGUAGES CXX)
find_package(gridnav 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE gridnav::core)
