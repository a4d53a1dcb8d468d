# A user's project, built against an installed Fastpow: find_package, one
# fastpow_enable call, and the runtime to check the compiled code against.
cmake_minimum_required(VERSION 3.20)
project(FastpowUser LANGUAGES C CXX)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release) # -O0 marks every function optnone: no pass runs.
endif()
find_package(Fastpow REQUIRED)

add_executable(shade main.c shade.c)
fastpow_enable(shade VARIANT fmul)
target_link_libraries(shade PRIVATE Fastpow::runtime m)
