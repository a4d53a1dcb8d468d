# Table I on core models (docs/XFASTPOW.md): table1_main.c and two builds of
# table1_pixel.c (libm's powf; the Fastpow instruction) for riscv64 Linux
# with glibc (hard float) and for bare-metal picolibc, rv64 and rv32, with
# and without F. table1.py runs each under qemu, takes the instructions each
# region executed from qemu's log and gives them to llvm-mca on LLVM's
# scheduling models of real cores. ctest xfastpow-table1 checks it runs and
# that the instruction's pixel costs less than libm's everywhere. Needs
# what test/riscv and test/riscv32 need; skipped without it.
if(FASTPOW_SANITIZE)
  return()
endif()
find_program(FASTPOW_QEMU_RISCV64_USER qemu-riscv64)
find_program(FASTPOW_MCA NAMES llvm-mca PATHS ${LLVM_TOOLS_BINARY_DIR} NO_DEFAULT_PATH)
find_program(FASTPOW_MC NAMES llvm-mc PATHS ${LLVM_TOOLS_BINARY_DIR} NO_DEFAULT_PATH)
find_program(FASTPOW_NM NAMES llvm-nm PATHS ${LLVM_TOOLS_BINARY_DIR} NO_DEFAULT_PATH)
if(NOT FASTPOW_QEMU_RISCV64_USER OR NOT EXISTS /usr/riscv64-linux-gnu/lib/libc.a OR
   NOT FASTPOW_QEMU_RISCV32 OR NOT FASTPOW_QEMU_SYSTEM_RISCV64 OR NOT FASTPOW_RISCV_ELF_GCC OR
   NOT EXISTS ${FASTPOW_PICOLIBC}/include/math.h OR NOT FASTPOW_MCA OR NOT FASTPOW_MC)
  message(WARNING "Fastpow: Table I's builds need qemu-user, qemu-system-misc, "
                  "g++-riscv64-linux-gnu, gcc-riscv64-unknown-elf and picolibc-riscv64-unknown-elf; "
                  "xfastpow-table1 is skipped")
  return()
endif()

set(dir ${CMAKE_CURRENT_SOURCE_DIR})
set(render ${CMAKE_SOURCE_DIR}/tools/render)
set(xfastpow -mllvm -fast-specular -mllvm -fast-specular-isa=xfastpow)
set(table1_runs)
# name, target, -march, -mabi, C library
foreach(config glibc-rv64gc:riscv64-linux-gnu:rv64gc:lp64d:glibc
               picolibc-rv64imafdc:riscv64-unknown-elf:rv64imafdc:lp64d:picolibc
               picolibc-rv64im:riscv64-unknown-elf:rv64im:lp64:picolibc
               picolibc-rv32imf:riscv32-unknown-elf:rv32imf:ilp32f:picolibc
               picolibc-rv32im:riscv32-unknown-elf:rv32im:ilp32:picolibc)
  string(REPLACE ":" ";" parts ${config})
  list(GET parts 0 name)
  list(GET parts 1 triple)
  list(GET parts 2 march)
  list(GET parts 3 mabi)
  list(GET parts 4 libc)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${name})
  file(MAKE_DIRECTORY ${out})
  set(flags --target=${triple} -march=${march} -mabi=${mabi} -O2)
  if(libc STREQUAL picolibc)
    list(APPEND flags -isystem ${FASTPOW_PICOLIBC}/include)
    if(march MATCHES "^rv64") # code at 0x80000000: beyond medlow's +-2 GiB
      list(APPEND flags -mcmodel=medany)
    endif()
    fastpow_bare_metal_runtime(OUT runtime_objects DIR ${out} MARCH ${march} FLAGS ${flags})
  else()
    set(runtime_objects)
    foreach(src fastpow xfastpow_emulation)
      add_custom_command(OUTPUT ${out}/rt_${src}.o
        COMMAND ${FASTPOW_CLANG} ${flags} -x c++ -std=c++17 -ffp-contract=off -fno-fast-math
                -I${CMAKE_SOURCE_DIR}/include -MD -MF ${out}/rt_${src}.o.d
                -c ${CMAKE_SOURCE_DIR}/runtime/${src}.cpp -o ${out}/rt_${src}.o
        DEPENDS ${CMAKE_SOURCE_DIR}/runtime/${src}.cpp DEPFILE ${out}/rt_${src}.o.d
        COMMENT "Compiling the runtime's ${src}.cpp for ${name}" VERBATIM)
      list(APPEND runtime_objects ${out}/rt_${src}.o)
    endforeach()
  endif()
  fastpow_compile_kernel(OUTPUT ${out}/pixel_libm.o SOURCE ${dir}/table1_pixel.c
    PREFIX libm FLAGS ${flags} -I${render} DEPENDS ${render}/phong.h ${render}/scene_abi.h)
  fastpow_compile_kernel(OUTPUT ${out}/pixel_xfastpow.o SOURCE ${dir}/table1_pixel.c
    PREFIX xfastpow FLAGS ${flags} -I${render} ${xfastpow} DEPENDS ${render}/phong.h ${render}/scene_abi.h)
  add_custom_command(OUTPUT ${out}/table1_main.o
    COMMAND ${FASTPOW_CLANG} ${flags} -I${CMAKE_SOURCE_DIR}/include -I${render}
            -c ${dir}/table1_main.c -o ${out}/table1_main.o
    DEPENDS ${dir}/table1_main.c ${render}/scene_abi.h ${CMAKE_SOURCE_DIR}/include/fastpow/fastpow.h
    COMMENT "Compiling table1_main.c for ${name}" VERBATIM)
  set(objects ${out}/table1_main.o ${out}/pixel_libm.o ${out}/pixel_xfastpow.o ${runtime_objects})
  if(libc STREQUAL picolibc)
    set(link ${FASTPOW_RISCV_ELF_GCC} -march=${march} -mabi=${mabi} ${FASTPOW_BARE_METAL_LINK}
             ${objects} -lm -o ${out}/table1)
    if(march MATCHES "^rv32")
      set(runner "${FASTPOW_QEMU_RISCV32} ${FASTPOW_BARE_METAL_QEMU_ARGS}")
    else()
      set(runner "${FASTPOW_QEMU_SYSTEM_RISCV64} ${FASTPOW_BARE_METAL_QEMU_ARGS}")
    endif()
  else()
    set(link ${FASTPOW_CLANG} --driver-mode=g++ --target=${triple} -static ${objects} -o ${out}/table1)
    set(runner ${FASTPOW_QEMU_RISCV64_USER})
  endif()
  add_custom_command(OUTPUT ${out}/table1 COMMAND ${link} DEPENDS ${objects}
    COMMENT "Linking Table I's program for ${name}" VERBATIM)
  add_custom_target(fastpow-table1-${name} ALL DEPENDS ${out}/table1)
  string(REPLACE ";" " " runner "${runner}")
  list(APPEND table1_runs "${name}=${out}/table1=${runner}")
endforeach()

add_test(NAME xfastpow-table1
  COMMAND python3 ${dir}/table1.py --check --mca ${FASTPOW_MCA} --mc ${FASTPOW_MC} --nm ${FASTPOW_NM}
          ${table1_runs})
set_tests_properties(xfastpow-table1 PROPERTIES TIMEOUT 900)
