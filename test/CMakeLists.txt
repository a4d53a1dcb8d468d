find_package(Threads REQUIRED)
add_subdirectory(unit)
add_subdirectory(fortran)
add_subdirectory(lit)
add_subdirectory(exec)
add_subdirectory(fuzz)
add_subdirectory(riscv)
add_subdirectory(riscv32)
add_subdirectory(gcc)
add_subdirectory(rust)
add_subdirectory(cross)

# .ci/run must run the README's test command verbatim.
add_test(NAME ci-runs-readme-command
  COMMAND sh -c "grep -qxF \"$(tail -n 1 .ci/run)\" README.md"
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

# The plugin loaded into another LLVM release: a clear line and a non-zero
# exit, never a crash (exit codes from 128 up are signals).
foreach(other 19 20 21 22)
  if(NOT other EQUAL LLVM_VERSION_MAJOR AND EXISTS /usr/lib/llvm-${other}/bin/opt)
    add_test(NAME wrong-llvm-${other}
      COMMAND ${CMAKE_COMMAND} -E env ${FASTPOW_TOOL_ENV} sh -c "out=$(/usr/lib/llvm-${other}/bin/opt -load-pass-plugin=$<TARGET_FILE:Fastpow> -passes=verify -disable-output /dev/null 2>&1); rc=$?; echo \"$out\"; [ $rc -ne 0 ] && [ $rc -lt 128 ] && echo \"$out\" | grep -q -e 'fastpow: this plugin was built for LLVM' -e 'Could not load library'")
  endif()
endforeach()

# A user's project against an installed Fastpow (find_package, fastpow_enable).
# (Not in the sanitizer build: its plugin needs ASan's runtime preloaded.)
find_program(FASTPOW_CLANGXX NAMES clang++ PATHS ${LLVM_TOOLS_BINARY_DIR} NO_DEFAULT_PATH)
if(NOT FASTPOW_SANITIZE AND FASTPOW_CLANGXX)
  add_test(NAME install-example
    COMMAND sh ${CMAKE_SOURCE_DIR}/test/install/run.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}
            ${CMAKE_BINARY_DIR}/install-example ${FASTPOW_CLANG} ${FASTPOW_CLANGXX})
endif()
