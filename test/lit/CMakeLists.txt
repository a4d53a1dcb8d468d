# lit + FileCheck tests of the transformation, run through ctest.
if(NOT FASTPOW_LIT OR NOT FASTPOW_FILECHECK OR NOT FASTPOW_OPT OR NOT FASTPOW_CLANG)
  message(FATAL_ERROR "lit, FileCheck, opt and clang of LLVM ${LLVM_VERSION_MAJOR} "
                      "are needed for the tests (llvm-${LLVM_VERSION_MAJOR}-tools, "
                      "clang-${LLVM_VERSION_MAJOR})")
endif()

# The plugin path is known only at generate time: configure, then expand.
set(FASTPOW_PLUGIN_PATH "$<TARGET_FILE:Fastpow>")
list(JOIN FASTPOW_CLANG_PLUGIN_FLAGS " " FASTPOW_CLANG_PLUGIN_FLAGS_STR)
list(JOIN FASTPOW_TOOL_ENV " " FASTPOW_TOOL_ENV_STR)
list(JOIN FASTPOW_LLI_FLAGS " " FASTPOW_LLI_FLAGS_STR)
configure_file(lit.site.cfg.py.in ${CMAKE_CURRENT_BINARY_DIR}/lit.site.cfg.py.tmp @ONLY)
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/lit.site.cfg.py
     INPUT ${CMAKE_CURRENT_BINARY_DIR}/lit.site.cfg.py.tmp)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME lit
  COMMAND ${Python3_EXECUTABLE} ${FASTPOW_LIT} -sv ${CMAKE_CURRENT_BINARY_DIR})
