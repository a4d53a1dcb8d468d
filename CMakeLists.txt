cmake_minimum_required(VERSION 3.20)
project(Fastpow VERSION 0.9.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# LLVM 22 by default; any of 19..22 through -DLLVM_DIR=/usr/lib/llvm-N/lib/cmake/llvm.
if(NOT LLVM_DIR)
  foreach(version 22 21 20 19)
    if(EXISTS /usr/lib/llvm-${version}/lib/cmake/llvm/LLVMConfig.cmake)
      set(LLVM_DIR /usr/lib/llvm-${version}/lib/cmake/llvm)
      break()
    endif()
  endforeach()
endif()
find_package(LLVM REQUIRED CONFIG)
if(LLVM_VERSION_MAJOR VERSION_LESS 19 OR LLVM_VERSION_MAJOR VERSION_GREATER 22)
  message(FATAL_ERROR "Fastpow needs LLVM 19 to 22; found ${LLVM_PACKAGE_VERSION} "
                      "in ${LLVM_DIR}. Point -DLLVM_DIR at a supported one.")
endif()
message(STATUS "Fastpow: LLVM ${LLVM_PACKAGE_VERSION} from ${LLVM_DIR}")

# The clang of the same release compiles the end-to-end tests and benchmarks.
find_program(FASTPOW_CLANG NAMES clang PATHS ${LLVM_TOOLS_BINARY_DIR} NO_DEFAULT_PATH)
find_program(FASTPOW_OPT NAMES opt PATHS ${LLVM_TOOLS_BINARY_DIR} NO_DEFAULT_PATH)
find_program(FASTPOW_FILECHECK NAMES FileCheck PATHS ${LLVM_TOOLS_BINARY_DIR} NO_DEFAULT_PATH)
find_program(FASTPOW_LIT NAMES lit lit.py
  PATHS ${LLVM_TOOLS_BINARY_DIR} ${LLVM_TOOLS_BINARY_DIR}/../build/utils/lit
  NO_DEFAULT_PATH)

option(FASTPOW_BUILD_TESTS "Build the tests" ON)
option(FASTPOW_BUILD_BENCHMARKS "Build the benchmarks" ON)
# The sanitizer build of the test command: the plugin, the runtime and every
# host program under AddressSanitizer and UBSan, every finding fatal. opt
# and clang are not instrumented, so whatever runs them with the plugin
# preloads ASan's runtime (FASTPOW_TOOL_ENV; LLVM's own deliberate leaks at
# exit are not ours to report).
option(FASTPOW_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
set(FASTPOW_TOOL_ENV)
if(FASTPOW_SANITIZE)
  set(FASTPOW_UBSAN -fsanitize=undefined -fno-sanitize-recover=all)
  add_compile_options(-fsanitize=address ${FASTPOW_UBSAN} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address ${FASTPOW_UBSAN})
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE FASTPOW_ASAN_RUNTIME OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(FASTPOW_TOOL_ENV LD_PRELOAD=${FASTPOW_ASAN_RUNTIME} ASAN_OPTIONS=detect_leaks=0)
endif()

# Every lli run of the tests loads the conversions lli's process may lack
# (test/support/lli_helpers.ll), so that what it JITs for the host CPU links
# on every CPU. FASTPOW_LLI_FLAGS adds arguments to each run: to check the
# tests as on another CPU, -mattr=-avx512f,-avx2 (lli keeps the host's
# features whatever -mcpu says).
set(FASTPOW_LLI_HELPERS ${CMAKE_SOURCE_DIR}/test/support/lli_helpers.ll)
set(FASTPOW_LLI_FLAGS "" CACHE STRING "Arguments for every lli run of the tests (a list)")

include_directories(${CMAKE_SOURCE_DIR}/include)
include(cmake/FastpowFrontends.cmake) # flang and rustc, for the tests and the bench

if(FASTPOW_BUILD_TESTS)
  enable_testing() # Before tools/, which adds the report's test.
endif()
add_subdirectory(runtime)
add_subdirectory(lib)
add_subdirectory(tools)
if(FASTPOW_BUILD_TESTS)
  add_subdirectory(test)
  # The Fastpow unit's RTL (hw/README.md): it needs no LLVM, so the test
  # command builds it once (the sanitizer build leaves it to the plain ones).
  option(FASTPOW_BUILD_HW "Build and test the Fastpow unit's RTL (hw/)" ON)
  if(FASTPOW_BUILD_HW AND NOT FASTPOW_SANITIZE)
    add_subdirectory(hw)
  endif()
endif()

# cmake --install: the plugin, the headers, the runtime and a package file,
# so that a project can find_package(Fastpow) and fastpow_enable(target).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(FASTPOW_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/Fastpow)
set(FASTPOW_INSTALL_PLUGIN ${CMAKE_INSTALL_LIBDIR}/fastpow/libFastpow.so)
install(TARGETS Fastpow LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/fastpow)
install(TARGETS fastpow_runtime EXPORT FastpowTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/fastpow DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT FastpowTargets NAMESPACE Fastpow:: DESTINATION ${FASTPOW_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/FastpowConfig.cmake.in
  ${CMAKE_BINARY_DIR}/FastpowConfig.cmake
  INSTALL_DESTINATION ${FASTPOW_INSTALL_CMAKEDIR} PATH_VARS FASTPOW_INSTALL_PLUGIN)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/FastpowConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/FastpowConfig.cmake ${CMAKE_BINARY_DIR}/FastpowConfigVersion.cmake
  DESTINATION ${FASTPOW_INSTALL_CMAKEDIR})
