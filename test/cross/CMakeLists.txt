# The execution test on other ISAs: test/exec's kernels cross-compiled by
# the clang of this LLVM with the plugin, its ExecTest.cpp and the runtime
# reference compiled for the same target, linked statically and run under
# qemu-user at several vector lengths. Every result must equal the
# reference inside the domain and that platform's libm outside it, as on
# x86-64. Needs the cross sysroots (g++-aarch64-linux-gnu,
# g++-riscv64-linux-gnu) and qemu-user 8 or later (Debian 12's 7.2 aborts
# translating some RVV code: bookworm-backports has 10.0); a target whose
# tools are missing is skipped with a warning. (Not in the sanitizer build:
# the cross objects are not instrumented.)
if(FASTPOW_SANITIZE)
  return()
endif()

set(exec ${CMAKE_SOURCE_DIR}/test/exec)
# Inputs per run: the segment edges, the underflow edges, what the guards
# fold, and random bits to this many in all (10^7 natively).
set(FASTPOW_CROSS_INPUTS 150000 CACHE STRING "Inputs per cross-ISA exec run under qemu")

function(fastpow_qemu_version qemu out)
  execute_process(COMMAND ${qemu} --version OUTPUT_VARIABLE text ERROR_QUIET)
  string(REGEX MATCH "version ([0-9]+)" _ "${text}")
  set(${out} "${CMAKE_MATCH_1}" PARENT_SCOPE)
endfunction()

# fastpow_cross_exec(NAME n TARGET triple QEMU prog FLAGS ... CPUS cpu=bits ...)
# builds test/exec for one target and flag set, and adds one test per qemu
# -cpu, each checked to run at its scalable vector length in bits (0: none).
function(fastpow_cross_exec)
  cmake_parse_arguments(X "" "NAME;TARGET;QEMU" "FLAGS;CPUS" ${ARGN})
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${X_NAME})
  file(MAKE_DIRECTORY ${out})
  set(cc --target=${X_TARGET} ${X_FLAGS})
  fastpow_exec_kernels(DIR ${out} OUT objects FLAGS ${cc})
  # The test and the reference: plain clang, no plugin; the reference's
  # float steps without contraction, as runtime/CMakeLists.txt builds it.
  foreach(src ExecTest runtime)
    if(src STREQUAL runtime)
      set(file ${CMAKE_SOURCE_DIR}/runtime/fastpow.cpp)
      set(extra -ffp-contract=off -fno-fast-math)
    else()
      set(file ${exec}/ExecTest.cpp)
      set(extra -DFASTPOW_EXEC_FUSED)
    endif()
    # (The depfile: the headers too, Datapath.h above all.)
    add_custom_command(OUTPUT ${out}/${src}.o
      COMMAND ${FASTPOW_CLANG} ${cc} -O2 -x c++ -std=c++17 ${extra} -I${CMAKE_SOURCE_DIR}/include
              -MD -MF ${out}/${src}.o.d -c ${file} -o ${out}/${src}.o
      DEPENDS ${file} DEPFILE ${out}/${src}.o.d
      COMMENT "Compiling ${src} for ${X_NAME}" VERBATIM)
    list(APPEND objects ${out}/${src}.o)
  endforeach()
  add_custom_command(OUTPUT ${out}/exec-test
    COMMAND ${FASTPOW_CLANG} --driver-mode=g++ ${cc} -static ${objects} -o ${out}/exec-test
    DEPENDS ${objects} COMMENT "Linking the exec test for ${X_NAME}" VERBATIM)
  add_custom_target(fastpow-cross-${X_NAME} ALL DEPENDS ${out}/exec-test)
  foreach(entry ${X_CPUS})
    string(REGEX REPLACE "=([0-9]+)$" "" cpu "${entry}")
    string(REGEX REPLACE "^.*=" "" bits "${entry}")
    set(name cross-${X_NAME}-${bits})
    if(bits STREQUAL 0)
      set(name cross-${X_NAME})
    endif()
    add_test(NAME ${name}
      COMMAND ${X_QEMU} -cpu ${cpu} ${out}/exec-test --vector-bits=${bits}
              --inputs=${FASTPOW_CROSS_INPUTS})
    set_tests_properties(${name} PROPERTIES
      PASS_REGULAR_EXPRESSION "exec: [0-9]+ passed, 0 failed")
  endforeach()
endfunction()

foreach(arch aarch64 riscv64)
  find_program(FASTPOW_QEMU_${arch} qemu-${arch})
  set(qemu ${FASTPOW_QEMU_${arch}})
  set(sysroot /usr/${arch}-linux-gnu)
  set(version 0)
  if(qemu)
    fastpow_qemu_version(${qemu} version)
  endif()
  if(NOT qemu OR version LESS 8 OR NOT EXISTS ${sysroot}/lib/libc.a OR
     NOT EXISTS ${sysroot}/include/c++)
    message(WARNING "Fastpow: no ${arch} cross sysroot or qemu-${arch} 8 or later (apt-get "
                    "install g++-${arch}-linux-gnu, and qemu-user from bookworm-backports): "
                    "the ${arch} exec round is skipped")
    continue()
  endif()
  if(arch STREQUAL aarch64)
    # NEON, then SVE at 128 to 2048 bits (qemu's default vector length for
    # user mode is set by sve-default-vector-length, in bytes). SVE as
    # Neoverse V1 tunes it, where every loop of the kernels vectorizes at a
    # scalable width (a generic armv8-a+sve build keeps most at NEON's 4).
    fastpow_cross_exec(NAME aarch64-neon TARGET aarch64-linux-gnu QEMU ${qemu}
      FLAGS -march=armv8-a CPUS max,sve=off=0)
    fastpow_cross_exec(NAME aarch64-sve TARGET aarch64-linux-gnu QEMU ${qemu}
      FLAGS -mcpu=neoverse-v1 CPUS max,sve-default-vector-length=16=128
      max,sve-default-vector-length=32=256 max,sve-default-vector-length=64=512
      max,sve-default-vector-length=256=2048)
  else()
    fastpow_cross_exec(NAME riscv64 TARGET riscv64-linux-gnu QEMU ${qemu}
      FLAGS -march=rv64gc CPUS rv64=0)
    # RVV's scalable variants need LLVM 22's VFABI names (lib/Compat.h):
    # before it, RVV's guarded loops stay scalar.
    if(LLVM_VERSION_MAJOR LESS 22)
      continue()
    endif()
    fastpow_cross_exec(NAME riscv64-v TARGET riscv64-linux-gnu QEMU ${qemu}
      FLAGS -march=rv64gcv CPUS rv64,v=true,vlen=128=128 rv64,v=true,vlen=256=256
      rv64,v=true,vlen=512=512 rv64,v=true,vlen=1024=1024)
  endif()
endforeach()
