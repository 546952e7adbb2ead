# A project that uses the installed csc3d package: README's OMPL example (main.cpp), and the
# world's exact check of a path (world_main.cpp). Its first lines are README's CMake block.
# CMakeLists.txt, against `cmake --install build --prefix <prefix>` and -DCMAKE_PREFIX_PATH=<prefix>
cmake_minimum_required(VERSION 3.16)
project(csc3d_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(csc3d CONFIG REQUIRED COMPONENTS core ompl world_ompl)
add_executable(csc3d_consumer main.cpp)
target_link_libraries(csc3d_consumer PRIVATE csc3d::world_ompl)

add_executable(csc3d_world_consumer world_main.cpp)
target_link_libraries(csc3d_world_consumer PRIVATE csc3d::world_ompl)
