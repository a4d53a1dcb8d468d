# The reference (fastpow.cpp), the instruction's emulation, and the
# vector-function ABI variants a vectorizing compiler calls (vector_abi_*):
# each ISA's file compiled for that ISA alone.
set(vector_sources)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(vector_sources vector_abi_sse2.cpp vector_abi_avx.cpp vector_abi_avx2.cpp
                     vector_abi_avx512.cpp)
  set_source_files_properties(vector_abi_sse2.cpp PROPERTIES COMPILE_OPTIONS "-msse2")
  set_source_files_properties(vector_abi_avx.cpp PROPERTIES COMPILE_OPTIONS "-mavx")
  set_source_files_properties(vector_abi_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2")
  set_source_files_properties(vector_abi_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f")
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64)$")
  set(vector_sources vector_abi_neon.cpp)
endif()
add_library(fastpow_runtime STATIC fastpow.cpp xfastpow_emulation.cpp ${vector_sources})
target_include_directories(fastpow_runtime PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include>
                           $<INSTALL_INTERFACE:include>)
# The reference's float steps (one multiply, conversions) must be the IEEE
# operations the emitted IR performs: no contraction, no fast-math. (-Wno-psabi:
# the vector types of the widths a file does not use draw GCC's ABI notes.)
target_compile_options(fastpow_runtime PRIVATE -ffp-contract=off -fno-fast-math
                       $<$<CXX_COMPILER_ID:GNU>:-Wno-psabi>)
target_compile_definitions(fastpow_runtime PRIVATE FASTPOW_RUNTIME_BUILD)
set_target_properties(fastpow_runtime PROPERTIES EXPORT_NAME runtime) # Fastpow::runtime
