# A program outside the libterrain tree, built against the installed package exactly as a user would.
cmake_minimum_required(VERSION 3.22)
project(terrain_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(terrain 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE terrain::terrain)
