# The runtime as a vector math library for GCC (and, through the plugin, for
# clang; below): loops.c built by Debian's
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
set(inc -I${CMAKE_SOURCE_DIR}/include -I${CMAKE_SOURCE_DIR}/test/support)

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
    DEPENDS ${dir}/check.c ${CMAKE_SOURCE_DIR}/test/support/check_bits.h ${out}/loops_${name}.o
            fastpow_runtime
    COMMENT "Linking the GCC vector-variant check (${name})" VERBATIM)
  add_custom_target(fastpow-gcc-${name} ALL DEPENDS ${out}/check_${name})
  add_test(NAME gcc-vector-${name}
    COMMAND sh -c "${FASTPOW_NM_HOST} ${out}/loops_${name}.o | grep -Eq ' U ${variant}$' || { echo 'loops.c calls no ${variant}:'; ${FASTPOW_NM_HOST} ${out}/loops_${name}.o; exit 1; }; exec ${out}/check_${name}")
  set_tests_properties(gcc-vector-${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
    PASS_REGULAR_EXPRESSION "gcc-vector: [0-9]+ results checked against the scalar reference, 0 mismatches")
endforeach()

# clang with the plugin loaded calls the same variants (DeclaredVariants.h):
# loops.c built by clang (no -fopenmp-simd, no -fast-specular) against
# check.c; and a user's own `declare simd` functions, user.c built by GCC
# (which defines every variant its declarations name), called from clang's
# loops in user_loops.c (-fopenmp-simd) and checked by user_check.c; then the
# same with user.c built by clang with the plugin, which defines the
# variants clang does not make (DeclaredDefinitions.h), so that a project
# clang builds whole links. Each object is checked for a variant's name.
# x86-64 at the baseline (SSE2), x86-64-v3 (AVX2, skipped without it) and
# -march=native.
set(clang_plugin ${FASTPOW_CLANG} ${FASTPOW_CLANG_PLUGIN_FLAGS})
add_custom_command(OUTPUT ${out}/user.o
  COMMAND ${FASTPOW_GCC} -O2 -fopenmp-simd -ffp-contract=off -c ${dir}/user.c -o ${out}/user.o
  DEPENDS ${dir}/user.c ${dir}/user.h
  COMMENT "Compiling test/gcc/user.c (the user's declare-simd library) with GCC" VERBATIM)
# name, flags, the runtime's variant and the user's the loops must call, the CPU feature
set(clang_configs)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  list(APPEND clang_configs
    "sse2|-march=x86-64|_ZGVbN4vv_fastpowf_fmul|_ZGVbN4vv_shade|"
    "v3|-march=x86-64-v3|_ZGVdN8vv_fastpowf_fmul|_ZGVdM8vv_shade|avx2"
    "native|-march=native|_ZGV[bcde]N[0-9]+vv_fastpowf_fmul|_ZGV[bcde]M[0-9]+vv_shade|")
endif()
foreach(config ${clang_configs})
  string(REPLACE "|" ";" parts "${config}")
  list(GET parts 0 name)
  list(GET parts 1 march)
  list(GET parts 2 runtime_variant)
  list(GET parts 3 user_variant)
  list(GET parts 4 needs)
  set(needs_flag)
  if(needs)
    set(needs_flag "-DFASTPOW_NEEDS=\"${needs}\"")
  endif()
  add_custom_command(OUTPUT ${out}/clang_check_${name} ${out}/clang_user_check_${name}
                            ${out}/clang_defined_check_${name}
    COMMAND ${clang_plugin} -O3 ${march} ${inc} -c ${dir}/loops.c -o ${out}/clang_loops_${name}.o
    COMMAND ${FASTPOW_GCC} -O2 -fno-tree-vectorize ${needs_flag} -DFASTPOW_CHECK_NAME=\"clang-vector\"
            ${inc} -c ${dir}/check.c -o ${out}/clang_check_${name}.o
    COMMAND ${FASTPOW_GCC} ${out}/clang_check_${name}.o ${out}/clang_loops_${name}.o
            $<TARGET_FILE:fastpow_runtime> -lstdc++ -lm -o ${out}/clang_check_${name}
    COMMAND ${clang_plugin} -O3 -fopenmp-simd ${march} -c ${dir}/user_loops.c
            -o ${out}/clang_user_loops_${name}.o
    COMMAND ${FASTPOW_GCC} -O2 -fno-tree-vectorize ${needs_flag} ${inc} -c ${dir}/user_check.c
            -o ${out}/clang_user_check_${name}.o
    COMMAND ${FASTPOW_GCC} ${out}/clang_user_check_${name}.o ${out}/clang_user_loops_${name}.o
            ${out}/user.o -o ${out}/clang_user_check_${name}
    COMMAND ${clang_plugin} -O2 -fopenmp-simd -ffp-contract=off ${march} -c ${dir}/user.c
            -o ${out}/clang_user_${name}.o
    COMMAND ${FASTPOW_GCC} ${out}/clang_user_check_${name}.o ${out}/clang_user_loops_${name}.o
            ${out}/clang_user_${name}.o -o ${out}/clang_defined_check_${name}
    DEPENDS ${dir}/loops.c ${dir}/check.c ${dir}/user_loops.c ${dir}/user_check.c ${dir}/user.h
            ${CMAKE_SOURCE_DIR}/test/support/check_bits.h
            ${out}/user.o fastpow_runtime Fastpow ${CMAKE_SOURCE_DIR}/include/fastpow/fastpow.h
    COMMENT "Building clang's vector-variant checks (${name})" VERBATIM)
  add_custom_target(fastpow-clang-variants-${name} ALL
    DEPENDS ${out}/clang_check_${name} ${out}/clang_user_check_${name})
  add_test(NAME clang-vector-${name}
    COMMAND sh -c "${FASTPOW_NM_HOST} ${out}/clang_loops_${name}.o | grep -Eq ' U ${runtime_variant}$' || { echo 'loops.c calls no ${runtime_variant}:'; ${FASTPOW_NM_HOST} ${out}/clang_loops_${name}.o; exit 1; }; exec ${out}/clang_check_${name}")
  set_tests_properties(clang-vector-${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
    PASS_REGULAR_EXPRESSION "clang-vector: [0-9]+ results checked against the scalar reference, 0 mismatches")
  add_test(NAME clang-declare-simd-${name}
    COMMAND sh -c "${FASTPOW_NM_HOST} ${out}/clang_user_loops_${name}.o | grep -Eq ' U ${user_variant}$' || { echo 'user_loops.c calls no ${user_variant}:'; ${FASTPOW_NM_HOST} ${out}/clang_user_loops_${name}.o; exit 1; }; exec ${out}/clang_user_check_${name}")
  set_tests_properties(clang-declare-simd-${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
    PASS_REGULAR_EXPRESSION "clang-declare-simd: [0-9]+ results checked against the scalar functions, 0 mismatches")
  add_test(NAME clang-declare-simd-defined-${name}
    COMMAND sh -c "${FASTPOW_NM_HOST} ${out}/clang_user_${name}.o | grep -Eq ' W ${user_variant}$' || { echo 'the plugin defined no ${user_variant}:'; ${FASTPOW_NM_HOST} ${out}/clang_user_${name}.o; exit 1; }; exec ${out}/clang_defined_check_${name}")
  set_tests_properties(clang-declare-simd-defined-${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
    PASS_REGULAR_EXPRESSION "clang-declare-simd: [0-9]+ results checked against the scalar functions, 0 mismatches")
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
          ${CMAKE_SOURCE_DIR}/test/support/check_bits.h
  COMMENT "Building the GCC vector-variant check for AArch64" VERBATIM)
add_custom_target(fastpow-gcc-aarch64 ALL DEPENDS ${out}/check_aarch64)
add_test(NAME gcc-vector-aarch64
  COMMAND sh -c "${FASTPOW_NM_HOST} ${out}/loops_aarch64.o | grep -Eq ' U _ZGVnN4vv_fastpowf_fmul$' || { echo 'loops.c calls no _ZGVnN4vv_fastpowf_fmul'; exit 1; }; exec ${FASTPOW_QEMU_AARCH64} ${out}/check_aarch64")
set_tests_properties(gcc-vector-aarch64 PROPERTIES TIMEOUT 600
  PASS_REGULAR_EXPRESSION "gcc-vector: [0-9]+ results checked against the scalar reference, 0 mismatches")

# clang's AArch64 loops (the 'n' variants) against the same runtime objects,
# and the user's library built by GCC for AArch64.
add_custom_command(OUTPUT ${out}/clang_check_aarch64 ${out}/clang_user_check_aarch64
                          ${out}/clang_defined_check_aarch64
  COMMAND ${clang_plugin} --target=aarch64-linux-gnu -O3 ${inc} -c ${dir}/loops.c
          -o ${out}/clang_loops_aarch64.o
  COMMAND ${FASTPOW_AARCH64_GCC} -O2 -fno-tree-vectorize -DFASTPOW_CHECK_NAME=\"clang-vector\"
          ${inc} -c ${dir}/check.c -o ${out}/clang_check_aarch64.o
  COMMAND ${FASTPOW_AARCH64_GXX} -static ${out}/clang_check_aarch64.o ${out}/clang_loops_aarch64.o
          ${rt_objects} -lm -o ${out}/clang_check_aarch64
  COMMAND ${FASTPOW_AARCH64_GCC} -O2 -fopenmp-simd -ffp-contract=off -c ${dir}/user.c
          -o ${out}/user_aarch64.o
  COMMAND ${clang_plugin} --target=aarch64-linux-gnu -O3 -fopenmp-simd -c ${dir}/user_loops.c
          -o ${out}/clang_user_loops_aarch64.o
  COMMAND ${FASTPOW_AARCH64_GCC} -O2 -fno-tree-vectorize ${inc} -c ${dir}/user_check.c
          -o ${out}/clang_user_check_aarch64.o
  COMMAND ${FASTPOW_AARCH64_GCC} -static ${out}/clang_user_check_aarch64.o
          ${out}/clang_user_loops_aarch64.o ${out}/user_aarch64.o -o ${out}/clang_user_check_aarch64
  COMMAND ${clang_plugin} --target=aarch64-linux-gnu -O2 -fopenmp-simd -ffp-contract=off -c ${dir}/user.c
          -o ${out}/clang_user_aarch64.o
  COMMAND ${FASTPOW_AARCH64_GCC} -static ${out}/clang_user_check_aarch64.o
          ${out}/clang_user_loops_aarch64.o ${out}/clang_user_aarch64.o -o ${out}/clang_defined_check_aarch64
  DEPENDS ${dir}/loops.c ${dir}/check.c ${dir}/user.c ${dir}/user.h ${dir}/user_loops.c
          ${dir}/user_check.c ${rt_objects} Fastpow ${CMAKE_SOURCE_DIR}/include/fastpow/fastpow.h
          ${CMAKE_SOURCE_DIR}/test/support/check_bits.h
  COMMENT "Building clang's vector-variant checks for AArch64" VERBATIM)
add_custom_target(fastpow-clang-variants-aarch64 ALL
  DEPENDS ${out}/clang_check_aarch64 ${out}/clang_user_check_aarch64)
add_test(NAME clang-vector-aarch64
  COMMAND sh -c "${FASTPOW_NM_HOST} ${out}/clang_loops_aarch64.o | grep -Eq ' U _ZGVnN4vv_fastpowf_fmul$' || { echo 'loops.c calls no _ZGVnN4vv_fastpowf_fmul'; exit 1; }; exec ${FASTPOW_QEMU_AARCH64} ${out}/clang_check_aarch64")
set_tests_properties(clang-vector-aarch64 PROPERTIES TIMEOUT 600
  PASS_REGULAR_EXPRESSION "clang-vector: [0-9]+ results checked against the scalar reference, 0 mismatches")
add_test(NAME clang-declare-simd-aarch64
  COMMAND sh -c "${FASTPOW_NM_HOST} ${out}/clang_user_loops_aarch64.o | grep -Eq ' U _ZGVn[NM][24]v+_shade$' || { echo 'user_loops.c calls no _ZGVn*_shade'; exit 1; }; exec ${FASTPOW_QEMU_AARCH64} ${out}/clang_user_check_aarch64")
set_tests_properties(clang-declare-simd-aarch64 PROPERTIES TIMEOUT 600
  PASS_REGULAR_EXPRESSION "clang-declare-simd: [0-9]+ results checked against the scalar functions, 0 mismatches")
add_test(NAME clang-declare-simd-defined-aarch64
  COMMAND sh -c "${FASTPOW_NM_HOST} ${out}/clang_user_aarch64.o | grep -Eq ' W _ZGVnN4vv_shade$' || { echo 'the plugin defined no _ZGVnN4vv_shade'; exit 1; }; exec ${FASTPOW_QEMU_AARCH64} ${out}/clang_defined_check_aarch64")
set_tests_properties(clang-declare-simd-defined-aarch64 PROPERTIES TIMEOUT 600
  PASS_REGULAR_EXPRESSION "clang-declare-simd: [0-9]+ results checked against the scalar functions, 0 mismatches")
