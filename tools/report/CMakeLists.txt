# fastpow-report: every rung (rung_kernels.c, compiled with the plugin once
# per rung and flag set) beside the peers (peer_kernels.c, sleef_kernels.c,
# compiled without it), timed and measured in one run; plot.py draws the
# PNGs with matplotlib.
find_package(Threads REQUIRED)
find_path(FASTPOW_SLEEF_INCLUDE sleef.h PATH_SUFFIXES x86_64-linux-gnu)
find_library(FASTPOW_SLEEF_LIBRARY sleef)
find_path(FASTPOW_JSON_INCLUDE nlohmann/json.hpp)
find_program(FASTPOW_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT FASTPOW_SLEEF_INCLUDE OR NOT FASTPOW_SLEEF_LIBRARY OR NOT FASTPOW_JSON_INCLUDE)
  message(STATUS "Fastpow: no report tool (needs libsleef-dev and nlohmann-json3-dev)")
  return()
endif()

set(dir ${CMAKE_CURRENT_SOURCE_DIR})
set(out ${CMAKE_CURRENT_BINARY_DIR})
set(flagsets O3 native novec)
set(flags_O3 -O3)
set(flags_native -O3 -march=native)
set(flags_novec -O3 -fno-vectorize -fno-slp-vectorize)

# The rungs, read from the one table (fastpow/Rungs.h).
file(STRINGS ${CMAKE_SOURCE_DIR}/include/fastpow/Rungs.h rung_rows
     REGEX "^ *\\{RungId::[A-Za-z0-9]+, \"[a-z0-9]+\"")
set(rungs)
set(rungs_inc "")
foreach(row ${rung_rows})
  if(row MATCHES "(GPU|ISA) only") # Emitted for NVPTX and AMDGPU, or RISC-V xfastpow, only.
    continue()
  endif()
  string(REGEX REPLACE ".*\"([a-z0-9]+)\".*" "\\1" name "${row}")
  list(APPEND rungs ${name})
  string(APPEND rungs_inc "FASTPOW_RUNG(${name})\n")
endforeach()
file(WRITE ${out}/rungs.inc.tmp "${rungs_inc}")
configure_file(${out}/rungs.inc.tmp ${out}/rungs.inc COPYONLY)

set(objs)
# The rungs at the peers' facts (no exponent guard): -O3 -march=native with
# scenes/equal-facts.scene, the column the Pareto front is drawn on. Where
# the CPU has FMA the polynomial rungs emit their fused form.
foreach(rung ${rungs})
  set(obj ${out}/rung_${rung}_facts.o)
  fastpow_compile_kernel(OUTPUT ${obj} SOURCE ${dir}/rung_kernels.c PREFIX ${rung}_facts
    FLAGS ${flags_native} -mllvm -fast-specular -mllvm -fast-specular-variant=${rung}
          -mllvm -fast-specular-max-abs-error=1 -mllvm -fast-specular-cost-model=false
          -mllvm -fast-specular-scene=${dir}/scenes/equal-facts.scene
    DEPENDS ${dir}/scenes/equal-facts.scene)
  list(APPEND objs ${obj})
endforeach()
foreach(set ${flagsets})
  foreach(rung ${rungs})
    set(obj ${out}/rung_${rung}_${set}.o)
    fastpow_compile_kernel(OUTPUT ${obj} SOURCE ${dir}/rung_kernels.c PREFIX ${rung}_${set}
      FLAGS ${flags_${set}} -mllvm -fast-specular -mllvm -fast-specular-variant=${rung}
            -mllvm -fast-specular-max-abs-error=1 -mllvm -fast-specular-cost-model=false)
    list(APPEND objs ${obj})
  endforeach()
  set(obj ${out}/peers_${set}.o)
  fastpow_compile_kernel(OUTPUT ${obj} SOURCE ${dir}/peer_kernels.c PREFIX peers_${set}
    FLAGS ${flags_${set}} -I${dir} DEPENDS ${dir}/Peers.h)
  list(APPEND objs ${obj})
endforeach()
# The C++ peers, each where its package is installed (the report says which
# are missing); Highway at the static target the flags give.
find_path(FASTPOW_XSIMD_INCLUDE xsimd/xsimd.hpp)
find_path(FASTPOW_EIGEN_INCLUDE Eigen/Core PATH_SUFFIXES eigen3)
find_path(FASTPOW_OIIO_INCLUDE OpenImageIO/fmath.h)
find_path(FASTPOW_HWY_INCLUDE hwy/contrib/math/math-inl.h)
set(cxx_peers_flags -std=c++17 -DHWY_COMPILE_ONLY_STATIC=1)
set(cxx_peers_defs)
set(cxx_peers_rows_XSIMD xsimd)
set(cxx_peers_rows_EIGEN eigen)
set(cxx_peers_rows_OIIO oiio_fast_pow_pos oiio_fast_safe_pow)
set(cxx_peers_rows_HWY hwy)
set(cxx_peers_rows)
foreach(lib XSIMD EIGEN OIIO HWY)
  if(FASTPOW_${lib}_INCLUDE)
    list(APPEND cxx_peers_flags -DFASTPOW_HAVE_${lib} -I${FASTPOW_${lib}_INCLUDE})
    list(APPEND cxx_peers_defs FASTPOW_HAVE_${lib})
    list(APPEND cxx_peers_rows ${cxx_peers_rows_${lib}})
  else()
    message(STATUS "Fastpow report: ${lib} not found: its rows are left out")
  endif()
endforeach()
foreach(set ${flagsets})
  set(obj ${out}/cxx_peers_${set}.o)
  fastpow_compile_kernel(OUTPUT ${obj} SOURCE ${dir}/peer_kernels_cxx.cpp PREFIX cxxpeers_${set}
    FLAGS ${flags_${set}} ${cxx_peers_flags})
  list(APPEND objs ${obj})
endforeach()
foreach(set O3 native)
  set(obj ${out}/libmvec_${set}.o)
  fastpow_compile_kernel(OUTPUT ${obj} SOURCE ${dir}/peer_kernels.c PREFIX libmvec_${set}
    FLAGS ${flags_${set}} -fno-math-errno -fveclib=libmvec -DPEERS_LIBMVEC_ONLY -I${dir}
    DEPENDS ${dir}/Peers.h)
  list(APPEND objs ${obj})
endforeach()
add_library(fastpow_report_sleef OBJECT sleef_kernels.c)
# No -m flags: each vector loop names its ISA (a target attribute), and the
# report picks the widest the CPU runs.
target_compile_options(fastpow_report_sleef PRIVATE -O3)
target_include_directories(fastpow_report_sleef PRIVATE ${FASTPOW_SLEEF_INCLUDE})

add_library(fastpow_report_runtime_simd OBJECT runtime_simd_kernels.c)
target_compile_options(fastpow_report_runtime_simd PRIVATE -O3) # (no -m flags, as SLEEF's)
target_link_libraries(fastpow_report_runtime_simd PRIVATE fastpow_runtime)

add_executable(fastpow-report Report.cpp ${objs} $<TARGET_OBJECTS:fastpow_report_sleef>
               $<TARGET_OBJECTS:fastpow_report_runtime_simd>)
target_include_directories(fastpow-report PRIVATE ${dir} ${out} ${FASTPOW_JSON_INCLUDE}
                           ${LLVM_INCLUDE_DIRS})
target_compile_definitions(fastpow-report PRIVATE ${cxx_peers_defs}
  FASTPOW_PLOT_SCRIPT="${dir}/plot.py" FASTPOW_PYTHON="${FASTPOW_PYTHON}")
llvm_config(fastpow-report USE_SHARED support)
target_link_libraries(fastpow-report PRIVATE fastpow_runtime ${FASTPOW_SLEEF_LIBRARY} mvec m
                      Threads::Threads stdc++)

if(FASTPOW_BUILD_TESTS)
  string(REPLACE ";" "," expect "${cxx_peers_rows}")
  add_test(NAME report-quick
    COMMAND sh -c "$<TARGET_FILE:fastpow-report> --quick --out ${out}/quick > /dev/null && ${FASTPOW_PYTHON} ${dir}/check_report.py ${out}/quick --expect '${expect}'")
  # A scene restricts every metric to its exponents and bases; a bad one is
  # an error naming the line.
  add_test(NAME report-scene
    COMMAND sh ${dir}/test_scene.sh $<TARGET_FILE:fastpow-report> ${dir}/scenes/materials.scene
            ${CMAKE_SOURCE_DIR}/test/lit/Transforms/Inputs/bad.scene ${out})
  # As on a CPU with SSE2 alone: every peer is still there, SLEEF at 4 lanes,
  # and the header says so.
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
    add_test(NAME report-sse2
      COMMAND sh -c "$<TARGET_FILE:fastpow-report> --quick --widest-isa=sse2 --out ${out}/quick-sse2 > /dev/null && ${FASTPOW_PYTHON} ${dir}/check_report.py ${out}/quick-sse2 --isa 'SSE2 (4 float lanes)'")
  endif()
endif()
