# Execution test: kernels.c compiled by clang with the plugin, with and
# without -fast-specular, linked against the runtime reference.
set(kernel_src ${CMAKE_CURRENT_SOURCE_DIR}/kernels.c)
foreach(variant fast libm)
  set(obj ${CMAKE_CURRENT_BINARY_DIR}/kernels_${variant}.o)
  set(flags -O2 ${FASTPOW_CLANG_PLUGIN_FLAGS} "-DKERNEL(n)=${variant}_\#\#n")
  if(variant STREQUAL "fast")
    list(APPEND flags -mllvm -fast-specular)
  endif()
  add_custom_command(OUTPUT ${obj}
    COMMAND ${FASTPOW_CLANG} ${flags} -fPIC -c ${kernel_src} -o ${obj}
    DEPENDS ${kernel_src} Fastpow
    COMMENT "Compiling kernels.c (${variant}) with clang and the plugin"
    VERBATIM)
  list(APPEND kernel_objs ${obj})
endforeach()
set_source_files_properties(${kernel_objs} PROPERTIES EXTERNAL_OBJECT TRUE GENERATED TRUE)

add_executable(fastpow_exec_test ExecTest.cpp ${kernel_objs})
target_link_libraries(fastpow_exec_test PRIVATE fastpow_runtime m Threads::Threads)
add_test(NAME exec-bit-exact COMMAND fastpow_exec_test)
