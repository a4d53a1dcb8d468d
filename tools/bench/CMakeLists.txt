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

# Every frontend's specular loop, timed in one run by fastpow_frontends_bench
# (docs/FRONTENDS.md) at x86-64-v3 and native: call_rows.c built by GCC 12
# (-O3 -fopenmp-simd), by clang without the plugin ("clang"), with it
# ("plugin": the runtime's variants; "fast": -fast-specular) and without
# vectorization ("scalar"); test/fortran/shade.f90 by flang without and
# with the plugin; test/rust's crate as two cdylibs (rustc without and with it),
# which the bench loads side by side. Where flang or a rustc of this LLVM
# is missing, those rows are left out.
find_program(FASTPOW_BENCH_GCC NAMES gcc-12 gcc)
find_program(FASTPOW_OBJCOPY NAMES objcopy)
if(FASTPOW_BENCH_V3 AND FASTPOW_BENCH_GCC)
  set(call_objs)
  set(call_src ${CMAKE_CURRENT_SOURCE_DIR}/call_rows.c)
  set(call_deps ${call_src} ${CMAKE_SOURCE_DIR}/include/fastpow/fastpow.h)
  set(defs)
  foreach(set v3 native)
    set(march -march=x86-64-v3)
    if(set STREQUAL "native")
      set(march -march=native)
    endif()
    foreach(build gcc clang scalar)
      set(obj ${CMAKE_CURRENT_BINARY_DIR}/call_rows_${build}_${set}.o)
      set(cc ${FASTPOW_CLANG} -O3)
      if(build STREQUAL "gcc")
        set(cc ${FASTPOW_BENCH_GCC} -O3 -fopenmp-simd)
      elseif(build STREQUAL "scalar")
        list(APPEND cc -fno-vectorize -fno-slp-vectorize)
      endif()
      add_custom_command(OUTPUT ${obj}
        COMMAND ${cc} ${march} -I${CMAKE_SOURCE_DIR}/include "-DKERNEL(n)=${build}_${set}_\#\#n"
                -c ${call_src} -o ${obj}
        DEPENDS ${call_deps}
        COMMENT "Compiling call_rows.c (${build}, ${march})" VERBATIM)
      list(APPEND call_objs ${obj})
    endforeach()
    fastpow_compile_kernel(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/call_rows_plugin_${set}.o
      SOURCE ${call_src} PREFIX plugin_${set} FLAGS -O3 ${march} -I${CMAKE_SOURCE_DIR}/include)
    fastpow_compile_kernel(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/call_rows_fast_${set}.o
      SOURCE ${call_src} PREFIX fast_${set} FLAGS -O3 ${march} -I${CMAKE_SOURCE_DIR}/include
      -mllvm -fast-specular)
    list(APPEND call_objs ${CMAKE_CURRENT_BINARY_DIR}/call_rows_plugin_${set}.o
                          ${CMAKE_CURRENT_BINARY_DIR}/call_rows_fast_${set}.o)
    if(FASTPOW_FLANG AND FASTPOW_OBJCOPY)
      foreach(build plain fast)
        set(obj ${CMAKE_CURRENT_BINARY_DIR}/fortran_shade_${build}_${set}.o)
        set(options)
        if(build STREQUAL "fast")
          set(options -fpass-plugin=$<TARGET_FILE:Fastpow> -mllvm -fast-specular)
        endif()
        add_custom_command(OUTPUT ${obj}
          COMMAND ${CMAKE_COMMAND} -E env ${FASTPOW_TOOL_ENV} ${FASTPOW_FLANG} -O3 ${march} ${options}
                  -c ${CMAKE_SOURCE_DIR}/test/fortran/shade.f90 -o ${obj}
          COMMAND ${FASTPOW_OBJCOPY} --redefine-sym fortran_shade_row=flang_${build}_${set}_row
                  --redefine-sym fortran_shade_row_const=flang_${build}_${set}_row_const
                  --redefine-sym fortran_shade_row_per_element=flang_${build}_${set}_row_per_element
                  ${obj}
          DEPENDS ${CMAKE_SOURCE_DIR}/test/fortran/shade.f90 Fastpow
          COMMENT "Compiling test/fortran/shade.f90 with flang (${build}, ${march})" VERBATIM)
        list(APPEND call_objs ${obj})
      endforeach()
      list(APPEND defs FASTPOW_BENCH_FLANG=1)
    endif()
    if(NOT FASTPOW_RUST_SKIP)
      set(cpu x86-64-v3)
      if(set STREQUAL "native")
        set(cpu native)
      endif()
      foreach(build plain fast)
        set(lib ${CMAKE_CURRENT_BINARY_DIR}/librust_${build}_${set}.so)
        set(options)
        if(build STREQUAL "fast")
          set(options -Z llvm-plugins=$<TARGET_FILE:Fastpow>)
        endif()
        add_custom_command(OUTPUT ${lib}
          COMMAND ${CMAKE_COMMAND} -E env RUSTC_BOOTSTRAP=1 FASTPOW_OPTIONS=-fast-specular
                  ${FASTPOW_RUSTC} --edition 2021 --crate-type=cdylib --crate-name rust_${build}_${set}
                  -C opt-level=3 -C codegen-units=1 -C target-cpu=${cpu} ${options}
                  ${CMAKE_SOURCE_DIR}/test/rust/src/lib.rs -o ${lib}
          DEPENDS ${CMAKE_SOURCE_DIR}/test/rust/src/lib.rs Fastpow
          COMMENT "Compiling test/rust's crate as a cdylib with rustc (${build}, ${cpu})" VERBATIM)
        list(APPEND call_objs ${lib})
        list(APPEND defs FASTPOW_BENCH_RUST_${build}_${set}="${lib}")
      endforeach()
      list(APPEND defs FASTPOW_BENCH_RUST=1)
    endif()
  endforeach()
  set_source_files_properties(${call_objs} PROPERTIES EXTERNAL_OBJECT TRUE GENERATED TRUE)
  set(link_objs ${call_objs})
  list(FILTER link_objs EXCLUDE REGEX "[.]so$")
  add_custom_target(fastpow-frontends-bench-inputs DEPENDS ${call_objs})
  add_executable(fastpow_frontends_bench frontends_bench.cpp ${link_objs})
  add_dependencies(fastpow_frontends_bench fastpow-frontends-bench-inputs)
  target_compile_definitions(fastpow_frontends_bench PRIVATE ${defs})
  target_link_libraries(fastpow_frontends_bench PRIVATE fastpow_runtime benchmark::benchmark m ${CMAKE_DL_LIBS})
endif()
