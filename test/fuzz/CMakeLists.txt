# The bounded differential fuzz run of the test command (seeded, ~1 minute);
# the README gives the longer run.
find_program(FASTPOW_LLI NAMES lli PATHS ${LLVM_TOOLS_BINARY_DIR} NO_DEFAULT_PATH REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(lli_args)
foreach(arg ${FASTPOW_LLI_FLAGS})
  list(APPEND lli_args "--lli-arg=${arg}")
endforeach()
add_test(NAME fuzz-differential
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fastpow_fuzz.py
          --bindir ${LLVM_TOOLS_BINARY_DIR} --plugin $<TARGET_FILE:Fastpow>
          --lli-helpers ${FASTPOW_LLI_HELPERS} ${lli_args}
          --modules 60 --seed 20261215)

# Every IR test file under every pipeline, and the bundled programs at -O0
# to -O3 with and without -ffast-math: no crash, no verifier error.
list(JOIN FASTPOW_CLANG_PLUGIN_FLAGS " " FASTPOW_CLANG_PLUGIN_FLAGS_STR)
add_test(NAME corpus
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/corpus.py
          --bindir ${LLVM_TOOLS_BINARY_DIR} --plugin $<TARGET_FILE:Fastpow>
          "--clang-plugin-flags=${FASTPOW_CLANG_PLUGIN_FLAGS_STR}" --root ${CMAKE_SOURCE_DIR})

if(FASTPOW_TOOL_ENV)
  set_tests_properties(fuzz-differential corpus PROPERTIES ENVIRONMENT "${FASTPOW_TOOL_ENV}")
endif()
