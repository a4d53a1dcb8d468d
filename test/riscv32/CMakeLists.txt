# riscv32 as a target: bare-metal rv32im/ilp32 (soft float) and
# rv32imf/ilp32f, with Debian's picolibc (picolibc-riscv64-unknown-elf,
# whose multilibs include rv32) and gcc-riscv64-unknown-elf's libgcc and
# linker. test/riscv's kernels and test program, built by this LLVM's clang
# with -fast-specular-isa=xfastpow, linked with the bare-metal runtime
# (runtime/fastpow.cpp, xfastpow_machine.cpp and .S: the instruction
# emulated in machine mode) and run under qemu-system-riscv32 with
# semihosting, against the paper rung bit for bit. Skipped with a warning
# without those packages; not in the sanitizer build.
if(FASTPOW_SANITIZE)
  return()
endif()
if(NOT FASTPOW_QEMU_RISCV32 OR NOT FASTPOW_RISCV_ELF_GCC OR NOT EXISTS ${FASTPOW_PICOLIBC}/include/math.h)
  message(WARNING "Fastpow: no qemu-system-riscv32, riscv64-unknown-elf-gcc or picolibc "
                  "(apt-get install qemu-system-misc gcc-riscv64-unknown-elf "
                  "picolibc-riscv64-unknown-elf): the riscv32 tests are skipped")
  return()
endif()

set(riscv ${CMAKE_SOURCE_DIR}/test/riscv)
set(render ${CMAKE_SOURCE_DIR}/tools/render)
set(xfastpow -mllvm -fast-specular -mllvm -fast-specular-isa=xfastpow)
set(budget -mllvm -fast-specular-max-abs-error=0.02)
foreach(config rv32im:ilp32 rv32imf:ilp32f)
  string(REPLACE ":" ";" parts ${config})
  list(GET parts 0 march)
  list(GET parts 1 mabi)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${march})
  file(MAKE_DIRECTORY ${out})
  set(rv --target=riscv32-unknown-elf -march=${march} -mabi=${mabi} -O2 -isystem ${FASTPOW_PICOLIBC}/include)

  fastpow_bare_metal_runtime(OUT runtime_objects DIR ${out} MARCH ${march} FLAGS ${rv})

  fastpow_compile_kernel(OUTPUT ${out}/kernels_xfastpow.o SOURCE ${riscv}/kernels_xfastpow.c
    PREFIX xk FLAGS ${rv} ${xfastpow})
  fastpow_compile_kernel(OUTPUT ${out}/kernels_exec.o SOURCE ${CMAKE_SOURCE_DIR}/test/exec/kernels.c
    PREFIX xf FLAGS ${rv} ${xfastpow} ${budget})
  fastpow_compile_kernel(OUTPUT ${out}/shade_xfastpow.o SOURCE ${render}/shade.c
    PREFIX xf FLAGS ${rv} ${xfastpow} DEPENDS ${render}/phong.h ${render}/scene_abi.h)
  set(plain_objects)
  foreach(src shade_reference XFastpowTest)
    add_custom_command(OUTPUT ${out}/${src}.o
      COMMAND ${FASTPOW_CLANG} ${rv} -I${CMAKE_SOURCE_DIR}/include -I${render}
              -c ${riscv}/${src}.c -o ${out}/${src}.o
      DEPENDS ${riscv}/${src}.c ${render}/phong.h ${render}/scene_abi.h
              ${CMAKE_SOURCE_DIR}/include/fastpow/fastpow.h
      COMMENT "Compiling ${src}.c for ${march}" VERBATIM)
    list(APPEND plain_objects ${out}/${src}.o)
  endforeach()

  set(objects ${out}/kernels_xfastpow.o ${out}/kernels_exec.o ${out}/shade_xfastpow.o
              ${plain_objects} ${runtime_objects})
  add_custom_command(OUTPUT ${out}/xfastpow-test.elf
    COMMAND ${FASTPOW_RISCV_ELF_GCC} -march=${march} -mabi=${mabi} ${FASTPOW_BARE_METAL_LINK}
            ${objects} -lm -o ${out}/xfastpow-test.elf
    DEPENDS ${objects} COMMENT "Linking xfastpow-test for ${march} (picolibc)" VERBATIM)
  add_custom_target(fastpow-riscv32-${march} ALL DEPENDS ${out}/xfastpow-test.elf)

  add_test(NAME xfastpow-${march}-qemu
    COMMAND ${FASTPOW_QEMU_RISCV32} ${FASTPOW_BARE_METAL_QEMU_ARGS} ${out}/xfastpow-test.elf)
  set_tests_properties(xfastpow-${march}-qemu PROPERTIES TIMEOUT 600
    PASS_REGULAR_EXPRESSION "xfastpow: [0-9]+ results checked against the paper rung, 0 mismatches")
endforeach()
