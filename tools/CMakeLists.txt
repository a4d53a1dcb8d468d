# Compiles a C source with clang and the plugin: fastpow_compile_kernel(
#   OUTPUT obj SOURCE src PREFIX name FLAGS ...). -DKERNEL(n)=<PREFIX>_n names
# the functions, so one source yields several variants in one binary.
function(fastpow_compile_kernel)
  cmake_parse_arguments(K "" "OUTPUT;SOURCE;PREFIX" "FLAGS;DEPENDS" ${ARGN})
  add_custom_command(OUTPUT ${K_OUTPUT}
    COMMAND ${CMAKE_COMMAND} -E env ${FASTPOW_TOOL_ENV} ${FASTPOW_CLANG} ${FASTPOW_CLANG_PLUGIN_FLAGS} ${K_FLAGS}
            "-DKERNEL(n)=${K_PREFIX}_\#\#n" -fPIC -c ${K_SOURCE} -o ${K_OUTPUT}
    DEPENDS ${K_SOURCE} ${K_DEPENDS} Fastpow
    COMMENT "Compiling ${K_PREFIX} kernels with clang ${K_FLAGS}"
    VERBATIM)
  set_source_files_properties(${K_OUTPUT} PROPERTIES EXTERNAL_OBJECT TRUE GENERATED TRUE)
endfunction()
set(FASTPOW_HAVE_COMPILE_KERNEL ON PARENT_SCOPE)

# Bare-metal RISC-V with Debian's picolibc (picolibc-riscv64-unknown-elf;
# its multilibs cover rv32 and rv64) and gcc-riscv64-unknown-elf's libgcc
# and linker, run under qemu-system-riscv32/64 with semihosting: the runtime
# for one -march/-mabi (fastpow.cpp, xfastpow_machine.cpp and .S: C headers
# only) into the list OUT, and the link and run commands.
set(FASTPOW_PICOLIBC /usr/lib/picolibc/riscv64-unknown-elf CACHE INTERNAL "")
find_program(FASTPOW_RISCV_ELF_GCC riscv64-unknown-elf-gcc)
find_program(FASTPOW_QEMU_RISCV32 qemu-system-riscv32)
find_program(FASTPOW_QEMU_SYSTEM_RISCV64 qemu-system-riscv64)
function(fastpow_bare_metal_runtime)
  cmake_parse_arguments(R "" "OUT;DIR;MARCH" "FLAGS" ${ARGN})
  set(objects)
  foreach(src fastpow.cpp xfastpow_machine.cpp xfastpow_machine.S)
    set(obj ${R_DIR}/rt_${src}.o)
    set(lang)
    if(src MATCHES "[.]cpp$")
      set(lang -x c++ -std=c++17 -fno-exceptions -fno-rtti -nostdinc++ -ffp-contract=off -fno-fast-math)
    endif()
    add_custom_command(OUTPUT ${obj}
      COMMAND ${FASTPOW_CLANG} ${R_FLAGS} ${lang} -I${CMAKE_SOURCE_DIR}/include -MD -MF ${obj}.d
              -c ${CMAKE_SOURCE_DIR}/runtime/${src} -o ${obj}
      DEPENDS ${CMAKE_SOURCE_DIR}/runtime/${src} DEPFILE ${obj}.d
      COMMENT "Compiling the runtime's ${src} for bare-metal ${R_MARCH}" VERBATIM)
    list(APPEND objects ${obj})
  endforeach()
  set(${R_OUT} ${objects} PARENT_SCOPE)
endfunction()
# The qemu virt machine's RAM starts at 0x80000000: code there, data above.
set(FASTPOW_BARE_METAL_LINK --specs=picolibc.specs --oslib=semihost --crt0=semihost
    -Wl,--defsym=__flash=0x80000000 -Wl,--defsym=__flash_size=0x400000
    -Wl,--defsym=__ram=0x80400000 -Wl,--defsym=__ram_size=0x3C00000 CACHE INTERNAL "")
set(FASTPOW_BARE_METAL_QEMU_ARGS -machine virt -m 128M -bios none -nographic -monitor none
    -serial none -semihosting-config enable=on,target=native -kernel CACHE INTERNAL "")

add_subdirectory(demo)
add_subdirectory(accuracy)
add_subdirectory(render)
add_subdirectory(xfastpow)
if(FASTPOW_BUILD_BENCHMARKS)
  add_subdirectory(bench)
  add_subdirectory(report)
endif()
