# The Fastpow instruction end to end: kernels cross-compiled for riscv64 by
# the clang of this LLVM with -fast-specular-isa=xfastpow, linked statically
# with the runtime built for riscv64, run under qemu-riscv64 through the
# runtime's trap-and-emulate handler, against the paper rung bit for bit.
# Needs Debian's g++-riscv64-linux-gnu (the cross sysroot, with
# libc6-dev-riscv64-cross) and qemu-user; skipped with a warning without
# them. (Not in the sanitizer build: the cross objects are not instrumented.)
find_program(FASTPOW_QEMU_RISCV64 qemu-riscv64)
set(sysroot /usr/riscv64-linux-gnu)
if(FASTPOW_SANITIZE)
  return()
endif()
if(NOT FASTPOW_QEMU_RISCV64 OR NOT EXISTS ${sysroot}/lib/libc.a OR
   NOT EXISTS ${sysroot}/include/c++)
  message(WARNING "Fastpow: no riscv64 cross sysroot or qemu-riscv64 (apt-get install "
                  "g++-riscv64-linux-gnu qemu-user): the xfastpow test is skipped")
  return()
endif()

set(dir ${CMAKE_CURRENT_SOURCE_DIR})
set(out ${CMAKE_CURRENT_BINARY_DIR})
set(rv --target=riscv64-linux-gnu -O2)
set(xfastpow -mllvm -fast-specular -mllvm -fast-specular-isa=xfastpow)
# The exec kernels' exponents below 1 are in scope with a budget.
set(budget -mllvm -fast-specular-max-abs-error=0.02)

# The runtime, as runtime/CMakeLists.txt builds it.
set(runtime_objects)
foreach(src fastpow xfastpow_emulation)
  # (The depfile: the headers too, Datapath.h above all.)
  add_custom_command(OUTPUT ${out}/rt_${src}.o
    COMMAND ${FASTPOW_CLANG} ${rv} -x c++ -std=c++17 -ffp-contract=off -fno-fast-math
            -I${CMAKE_SOURCE_DIR}/include -MD -MF ${out}/rt_${src}.o.d
            -c ${CMAKE_SOURCE_DIR}/runtime/${src}.cpp -o ${out}/rt_${src}.o
    DEPENDS ${CMAKE_SOURCE_DIR}/runtime/${src}.cpp DEPFILE ${out}/rt_${src}.o.d
    COMMENT "Compiling the runtime's ${src}.cpp for riscv64" VERBATIM)
  list(APPEND runtime_objects ${out}/rt_${src}.o)
endforeach()

fastpow_compile_kernel(OUTPUT ${out}/kernels_xfastpow.o SOURCE ${dir}/kernels_xfastpow.c
  PREFIX xk FLAGS ${rv} ${xfastpow})
fastpow_compile_kernel(OUTPUT ${out}/kernels_exec.o SOURCE ${CMAKE_SOURCE_DIR}/test/exec/kernels.c
  PREFIX xf FLAGS ${rv} ${xfastpow} ${budget})
set(render ${CMAKE_SOURCE_DIR}/tools/render)
fastpow_compile_kernel(OUTPUT ${out}/shade_xfastpow.o SOURCE ${render}/shade.c
  PREFIX xf FLAGS ${rv} ${xfastpow} DEPENDS ${render}/phong.h ${render}/scene_abi.h)
# The reference build: the same shading with the paper rung's pow, no plugin.
set(plain_objects)
foreach(src shade_reference XFastpowTest needs_runtime early_constructor)
  add_custom_command(OUTPUT ${out}/${src}.o
    COMMAND ${FASTPOW_CLANG} ${rv} -I${CMAKE_SOURCE_DIR}/include -I${render}
            -c ${dir}/${src}.c -o ${out}/${src}.o
    DEPENDS ${dir}/${src}.c ${render}/phong.h ${render}/scene_abi.h
            ${CMAKE_SOURCE_DIR}/include/fastpow/fastpow.h
    COMMENT "Compiling ${src}.c for riscv64" VERBATIM)
  list(APPEND plain_objects ${out}/${src}.o)
endforeach()

set(objects ${out}/kernels_xfastpow.o ${out}/kernels_exec.o ${out}/shade_xfastpow.o
            ${out}/shade_reference.o ${out}/XFastpowTest.o ${runtime_objects})
add_custom_command(OUTPUT ${out}/xfastpow-test
  COMMAND ${FASTPOW_CLANG} --driver-mode=g++ --target=riscv64-linux-gnu -static
          ${objects} -o ${out}/xfastpow-test
  DEPENDS ${objects} COMMENT "Linking xfastpow-test for riscv64" VERBATIM)
add_custom_command(OUTPUT ${out}/xfastpow-early
  COMMAND ${FASTPOW_CLANG} --driver-mode=g++ --target=riscv64-linux-gnu -static
          ${out}/early_constructor.o ${out}/kernels_xfastpow.o ${runtime_objects} -o ${out}/xfastpow-early
  DEPENDS ${out}/early_constructor.o ${out}/kernels_xfastpow.o ${runtime_objects}
  COMMENT "Linking xfastpow-early for riscv64" VERBATIM)
add_custom_target(fastpow-xfastpow-test ALL
  DEPENDS ${out}/xfastpow-test ${out}/xfastpow-early ${out}/needs_runtime.o)

add_test(NAME xfastpow-qemu COMMAND ${FASTPOW_QEMU_RISCV64} ${out}/xfastpow-test)
set_tests_properties(xfastpow-qemu PROPERTIES
  PASS_REGULAR_EXPRESSION "xfastpow: [0-9]+ results checked against the paper rung, 0 mismatches")
add_test(NAME xfastpow-early-constructor COMMAND ${FASTPOW_QEMU_RISCV64} ${out}/xfastpow-early)
# xfastpow code without the runtime: the link fails, naming what is missing,
# rather than the program stopping at its first instruction.
add_test(NAME xfastpow-needs-runtime
  COMMAND sh -c "out=$(${FASTPOW_CLANG} --target=riscv64-linux-gnu -static ${out}/kernels_xfastpow.o ${out}/needs_runtime.o -lm -o ${out}/xfastpow-no-runtime 2>&1); rc=$?; echo \"$out\"; [ $rc -ne 0 ] && echo \"$out\" | grep -q 'undefined reference to .fastpow_xfastpow_emulation'")

# Instructions per shaded pixel of the paper's scene, three ways
# (tools/xfastpow/count_insns.py; README "The Fastpow instruction"): the
# render loop built with libm's powf, with the software sequence (the
# default rung, fmul; cost model off, so that it is the sequence whatever
# the model says of this generic core), with the paper rung in software
# (whose image the instruction's must equal), and with the instruction.
set(count_flags_libm "")
set(count_flags_software -mllvm -fast-specular -mllvm -fast-specular-cost-model=false)
set(count_flags_paper ${count_flags_software} -mllvm -fast-specular-variant=paper)
set(count_flags_xfastpow ${xfastpow})
set(count_binaries)
foreach(build libm software paper xfastpow)
  fastpow_compile_kernel(OUTPUT ${out}/shade_count_${build}.o SOURCE ${render}/shade.c
    PREFIX count_${build} FLAGS ${rv} ${count_flags_${build}}
    DEPENDS ${render}/phong.h ${render}/scene_abi.h)
  add_custom_command(OUTPUT ${out}/count-${build}
    COMMAND ${FASTPOW_CLANG} ${rv} -I${CMAKE_SOURCE_DIR}/include -Drender=count_${build}_render
            -c ${dir}/count_shading.c -o ${out}/count_shading_${build}.o
    COMMAND ${FASTPOW_CLANG} --driver-mode=g++ --target=riscv64-linux-gnu -static
            ${out}/count_shading_${build}.o ${out}/shade_count_${build}.o ${runtime_objects}
            -o ${out}/count-${build}
    DEPENDS ${dir}/count_shading.c ${out}/shade_count_${build}.o ${runtime_objects}
    COMMENT "Linking count-${build} for riscv64" VERBATIM)
  list(APPEND count_binaries ${out}/count-${build})
endforeach()
add_custom_target(fastpow-xfastpow-counts ALL DEPENDS ${count_binaries})
find_program(FASTPOW_OBJDUMP NAMES llvm-objdump PATHS ${LLVM_TOOLS_BINARY_DIR} NO_DEFAULT_PATH)
find_program(FASTPOW_NM NAMES llvm-nm PATHS ${LLVM_TOOLS_BINARY_DIR} NO_DEFAULT_PATH)
add_test(NAME xfastpow-counts
  COMMAND python3 ${CMAKE_SOURCE_DIR}/tools/xfastpow/count_insns.py --check
          --qemu ${FASTPOW_QEMU_RISCV64} --objdump ${FASTPOW_OBJDUMP} --nm ${FASTPOW_NM}
          libm=${out}/count-libm software=${out}/count-software paper=${out}/count-paper
          xfastpow=${out}/count-xfastpow)
