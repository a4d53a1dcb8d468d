# The reference (fastpow.cpp), the instruction's emulation, and the
# vector-function ABI variants a vectorizing compiler calls (vector_abi_*):
# each ISA's file compiled for that ISA alone.
set(vector_sources)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  # Compiled by the project's clang whatever the C++ compiler: GCC 12 makes
  # these 40% longer (each vector constant from an immediate through a
  # general register), which left a GCC loop at 5.5x powf at x86-64-v3 and
  # 8.6x at AVX-512 where clang's code gives 7.9x and 14x (fastpow_frontends_bench).
  # The scalar entry points too: GCC 12 branches on the underflow, x == 1
  # and the sign of a shift, which random bases mispredict, and even
  # clang's branch-free scalar code fills the integer register file with
  # its many short steps (llvm-mca: 83% of dispatch stalls). In vector
  # registers the same steps run faster: each float entry point is an
  # ifunc (dispatch_x86.cpp) choosing its lane form for AVX-512VL
  # (lane_avx512.cpp) or SSE4.1 (lane_sse41.cpp), else the scalar one.
  # One element at a time against glibc's powf on Zen 5 (best of 40 runs):
  # GCC's scalar code 0.78x, clang's 0.84x, SSE4.1 lanes 0.96x, AVX-512VL
  # lanes 1.04x (docs/FRONTENDS.md). The sanitizer build keeps fastpow.cpp
  # instrumented by the C++ compiler, without dispatch.
  set(clang_sources "vector_abi_sse2|-msse2|" "vector_abi_avx|-mavx|" "vector_abi_avx2|-mavx2|"
                    "vector_abi_avx512|-mavx512f|")
  set(runtime_sources xfastpow_emulation.cpp)
  if(FASTPOW_SANITIZE)
    list(APPEND runtime_sources fastpow.cpp)
  else()
    list(APPEND clang_sources "fastpow|-msse2|-DFASTPOW_LANE_DISPATCH" "dispatch_x86|-msse2|"
                              "lane_sse41|-msse4.1|" "lane_avx512|-mavx512vl|")
  endif()
  foreach(source ${clang_sources})
    string(REPLACE "|" ";" parts "${source}")
    list(GET parts 0 name)
    list(GET parts 1 flag)
    list(GET parts 2 define)
    set(src ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
    set(obj ${CMAKE_CURRENT_BINARY_DIR}/${name}.o)
    add_custom_command(OUTPUT ${obj}
      COMMAND ${FASTPOW_CLANG} --driver-mode=g++ -O2 -std=c++17 -fPIC ${flag} ${define} -ffp-contract=off
              -fno-fast-math -Wno-psabi -DFASTPOW_RUNTIME_BUILD -I${CMAKE_SOURCE_DIR}/include
              -MD -MF ${obj}.d -c ${src} -o ${obj}
      DEPENDS ${src} DEPFILE ${obj}.d
      COMMENT "Compiling the runtime's ${name}.cpp (${flag}) with clang" VERBATIM)
    list(APPEND vector_sources ${obj})
  endforeach()
  set_source_files_properties(${vector_sources} PROPERTIES EXTERNAL_OBJECT TRUE GENERATED TRUE)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64)$")
  set(runtime_sources fastpow.cpp xfastpow_emulation.cpp)
  set(vector_sources vector_abi_neon.cpp)
else()
  set(runtime_sources fastpow.cpp xfastpow_emulation.cpp)
endif()
add_library(fastpow_runtime STATIC ${runtime_sources} ${vector_sources})
target_include_directories(fastpow_runtime PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include>
                           $<INSTALL_INTERFACE:include>)
# The reference's float steps (one multiply, conversions) must be the IEEE
# operations the emitted IR performs: no contraction, no fast-math. (-Wno-psabi:
# the vector types of the widths a file does not use draw GCC's ABI notes.)
target_compile_options(fastpow_runtime PRIVATE -ffp-contract=off -fno-fast-math
                       $<$<CXX_COMPILER_ID:GNU>:-Wno-psabi>)
target_compile_definitions(fastpow_runtime PRIVATE FASTPOW_RUNTIME_BUILD)
set_target_properties(fastpow_runtime PROPERTIES EXPORT_NAME runtime) # Fastpow::runtime
