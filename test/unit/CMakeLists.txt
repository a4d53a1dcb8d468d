find_package(GTest REQUIRED)
add_executable(fastpow_runtime_tests RuntimeTest.cpp VariantsTest.cpp)
target_link_libraries(fastpow_runtime_tests PRIVATE fastpow_runtime GTest::gtest_main Threads::Threads)
add_test(NAME runtime-unit COMMAND fastpow_runtime_tests)
