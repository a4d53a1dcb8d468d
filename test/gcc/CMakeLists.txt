# The runtime as a vector math library for GCC: loops.c built by Debian's
# GCC 12 with -O3 -fopenmp-simd calls the runtime's vector variants (the
# object is checked for the variant's name), and check.c compares every
# lane with the scalar reference. x86-64 at -march=x86-64-v3 (AVX2: the 'd'
# variants; skipped on a CPU without AVX2) and -march=native; AArch64 (the
# 'n' variants) cross-compiled and run under qemu-aarch64, with the runtime
# built by GCC for it. Not in the sanitizer build (the runtime there is
# instrumented; these objects are not).
if(FASTPOW_SANITIZE)
  return()
endif()
find_program(FASTPOW_GCC NAMES gcc-12 gcc)
find_program(FASTPOW_NM_HOST NAMES nm)
if(NOT FASTPOW_GCC OR NOT FASTPOW_NM_HOST)
  message(WARNING "Fastpow: no gcc or nm: the GCC vector-variant tests are skipped")
  return()
endif()
set(dir ${CMAKE_CURRENT_SOURCE_DIR})
set(out ${CMAKE_CURRENT_BINARY_DIR})
set(inc -I${CMAKE_SOURCE_DIR}/include)

# name, flags, the variant the loop must call (a regular expression)
set(configs)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  list(APPEND configs "v3|-march=x86-64-v3|_ZGVdN8vv_fastpowf_fmul|avx2"
                      "native|-march=native|_ZGV[bcde]N[0-9]+vv_fastpowf_fmul|")
endif()
foreach(config ${configs})
  string(REPLACE "|" ";" parts "${config}")
  list(GET parts 0 name)
  list(GET parts 1 march)
  list(GET parts 2 variant)
  list(GET parts 3 needs)
  set(needs_flag)
  if(needs)
    set(needs_flag "-DFASTPOW_NEEDS=\"${needs}\"")
  endif()
  add_custom_command(OUTPUT ${out}/loops_${name}.o
    COMMAND ${FASTPOW_GCC} -O3 -fopenmp-simd ${march} ${inc} -c ${dir}/loops.c -o ${out}/loops_${name}.o
    DEPENDS ${dir}/loops.c ${CMAKE_SOURCE_DIR}/include/fastpow/fastpow.h
    COMMENT "Compiling test/gcc/loops.c with GCC ${march}" VERBATIM)
  add_custom_command(OUTPUT ${out}/check_${name}
    COMMAND ${FASTPOW_GCC} -O2 -fno-tree-vectorize ${needs_flag} ${inc} -c ${dir}/check.c
            -o ${out}/check_${name}.o
    COMMAND ${FASTPOW_GCC} ${out}/check_${name}.o ${out}/loops_${name}.o
            $<TARGET_FILE:fastpow_runtime> -lstdc++ -lm -o ${out}/check_${name}
    DEPENDS ${dir}/check.c ${out}/loops_${name}.o fastpow_runtime
    COMMENT "Linking the GCC vector-variant check (${name})" VERBATIM)
  add_custom_target(fastpow-gcc-${name} ALL DEPENDS ${out}/check_${name})
  add_test(NAME gcc-vector-${name}
    COMMAND sh -c "${FASTPOW_NM_HOST} ${out}/loops_${name}.o | grep -Eq ' U ${variant}$' || { echo 'loops.c calls no ${variant}:'; ${FASTPOW_NM_HOST} ${out}/loops_${name}.o; exit 1; }; exec ${out}/check_${name}")
  set_tests_properties(gcc-vector-${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
    PASS_REGULAR_EXPRESSION "gcc-vector: [0-9]+ results checked against the scalar reference, 0 mismatches")
endforeach()

# AArch64: the runtime built by GCC for it (the 'n' variants), the loops and
# the check, linked statically, run under qemu-aarch64.
find_program(FASTPOW_AARCH64_GCC aarch64-linux-gnu-gcc)
find_program(FASTPOW_AARCH64_GXX aarch64-linux-gnu-g++)
find_program(FASTPOW_QEMU_AARCH64 qemu-aarch64)
if(NOT FASTPOW_AARCH64_GCC OR NOT FASTPOW_AARCH64_GXX OR NOT FASTPOW_QEMU_AARCH64)
  message(WARNING "Fastpow: no aarch64-linux-gnu-gcc/g++ or qemu-aarch64: the AArch64 "
                  "GCC vector-variant test is skipped")
  return()
endif()
set(rt_objects)
foreach(src fastpow xfastpow_emulation vector_abi_neon)
  add_custom_command(OUTPUT ${out}/a64_rt_${src}.o
    COMMAND ${FASTPOW_AARCH64_GXX} -O2 -std=c++17 -ffp-contract=off -fno-fast-math
            -DFASTPOW_RUNTIME_BUILD ${inc} -MD -MF ${out}/a64_rt_${src}.o.d
            -c ${CMAKE_SOURCE_DIR}/runtime/${src}.cpp -o ${out}/a64_rt_${src}.o
    DEPENDS ${CMAKE_SOURCE_DIR}/runtime/${src}.cpp DEPFILE ${out}/a64_rt_${src}.o.d
    COMMENT "Compiling the runtime's ${src}.cpp for AArch64 with GCC" VERBATIM)
  list(APPEND rt_objects ${out}/a64_rt_${src}.o)
endforeach()
add_custom_command(OUTPUT ${out}/check_aarch64
  COMMAND ${FASTPOW_AARCH64_GCC} -O3 -fopenmp-simd ${inc} -c ${dir}/loops.c -o ${out}/loops_aarch64.o
  COMMAND ${FASTPOW_AARCH64_GCC} -O2 -fno-tree-vectorize ${inc} -c ${dir}/check.c -o ${out}/check_aarch64.o
  COMMAND ${FASTPOW_AARCH64_GXX} -static ${out}/check_aarch64.o ${out}/loops_aarch64.o ${rt_objects}
          -lm -o ${out}/check_aarch64
  DEPENDS ${dir}/loops.c ${dir}/check.c ${rt_objects} ${CMAKE_SOURCE_DIR}/include/fastpow/fastpow.h
  COMMENT "Building the GCC vector-variant check for AArch64" VERBATIM)
add_custom_target(fastpow-gcc-aarch64 ALL DEPENDS ${out}/check_aarch64)
add_test(NAME gcc-vector-aarch64
  COMMAND sh -c "${FASTPOW_NM_HOST} ${out}/loops_aarch64.o | grep -Eq ' U _ZGVnN4vv_fastpowf_fmul$' || { echo 'loops.c calls no _ZGVnN4vv_fastpowf_fmul'; exit 1; }; exec ${FASTPOW_QEMU_AARCH64} ${out}/check_aarch64")
set_tests_properties(gcc-vector-aarch64 PROPERTIES TIMEOUT 600
  PASS_REGULAR_EXPRESSION "gcc-vector: [0-9]+ results checked against the scalar reference, 0 mismatches")
