# Execution test: kernels compiled by clang with the plugin, with and without
# -fast-specular, linked against the runtime reference. The cost model is off
# here: this test proves the emitted code's bits wherever the pass may emit
# it (cost.ll and the benchmark show where it chooses to).
set(dir ${CMAKE_CURRENT_SOURCE_DIR})
set(out ${CMAKE_CURRENT_BINARY_DIR})
# fastpow_exec_kernels(DIR dir OUT var FLAGS target-flags...): every build
# of the kernels the execution test links, into DIR, their objects in OUT.
# The FLAGS (a cross target's, or none) go first on every command line. The
# x86-64 fused build (-march=haswell) is the host's own, below.
function(fastpow_exec_kernels)
  cmake_parse_arguments(K "" "DIR;OUT" "FLAGS" ${ARGN})
  set(src ${CMAKE_SOURCE_DIR}/test/exec)
  set(fast -mllvm -fast-specular -mllvm -fast-specular-cost-model=false)
  # The named rungs are built with an error budget, so that exponents below 1
  # are in scope too (the default build leaves them alone).
  set(budget -mllvm -fast-specular-max-abs-error=0.02)
  set(objects)
  macro(kernel name source prefix)
    fastpow_compile_kernel(OUTPUT ${K_DIR}/${name}.o SOURCE ${src}/${source} PREFIX ${prefix}
      FLAGS ${K_FLAGS} ${ARGN})
    list(APPEND objects ${K_DIR}/${name}.o)
  endmacro()
  # The fmul build names its rung: left to the planner, straight-line calls
  # with a constant exponent below 256 take the paper's datapath where it is
  # the cheaper scalar form, which the paper build checks.
  kernel(kernels_fast kernels.c fast -O2 ${fast} -mllvm -fast-specular-double
         -mllvm -fast-specular-variant=fmul)
  kernel(kernels_paper kernels.c paper -O2 ${fast} -mllvm -fast-specular-double
         -mllvm -fast-specular-variant=paper ${budget})
  foreach(rung poly3 poly4 poly5 poly6)
    kernel(kernels_${rung} kernels.c ${rung} -O2 ${fast} -mllvm -fast-specular-double
           -mllvm -fast-specular-variant=${rung} ${budget})
    kernel(kernels_std_${rung} kernels_std.cpp ${rung} -O2 ${fast}
           -mllvm -fast-specular-variant=${rung} ${budget})
  endforeach()
  kernel(kernels_libm kernels.c libm -O2)
  kernel(kernels_std_fast kernels_std.cpp fast -O2 ${fast} -mllvm -fast-specular-variant=fmul)
  kernel(kernels_std_paper kernels_std.cpp paper -O2 ${fast} -mllvm -fast-specular-variant=paper
         ${budget})
  kernel(kernels_std_libm kernels_std.cpp libm -O2)
  kernel(kernels_total_fast kernels_total.c fast -O2 ${fast} -mllvm -fast-specular-policy=total)
  # The total form in loops as users build them: the cost model on (its
  # margin low, so that every vector width takes it), vector variants that
  # branch on the whole vector.
  kernel(kernels_total_loops kernels_total_loops.c total_loops -O2 -mllvm -fast-specular
         -mllvm -fast-specular-policy=total -mllvm -fast-specular-min-gain=0.5)
  # The cost model on, as users build: loop choices resolved both ways.
  kernel(kernels_choice_vec kernels_choice.c choice_vec -O2 -mllvm -fast-specular)
  kernel(kernels_choice_scalar kernels_choice.c choice_scalar -O2 -fno-vectorize
         -fno-slp-vectorize -mllvm -fast-specular)
  # The scope rule through -O2 and -O3: exponents below 1 that reach pow
  # through a select or a phi stay libm's.
  foreach(level O2 O3)
    kernel(kernels_scope_${level} kernels_scope.c scope_${level} -${level} ${fast})
  endforeach()
  set(${K_OUT} ${objects} PARENT_SCOPE)
endfunction()

fastpow_exec_kernels(DIR ${out} OUT kernel_objects)
# poly5 for a CPU with FMA: the fused form, against its own reference (the
# test runs it where the CPU has FMA).
set(budget -mllvm -fast-specular-max-abs-error=0.02)
fastpow_compile_kernel(OUTPUT ${out}/kernels_poly5fma.o SOURCE ${dir}/kernels.c
  PREFIX poly5fma FLAGS -O2 -march=haswell -mllvm -fast-specular -mllvm -fast-specular-cost-model=false
  -mllvm -fast-specular-double -mllvm -fast-specular-variant=poly5 ${budget})
fastpow_compile_kernel(OUTPUT ${out}/kernels_std_poly5fma.o SOURCE ${dir}/kernels_std.cpp
  PREFIX poly5fma FLAGS -O2 -march=haswell -mllvm -fast-specular -mllvm -fast-specular-cost-model=false
  -mllvm -fast-specular-variant=poly5 ${budget})
# The total form's loops at AVX2's eight lanes (run where the CPU has it),
# where a run-time exponent's form clears the margin too (at SSE's four it
# does not).
fastpow_compile_kernel(OUTPUT ${out}/kernels_total_loops_v3.o SOURCE ${dir}/kernels_total_loops.c
  PREFIX total_loops_v3 FLAGS -O2 -march=x86-64-v3 -mllvm -fast-specular
  -mllvm -fast-specular-policy=total -mllvm -fast-specular-min-gain=0.5)
add_executable(fastpow_exec_test ExecTest.cpp ${kernel_objects}
  ${out}/kernels_poly5fma.o ${out}/kernels_std_poly5fma.o ${out}/kernels_total_loops_v3.o)
target_link_libraries(fastpow_exec_test PRIVATE fastpow_runtime m Threads::Threads)
if(FASTPOW_SANITIZE)
  add_test(NAME exec-bit-exact COMMAND fastpow_exec_test --quick)
else()
  add_test(NAME exec-bit-exact COMMAND fastpow_exec_test)
endif()
