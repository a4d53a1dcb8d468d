find_package(GTest REQUIRED)
add_executable(fastpow_runtime_tests RuntimeTest.cpp VariantsTest.cpp LadderTest.cpp PeersTest.cpp
               XFastpowTest.cpp VectorAbiTest.cpp)
target_include_directories(fastpow_runtime_tests PRIVATE ${CMAKE_SOURCE_DIR}/tools/report)
target_link_libraries(fastpow_runtime_tests PRIVATE fastpow_runtime GTest::gtest_main Threads::Threads)
if(FASTPOW_SANITIZE)
  # The sanitizers look at the code, not at more inputs: the sweeps over
  # every float stay in the plain builds.
  add_test(NAME runtime-unit COMMAND fastpow_runtime_tests
    --gtest_filter=-*OverEveryFloat*:*Monotonic*:Runtime.ExponentConversionRoundsToNearest:Datapath.*SegmentsAreEquation*:Datapath.MaxOfLinesIsTheSegmentSelect:*WithinItsBounds*:*HoldForAnyExponent*)
else()
  add_test(NAME runtime-unit COMMAND fastpow_runtime_tests)
endif()
