# The benchmark: rows.c compiled by clang under each flag set, plainly
# ("libm"), with -fast-specular ("fast"), with -fast-specular-policy=total
# ("total") and with the cost model off ("inline": every call's sequence
# inline, the yardstick of the shared helpers), all linked into one binary
# that times them in the same run; rows_cxx.cpp, a C++ per-hit shader,
# likewise. On x86-64 the v3 flag set (AVX2, 8 lanes) sits beside native.
find_package(benchmark REQUIRED)
set(objs)
set(flagsets O3 O3_novec native native_novec fastmath fastmath_novec O3_fastmath Os)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  list(APPEND flagsets v3)
  set(FASTPOW_BENCH_V3 ON)
endif()
set(flags_v3 -O3 -march=x86-64-v3)
set(flags_O3 -O3)
set(flags_O3_novec -O3 -fno-vectorize -fno-slp-vectorize)
set(flags_native -O3 -march=native)
set(flags_native_novec -O3 -march=native -fno-vectorize -fno-slp-vectorize)
set(flags_fastmath -O3 -march=native -ffast-math)
set(flags_fastmath_novec -O3 -march=native -ffast-math -fno-vectorize -fno-slp-vectorize)
set(flags_O3_fastmath -O3 -ffast-math)
set(flags_Os -Os)
foreach(set ${flagsets})
  foreach(build libm fast total inline)
    set(flags ${flags_${set}})
    if(NOT build STREQUAL "libm")
      list(APPEND flags -mllvm -fast-specular)
    endif()
    if(build STREQUAL "total")
      list(APPEND flags -mllvm -fast-specular-policy=total)
    elseif(build STREQUAL "inline")
      list(APPEND flags -mllvm -fast-specular-cost-model=false)
    endif()
    foreach(src rows.c rows_cxx.cpp)
      get_filename_component(stem ${src} NAME_WE)
      set(obj ${CMAKE_CURRENT_BINARY_DIR}/${stem}_${build}_${set}.o)
      fastpow_compile_kernel(OUTPUT ${obj} SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/${src}
                             PREFIX ${build}_${set} FLAGS ${flags})
      list(APPEND objs ${obj})
    endforeach()
  endforeach()
endforeach()
add_executable(fastpow_bench Bench.cpp ${objs})
target_link_libraries(fastpow_bench PRIVATE fastpow_runtime benchmark::benchmark m)
if(FASTPOW_BENCH_V3)
  target_compile_definitions(fastpow_bench PRIVATE FASTPOW_BENCH_V3=1)
endif()

# A GCC user's loop (gcc_rows.c, compiled by GCC 12 -O3 -fopenmp-simd at
# x86-64-v3 and native): glibc's powf against the runtime's vector variant,
# timed in one run by fastpow_gcc_bench (docs/PERFORMANCE.md).
find_program(FASTPOW_BENCH_GCC NAMES gcc-12 gcc)
if(FASTPOW_BENCH_V3 AND FASTPOW_BENCH_GCC)
  set(gcc_objs)
  foreach(set v3 native)
    set(march -march=x86-64-v3)
    if(set STREQUAL "native")
      set(march -march=native)
    endif()
    set(obj ${CMAKE_CURRENT_BINARY_DIR}/gcc_rows_${set}.o)
    add_custom_command(OUTPUT ${obj}
      COMMAND ${FASTPOW_BENCH_GCC} -O3 -fopenmp-simd ${march} -I${CMAKE_SOURCE_DIR}/include
              "-DKERNEL(n)=gcc_${set}_\#\#n" -c ${CMAKE_CURRENT_SOURCE_DIR}/gcc_rows.c -o ${obj}
      DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gcc_rows.c ${CMAKE_SOURCE_DIR}/include/fastpow/fastpow.h
      COMMENT "Compiling gcc_rows.c with GCC ${march}" VERBATIM)
    list(APPEND gcc_objs ${obj})
  endforeach()
  add_executable(fastpow_gcc_bench gcc_bench.cpp ${gcc_objs})
  target_link_libraries(fastpow_gcc_bench PRIVATE fastpow_runtime benchmark::benchmark m)
endif()
