# Programs outside the project that use an installed v3c through find_package(v3c).
cmake_minimum_required(VERSION 3.25)
project(v3c_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(v3c REQUIRED)
add_executable(count_units main.cpp)
target_link_libraries(count_units PRIVATE v3c::parser)
add_executable(count_pictures count_pictures.cpp)
target_link_libraries(count_pictures PRIVATE v3c::decoder)
