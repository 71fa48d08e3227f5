# A consumer project: find_package(glff) must give glff::glff and glff::osmesa.
cmake_minimum_required(VERSION 3.25)
project(glff_consumer C CXX)
find_package(glff REQUIRED)
add_executable(osmesa_program osmesa_program.c)
target_link_libraries(osmesa_program PRIVATE glff::osmesa GLU)
add_executable(cxx_program cxx_program.cpp)
target_link_libraries(cxx_program PRIVATE glff::glff)
