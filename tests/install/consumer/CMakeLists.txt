# A project of a granvisc user: the installed kernel through its CMake package, nothing else.
cmake_minimum_required(VERSION 3.16)
project(granvisc_consumer LANGUAGES CXX)
find_package(granvisc 0.2 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE granvisc::rheology)
