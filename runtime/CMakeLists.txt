add_library(fastpow_runtime STATIC fastpow.cpp)
target_include_directories(fastpow_runtime PUBLIC ${CMAKE_SOURCE_DIR}/include)
