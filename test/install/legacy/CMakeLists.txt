# A user's project of the older kind: cmake_minimum_required(VERSION 2.8)
# (policy CMP0057 and every later one unset), project() with its default
# languages (C and C++), C++ sources only, and whatever C compiler CMake
# finds: fastpow_enable checks only the compiler of the target's languages.
cmake_minimum_required(VERSION 2.8)
project(FastpowLegacyUser)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release) # -O0 marks every function optnone: no pass runs.
endif()
find_package(Fastpow REQUIRED)

add_executable(shade_cxx main.cpp shade.cpp)
fastpow_enable(shade_cxx VARIANT fmul)
target_link_libraries(shade_cxx Fastpow::runtime m)
