# A GCC user's project against an installed Fastpow: find_package and
# Fastpow::runtime only (no plugin). test/gcc's loops, built with -O3
# -fopenmp-simd, call the runtime's vector variants; check.c compares them
# with the scalar reference.
cmake_minimum_required(VERSION 3.20)
project(FastpowGccUser LANGUAGES C)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
find_package(Fastpow REQUIRED)
set(gcc_tests ${CMAKE_CURRENT_SOURCE_DIR}/../../gcc)
add_executable(gcc_vector ${gcc_tests}/check.c ${gcc_tests}/loops.c)
set_source_files_properties(${gcc_tests}/loops.c PROPERTIES COMPILE_OPTIONS "-O3;-fopenmp-simd")
set_source_files_properties(${gcc_tests}/check.c PROPERTIES COMPILE_OPTIONS "-fno-tree-vectorize")
target_include_directories(gcc_vector PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../support)
target_link_libraries(gcc_vector PRIVATE Fastpow::runtime m stdc++)
