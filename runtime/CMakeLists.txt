add_library(fastpow_runtime STATIC fastpow.cpp)
target_include_directories(fastpow_runtime PUBLIC ${CMAKE_SOURCE_DIR}/include)
# The reference's float steps (one multiply, conversions) must be the IEEE
# operations the emitted IR performs: no contraction, no fast-math.
target_compile_options(fastpow_runtime PRIVATE -ffp-contract=off -fno-fast-math)
