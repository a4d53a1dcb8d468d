add_executable(fastpow-accuracy Accuracy.cpp)
target_link_libraries(fastpow-accuracy PRIVATE fastpow_runtime m)
