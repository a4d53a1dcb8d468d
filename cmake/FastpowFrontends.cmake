# The other LLVM frontends the plugin loads into, where installed: flang
# (FASTPOW_FLANG) and rustc with cargo (FASTPOW_RUSTC, FASTPOW_CARGO; rustup
# puts them in ~/.cargo/bin). A frontend of another LLVM major cannot load
# the plugin: FASTPOW_FLANG is then empty, and FASTPOW_RUST_SKIP says why
# Rust is left out.
find_program(FASTPOW_FLANG NAMES flang-${LLVM_VERSION_MAJOR} flang-new-${LLVM_VERSION_MAJOR} flang
             PATHS ${LLVM_TOOLS_BINARY_DIR} NO_DEFAULT_PATH)
if(NOT FASTPOW_FLANG)
  find_program(FASTPOW_FLANG NAMES flang-${LLVM_VERSION_MAJOR} flang-new-${LLVM_VERSION_MAJOR})
endif()

find_program(FASTPOW_CARGO cargo PATHS $ENV{HOME}/.cargo/bin)
find_program(FASTPOW_RUSTC rustc PATHS $ENV{HOME}/.cargo/bin)
set(FASTPOW_RUST_SKIP)
if(FASTPOW_SANITIZE)
  set(FASTPOW_RUST_SKIP "the sanitizer build's plugin needs ASan's runtime preloaded into rustc")
elseif(NOT FASTPOW_CARGO OR NOT FASTPOW_RUSTC)
  set(FASTPOW_RUST_SKIP "no rustc and cargo found (rustup installs them in ~/.cargo/bin)")
else()
  execute_process(COMMAND ${FASTPOW_RUSTC} --version --verbose OUTPUT_VARIABLE rustc_version
                  RESULT_VARIABLE rustc_status ERROR_QUIET)
  string(REGEX MATCH "LLVM version: ([0-9]+)" rustc_llvm "${rustc_version}")
  if(NOT rustc_status EQUAL 0 OR NOT CMAKE_MATCH_1)
    set(FASTPOW_RUST_SKIP "${FASTPOW_RUSTC} --version --verbose names no LLVM version")
  elseif(NOT CMAKE_MATCH_1 EQUAL LLVM_VERSION_MAJOR)
    set(FASTPOW_RUST_SKIP
        "${FASTPOW_RUSTC} is built on LLVM ${CMAKE_MATCH_1}, the plugin on LLVM ${LLVM_VERSION_MAJOR}")
  endif()
endif()
