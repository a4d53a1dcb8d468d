# The reference (fastpow.cpp), the instruction's emulation, and the
# vector-function ABI variants a vectorizing compiler calls (vector_abi_*):
# each ISA's file compiled for that ISA alone.
set(vector_sources)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  # Compiled by the project's clang whatever the C++ compiler: GCC 12 makes
  # these 40% longer (each vector constant from an immediate through a
  # general register), which left a GCC loop at 5.5x powf at x86-64-v3 and
  # 8.6x at AVX-512 where clang's code gives 7.9x and 14x (fastpow_gcc_bench).
  foreach(isa sse2:-msse2 avx:-mavx avx2:-mavx2 avx512:-mavx512f)
    string(REPLACE ":" ";" parts ${isa})
    list(GET parts 0 name)
    list(GET parts 1 flag)
    set(src ${CMAKE_CURRENT_SOURCE_DIR}/vector_abi_${name}.cpp)
    set(obj ${CMAKE_CURRENT_BINARY_DIR}/vector_abi_${name}.o)
    add_custom_command(OUTPUT ${obj}
      COMMAND ${FASTPOW_CLANG} --driver-mode=g++ -O2 -std=c++17 -fPIC ${flag} -ffp-contract=off
              -fno-fast-math -Wno-psabi -DFASTPOW_RUNTIME_BUILD -I${CMAKE_SOURCE_DIR}/include
              -MD -MF ${obj}.d -c ${src} -o ${obj}
      DEPENDS ${src} DEPFILE ${obj}.d
      COMMENT "Compiling the runtime's vector_abi_${name}.cpp (${flag}) with clang" VERBATIM)
    list(APPEND vector_sources ${obj})
  endforeach()
  set_source_files_properties(${vector_sources} PROPERTIES EXTERNAL_OBJECT TRUE GENERATED TRUE)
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
