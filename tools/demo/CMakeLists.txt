# The bundled example: the paper's shaded sphere with and without
# -fast-specular; prints the error, the image PSNR and the speed-up.
set(src ${CMAKE_CURRENT_SOURCE_DIR}/shade.c)
fastpow_compile_kernel(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/shade_fast.o
  SOURCE ${src} PREFIX fast FLAGS -O3 -mllvm -fast-specular)
fastpow_compile_kernel(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/shade_libm.o
  SOURCE ${src} PREFIX libm FLAGS -O3)
add_executable(fastpow-demo Demo.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/shade_fast.o ${CMAKE_CURRENT_BINARY_DIR}/shade_libm.o)
target_link_libraries(fastpow-demo PRIVATE m)
