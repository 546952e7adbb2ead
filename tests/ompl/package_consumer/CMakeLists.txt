# A project that uses the installed csc3d package: the README example (docs/ompl.md), and the
# world's OMPL validity checker (csc3d::world_ompl).
cmake_minimum_required(VERSION 3.16)
project(csc3d_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(csc3d CONFIG REQUIRED COMPONENTS core ompl world_ompl)

add_executable(csc3d_consumer main.cpp)
target_link_libraries(csc3d_consumer PRIVATE csc3d::ompl)

add_executable(csc3d_world_consumer world_main.cpp)
target_link_libraries(csc3d_world_consumer PRIVATE csc3d::world_ompl)
