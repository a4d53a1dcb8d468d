# Rust: a Cargo crate (this directory) built by rustc with the plugin
# loaded (-Z llvm-plugins; rustc's LLVM has no RTTI, and the plugin is
# built without it) and its options through FASTPOW_OPTIONS (rustc parses
# -C llvm-args before it loads plugins). Skipped, with the reason, where no
# rustc of this LLVM major is found (rustup's stable and nightly: LLVM 22),
# and in the sanitizer build (the instrumented plugin needs ASan's runtime
# in the host, and rustc is not ours to preload it into).
find_program(FASTPOW_CARGO cargo PATHS $ENV{HOME}/.cargo/bin)
find_program(FASTPOW_RUSTC rustc PATHS $ENV{HOME}/.cargo/bin)
set(reason)
if(FASTPOW_SANITIZE)
  set(reason "the sanitizer build's plugin needs ASan's runtime preloaded into rustc")
elseif(NOT FASTPOW_CARGO OR NOT FASTPOW_RUSTC)
  set(reason "no rustc and cargo found (rustup installs them in ~/.cargo/bin)")
else()
  execute_process(COMMAND ${FASTPOW_RUSTC} --version --verbose OUTPUT_VARIABLE rustc_version
                  RESULT_VARIABLE rustc_status ERROR_QUIET)
  string(REGEX MATCH "LLVM version: ([0-9]+)" llvm_line "${rustc_version}")
  if(NOT rustc_status EQUAL 0 OR NOT CMAKE_MATCH_1)
    set(reason "${FASTPOW_RUSTC} --version --verbose names no LLVM version")
  elseif(NOT CMAKE_MATCH_1 EQUAL LLVM_VERSION_MAJOR)
    set(reason "${FASTPOW_RUSTC} is built on LLVM ${CMAKE_MATCH_1}, the plugin on LLVM ${LLVM_VERSION_MAJOR}")
  endif()
endif()
if(reason)
  message(STATUS "Fastpow: the Rust test is skipped: ${reason}")
  add_test(NAME rust COMMAND sh -c "echo 'rust: skipped: ${reason}'; exit 77")
  set_tests_properties(rust PROPERTIES SKIP_RETURN_CODE 77)
  return()
endif()
set(FASTPOW_CARGO ${FASTPOW_CARGO} PARENT_SCOPE)
set(FASTPOW_RUSTC ${FASTPOW_RUSTC} PARENT_SCOPE)
add_test(NAME rust
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run.sh ${FASTPOW_CARGO} $<TARGET_FILE:Fastpow>
          $<TARGET_FILE_DIR:fastpow_runtime> ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(rust PROPERTIES TIMEOUT 600
  PASS_REGULAR_EXPRESSION "rust: [0-9]+ results checked against the runtime, 0 mismatches")
