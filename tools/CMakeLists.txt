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

add_subdirectory(demo)
add_subdirectory(accuracy)
add_subdirectory(render)
if(FASTPOW_BUILD_BENCHMARKS)
  add_subdirectory(bench)
  add_subdirectory(report)
endif()
