add_library(fastpow_runtime STATIC fastpow.cpp xfastpow_emulation.cpp)
target_include_directories(fastpow_runtime PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include>
                           $<INSTALL_INTERFACE:include>)
# The reference's float steps (one multiply, conversions) must be the IEEE
# operations the emitted IR performs: no contraction, no fast-math.
target_compile_options(fastpow_runtime PRIVATE -ffp-contract=off -fno-fast-math)
set_target_properties(fastpow_runtime PROPERTIES EXPORT_NAME runtime) # Fastpow::runtime
