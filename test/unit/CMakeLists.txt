find_package(GTest REQUIRED)
add_executable(fastpow_runtime_tests RuntimeTest.cpp VariantsTest.cpp LadderTest.cpp PeersTest.cpp
               XFastpowTest.cpp VectorAbiTest.cpp DispatchTest.cpp)
target_include_directories(fastpow_runtime_tests PRIVATE ${CMAKE_SOURCE_DIR}/tools/report)
target_link_libraries(fastpow_runtime_tests PRIVATE fastpow_runtime GTest::gtest_main Threads::Threads)
# The entry points' forms (runtime/dispatch_x86.cpp) where the runtime has them.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND NOT FASTPOW_SANITIZE)
  target_compile_definitions(fastpow_runtime_tests PRIVATE FASTPOW_LANE_DISPATCH)
endif()
if(FASTPOW_SANITIZE)
  # The sanitizers look at the code, not at more inputs: the sweeps over
  # every float stay in the plain builds.
  add_test(NAME runtime-unit COMMAND fastpow_runtime_tests
    --gtest_filter=-*OverEveryFloat*:*Monotonic*:Runtime.ExponentConversionRoundsToNearest:Datapath.*SegmentsAreEquation*:Datapath.MaxOfLinesIsTheSegmentSelect:*WithinItsBounds*:*HoldForAnyExponent*)
else()
  add_test(NAME runtime-unit COMMAND fastpow_runtime_tests)
endif()
