# A project outside ocp_group that links the installed static library.
cmake_minimum_required(VERSION 3.25)
project(ocp_group_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(ocp_group 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE ocp_group::ocp_group)
