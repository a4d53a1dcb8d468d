# Execution test: kernels compiled by clang with the plugin, with and without
# -fast-specular, linked against the runtime reference. The cost model is off
# here: this test proves the emitted code's bits wherever the pass may emit
# it (cost.ll and the benchmark show where it chooses to).
set(dir ${CMAKE_CURRENT_SOURCE_DIR})
set(out ${CMAKE_CURRENT_BINARY_DIR})
# The fmul build names its rung: left to the planner, straight-line calls
# with a constant exponent below 256 take the paper's datapath where it is
# the cheaper scalar form, which the paper build checks.
fastpow_compile_kernel(OUTPUT ${out}/kernels_fast.o SOURCE ${dir}/kernels.c
  PREFIX fast FLAGS -O2 -mllvm -fast-specular -mllvm -fast-specular-cost-model=false -mllvm -fast-specular-double
  -mllvm -fast-specular-variant=fmul)
# The named rungs are built with an error budget, so that exponents below 1
# are in scope too (the default build leaves them alone).
set(budget -mllvm -fast-specular-max-abs-error=0.02)
fastpow_compile_kernel(OUTPUT ${out}/kernels_paper.o SOURCE ${dir}/kernels.c
  PREFIX paper FLAGS -O2 -mllvm -fast-specular -mllvm -fast-specular-cost-model=false -mllvm -fast-specular-double
  -mllvm -fast-specular-variant=paper ${budget})
set(rung_objects)
# poly5 for a CPU with FMA: the fused form, against its own reference (the
# test runs it where the CPU has FMA).
fastpow_compile_kernel(OUTPUT ${out}/kernels_poly5fma.o SOURCE ${dir}/kernels.c
  PREFIX poly5fma FLAGS -O2 -march=haswell -mllvm -fast-specular -mllvm -fast-specular-cost-model=false
  -mllvm -fast-specular-double -mllvm -fast-specular-variant=poly5 ${budget})
fastpow_compile_kernel(OUTPUT ${out}/kernels_std_poly5fma.o SOURCE ${dir}/kernels_std.cpp
  PREFIX poly5fma FLAGS -O2 -march=haswell -mllvm -fast-specular -mllvm -fast-specular-cost-model=false
  -mllvm -fast-specular-variant=poly5 ${budget})
list(APPEND rung_objects ${out}/kernels_poly5fma.o ${out}/kernels_std_poly5fma.o)
foreach(rung poly3 poly4 poly5 poly6)
  fastpow_compile_kernel(OUTPUT ${out}/kernels_${rung}.o SOURCE ${dir}/kernels.c
    PREFIX ${rung} FLAGS -O2 -mllvm -fast-specular -mllvm -fast-specular-cost-model=false -mllvm -fast-specular-double
    -mllvm -fast-specular-variant=${rung} ${budget})
  fastpow_compile_kernel(OUTPUT ${out}/kernels_std_${rung}.o SOURCE ${dir}/kernels_std.cpp
    PREFIX ${rung} FLAGS -O2 -mllvm -fast-specular -mllvm -fast-specular-cost-model=false
    -mllvm -fast-specular-variant=${rung} ${budget})
  list(APPEND rung_objects ${out}/kernels_${rung}.o ${out}/kernels_std_${rung}.o)
endforeach()
fastpow_compile_kernel(OUTPUT ${out}/kernels_libm.o SOURCE ${dir}/kernels.c
  PREFIX libm FLAGS -O2)
fastpow_compile_kernel(OUTPUT ${out}/kernels_std_fast.o SOURCE ${dir}/kernels_std.cpp
  PREFIX fast FLAGS -O2 -mllvm -fast-specular -mllvm -fast-specular-cost-model=false
  -mllvm -fast-specular-variant=fmul)
fastpow_compile_kernel(OUTPUT ${out}/kernels_std_paper.o SOURCE ${dir}/kernels_std.cpp
  PREFIX paper FLAGS -O2 -mllvm -fast-specular -mllvm -fast-specular-cost-model=false -mllvm -fast-specular-variant=paper ${budget})
fastpow_compile_kernel(OUTPUT ${out}/kernels_std_libm.o SOURCE ${dir}/kernels_std.cpp
  PREFIX libm FLAGS -O2)
fastpow_compile_kernel(OUTPUT ${out}/kernels_total_fast.o SOURCE ${dir}/kernels_total.c
  PREFIX fast FLAGS -O2 -mllvm -fast-specular -mllvm -fast-specular-cost-model=false -mllvm -fast-specular-policy=total)
# The cost model on, as users build: loop choices resolved both ways.
fastpow_compile_kernel(OUTPUT ${out}/kernels_choice_vec.o SOURCE ${dir}/kernels_choice.c
  PREFIX choice_vec FLAGS -O2 -mllvm -fast-specular)
fastpow_compile_kernel(OUTPUT ${out}/kernels_choice_scalar.o SOURCE ${dir}/kernels_choice.c
  PREFIX choice_scalar FLAGS -O2 -fno-vectorize -fno-slp-vectorize -mllvm -fast-specular)
# The scope rule through -O2 and -O3: exponents below 1 that reach pow
# through a select or a phi stay libm's.
foreach(level O2 O3)
  fastpow_compile_kernel(OUTPUT ${out}/kernels_scope_${level}.o SOURCE ${dir}/kernels_scope.c
    PREFIX scope_${level} FLAGS -${level} -mllvm -fast-specular -mllvm -fast-specular-cost-model=false)
endforeach()
add_executable(fastpow_exec_test ExecTest.cpp
  ${out}/kernels_scope_O2.o ${out}/kernels_scope_O3.o
  ${out}/kernels_choice_vec.o ${out}/kernels_choice_scalar.o
  ${out}/kernels_fast.o ${out}/kernels_paper.o ${out}/kernels_libm.o
  ${out}/kernels_std_fast.o ${out}/kernels_std_paper.o ${out}/kernels_std_libm.o
  ${out}/kernels_total_fast.o ${rung_objects})
target_link_libraries(fastpow_exec_test PRIVATE fastpow_runtime m Threads::Threads)
if(FASTPOW_SANITIZE)
  add_test(NAME exec-bit-exact COMMAND fastpow_exec_test --quick)
else()
  add_test(NAME exec-bit-exact COMMAND fastpow_exec_test)
endif()
