# Rust: a Cargo crate (this directory) built by rustc with the plugin
# loaded (-Z llvm-plugins; rustc's LLVM has no RTTI, and the plugin is
# built without it) and its options through FASTPOW_OPTIONS (rustc parses
# -C llvm-args before it loads plugins). Skipped, with the reason
# (cmake/FastpowFrontends.cmake), where no rustc of this LLVM major is found
# (rustup's stable and nightly: LLVM 22) and in the sanitizer build.
set(reason "${FASTPOW_RUST_SKIP}")
if(reason)
  message(STATUS "Fastpow: the Rust test is skipped: ${reason}")
  add_test(NAME rust COMMAND sh -c "echo 'rust: skipped: ${reason}'; exit 77")
  set_tests_properties(rust PROPERTIES SKIP_RETURN_CODE 77)
  return()
endif()
add_test(NAME rust
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run.sh ${FASTPOW_CARGO} $<TARGET_FILE:Fastpow>
          $<TARGET_FILE_DIR:fastpow_runtime> ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(rust PROPERTIES TIMEOUT 600
  PASS_REGULAR_EXPRESSION "rust: [0-9]+ results checked against the runtime, 0 mismatches")
