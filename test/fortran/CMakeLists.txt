# Fortran: flang of the same LLVM loads the plugin as clang does
# (-fpass-plugin, -mllvm), and vectorizes a specular loop with the sequence
# in it. shade.f90 (loops; the cost model on), scalar.f90 (one call) and
# total.f90 (-fast-specular-policy=total; both with the cost model off,
# which on x86-64 leaves a lone call and this loop's total form to libm;
# total's options through FASTPOW_OPTIONS, as a host that parses -mllvm
# before loading plugins needs them)
# linked with check.c, every result against the runtime. Skipped where no
# flang of this LLVM is installed (Debian: flang-22).
if(NOT FASTPOW_FLANG OR FASTPOW_SANITIZE)
  if(NOT FASTPOW_SANITIZE)
    message(WARNING "Fastpow: no flang-${LLVM_VERSION_MAJOR}: the Fortran test is skipped")
  endif()
  return()
endif()
set(dir ${CMAKE_CURRENT_SOURCE_DIR})
set(out ${CMAKE_CURRENT_BINARY_DIR})
set(plugin -fpass-plugin=$<TARGET_FILE:Fastpow>)
set(fast -mllvm -fast-specular -mllvm -fast-specular-variant=fmul)
set(objects)
# unit(NAME ENV environment-options FLAGS command-line-options...)
function(fortran_unit name)
  cmake_parse_arguments(U "" "ENV" "FLAGS" ${ARGN})
  add_custom_command(OUTPUT ${out}/${name}.o
    COMMAND ${CMAKE_COMMAND} -E env "FASTPOW_OPTIONS=${U_ENV}" ${FASTPOW_TOOL_ENV}
            ${FASTPOW_FLANG} -O3 ${plugin} ${U_FLAGS} -c ${dir}/${name}.f90 -o ${out}/${name}.o
    DEPENDS ${dir}/${name}.f90 Fastpow
    COMMENT "Compiling test/fortran/${name}.f90 with flang and the plugin" VERBATIM)
endfunction()
fortran_unit(shade FLAGS ${fast})
fortran_unit(scalar FLAGS ${fast} -mllvm -fast-specular-cost-model=false)
fortran_unit(total ENV "-fast-specular -fast-specular-policy=total -fast-specular-cost-model=false")
foreach(name shade scalar total)
  list(APPEND objects ${out}/${name}.o)
endforeach()
add_custom_command(OUTPUT ${out}/fortran_check
  COMMAND ${CMAKE_C_COMPILER} -O2 -I${CMAKE_SOURCE_DIR}/include -I${CMAKE_SOURCE_DIR}/test/support
          -c ${dir}/check.c
          -o ${out}/check.o
  COMMAND ${FASTPOW_FLANG} ${out}/check.o ${objects} $<TARGET_FILE:fastpow_runtime> -lstdc++ -lm
          -o ${out}/fortran_check
  DEPENDS ${dir}/check.c ${CMAKE_SOURCE_DIR}/test/support/check_bits.h ${objects} fastpow_runtime
  COMMENT "Linking the Fortran check" VERBATIM)
add_custom_target(fastpow-fortran-check ALL DEPENDS ${out}/fortran_check)
add_test(NAME fortran COMMAND ${out}/fortran_check)
set_tests_properties(fortran PROPERTIES TIMEOUT 300
  PASS_REGULAR_EXPRESSION "fortran: [0-9]+ results checked against the runtime, 0 mismatches")
