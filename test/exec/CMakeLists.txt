# Execution test: kernels.c compiled by clang with the plugin, with and
# without -fast-specular, linked against the runtime reference.
set(src ${CMAKE_CURRENT_SOURCE_DIR}/kernels.c)
fastpow_compile_kernel(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/kernels_fast.o
  SOURCE ${src} PREFIX fast FLAGS -O2 -mllvm -fast-specular)
fastpow_compile_kernel(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/kernels_libm.o
  SOURCE ${src} PREFIX libm FLAGS -O2)
add_executable(fastpow_exec_test ExecTest.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/kernels_fast.o ${CMAKE_CURRENT_BINARY_DIR}/kernels_libm.o)
target_link_libraries(fastpow_exec_test PRIVATE fastpow_runtime m Threads::Threads)
add_test(NAME exec-bit-exact COMMAND fastpow_exec_test)
