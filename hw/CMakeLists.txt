# hw/: an RTL model of the Fastpow unit (hw/rtl), its Verilator testbench
# against the runtime reference (ctest hw-rtl) and a Yosys area comparison
# with a plain 24x24 multiplier (ctest hw-synth). See hw/README.md.
# Both parts are optional: without Verilator or Yosys they are skipped with
# a warning.

set(FASTPOW_HW_DIR ${CMAKE_CURRENT_SOURCE_DIR})
# Each design's sources (the pieces are shared: hw/README.md).
set(rtl ${FASTPOW_HW_DIR}/rtl)
set(reduction ${rtl}/mul_reduction.v ${rtl}/mul_booth_wallace.v ${rtl}/mul_csa.v)
set(FASTPOW_HW_UNIT ${rtl}/fastpow_unit.v ${rtl}/fp_unpack.v ${rtl}/fastpow_log.v
    ${rtl}/fastpow_exp2.v ${reduction} ${rtl}/valid_pipe.v)
set(fmul_pieces ${rtl}/fp_unpack.v ${rtl}/fmul_unpack.v ${rtl}/fmul_sticky.v ${rtl}/fmul_align.v
    ${rtl}/fmul_pack.v
    ${reduction} ${rtl}/valid_pipe.v)
set(FASTPOW_HW_fmul32 ${rtl}/fmul32.v ${fmul_pieces})
set(FASTPOW_HW_fastpow_fmul ${rtl}/fastpow_fmul.v ${rtl}/fastpow_log.v ${rtl}/fastpow_exp2.v
    ${fmul_pieces})

# --- Synthesis: Yosys generic gates, and iCE40 with nextpnr-ice40 ---------
# hw-synth fails on a Yosys warning or latch, or when the merged unit's
# overhead over fmul32 leaves its bounds (hw/synth/synth.py). The iCE40 part
# runs where nextpnr-ice40 is installed (three seeds; nextpnr is
# deterministic for a seed, so the figures repeat on any machine).
find_program(FASTPOW_YOSYS yosys)
find_program(FASTPOW_NEXTPNR nextpnr-ice40)
find_program(FASTPOW_HW_PYTHON3 python3)
if(FASTPOW_YOSYS AND FASTPOW_HW_PYTHON3)
  set(ice40_args)
  if(FASTPOW_NEXTPNR)
    # Two seeds a design, five for fmul32 and fastpow_fmul, whose clocks the
    # bounds compare (hw/README.md's figures: 3 and 10, both reductions).
    set(ice40_args --nextpnr ${FASTPOW_NEXTPNR} --ice40-seeds 2 --ice40-bound-seeds 5)
  else()
    message(WARNING "Fastpow hw: nextpnr-ice40 not found; hw-synth checks Yosys cells only")
  endif()
  add_test(NAME hw-synth
           COMMAND ${FASTPOW_HW_PYTHON3} ${FASTPOW_HW_DIR}/synth/synth.py
                   --yosys ${FASTPOW_YOSYS} --check --reductions tree ${ice40_args}
                   --workdir ${CMAKE_CURRENT_BINARY_DIR}/synth)
  set_tests_properties(hw-synth PROPERTIES TIMEOUT 900 LABELS hw)
else()
  message(WARNING "Fastpow hw: yosys or python3 not found; the hw-synth test is skipped")
endif()

# --- Simulation (Verilator) -------------------------------------------------
find_package(verilator HINTS $ENV{VERILATOR_ROOT} QUIET)
if(NOT verilator_FOUND)
  message(WARNING "Fastpow hw: Verilator not found (set VERILATOR_ROOT); "
                  "the RTL testbench (hw-rtl) is skipped")
  return()
endif()

# Lint: the RTL must stay clean under verilator --lint-only -Wall (both
# WIDE values); the models themselves are built with -Wno-fatal so that a
# newer Verilator's new warning does not break the project's build.
find_program(FASTPOW_VERILATOR verilator HINTS $ENV{VERILATOR_ROOT}/bin)
if(FASTPOW_VERILATOR)
  foreach(wide 0 1)
    add_test(NAME hw-lint-wide${wide}
             COMMAND ${FASTPOW_VERILATOR} --lint-only -Wall -GWIDE=${wide} --top-module fastpow_unit
                     ${FASTPOW_HW_UNIT})
    set_tests_properties(hw-lint-wide${wide} PROPERTIES LABELS hw)
  endforeach()
  foreach(top fmul32 fastpow_fmul)
    add_test(NAME hw-lint-${top}
             COMMAND ${FASTPOW_VERILATOR} --lint-only -Wall --top-module ${top} ${FASTPOW_HW_${top}})
    set_tests_properties(hw-lint-${top} PROPERTIES LABELS hw)
  endforeach()
  add_test(NAME hw-lint-mul24
           COMMAND ${FASTPOW_VERILATOR} --lint-only -Wall --top-module mul24
                   ${rtl}/mul24.v ${reduction})
  set_tests_properties(hw-lint-mul24 PROPERTIES LABELS hw)
  # The linear array's builds, which hw/README.md compares, stay clean too.
  foreach(top fmul32 fastpow_fmul)
    add_test(NAME hw-lint-${top}-linear
             COMMAND ${FASTPOW_VERILATOR} --lint-only -Wall -GLINEAR_ARRAY=1 --top-module ${top}
                     ${FASTPOW_HW_${top}})
    set_tests_properties(hw-lint-${top}-linear PROPERTIES LABELS hw)
  endforeach()
  # The tree at odd and even widths, the designs' among them.
  foreach(widths "24;24" "25;24" "32;32" "1;1" "7;4" "9;10")
    list(GET widths 0 wa)
    list(GET widths 1 wb)
    add_test(NAME hw-lint-booth-wallace-${wa}x${wb}
             COMMAND ${FASTPOW_VERILATOR} --lint-only -Wall -GWA=${wa} -GWB=${wb}
                     --top-module mul_booth_wallace ${rtl}/mul_booth_wallace.v)
    set_tests_properties(hw-lint-booth-wallace-${wa}x${wb} PROPERTIES LABELS hw)
  endforeach()
endif()

add_executable(fastpow-rtl-tb tb/tb_fastpow.cpp)
set(FASTPOW_HW_RTL ${FASTPOW_HW_UNIT})
# Two models of the same RTL: WIDE=1 (8.16 and 16.16) and WIDE=0 (the paper's).
verilate(fastpow-rtl-tb PREFIX Vfastpow_unit_w TOP_MODULE fastpow_unit
         SOURCES ${FASTPOW_HW_RTL}
         VERILATOR_ARGS -O3 -Wall -Wno-fatal -GWIDE=1
         OPT_FAST -O2 OPT_SLOW -O1 OPT_GLOBAL -O2)
verilate(fastpow-rtl-tb PREFIX Vfastpow_unit_p TOP_MODULE fastpow_unit
         SOURCES ${FASTPOW_HW_RTL}
         VERILATOR_ARGS -O3 -Wall -Wno-fatal -GWIDE=0
         OPT_FAST -O2 OPT_SLOW -O1 OPT_GLOBAL -O2)
target_link_libraries(fastpow-rtl-tb PRIVATE fastpow_runtime)
target_compile_features(fastpow-rtl-tb PRIVATE cxx_std_17)
# Optimized whatever the build type (a later -O wins over CMake's -O0).
target_compile_options(fastpow-rtl-tb PRIVATE -O2)
add_test(NAME hw-rtl COMMAND fastpow-rtl-tb)
set_tests_properties(hw-rtl PROPERTIES TIMEOUT 600 LABELS hw)
# One sweep of --full in the test command: every float in [0, 1] at s = 1
# (the product is the log itself: n = 0..125, underflow, all three 2^eta
# segments), on the paper's unit.
add_test(NAME hw-rtl-every-float COMMAND fastpow-rtl-tb --full-index=4 --model=paper)
set_tests_properties(hw-rtl-every-float PROPERTIES TIMEOUT 900 LABELS hw)

# The partial-product reduction on its own (hw/tb/tb_mul.cpp): every operand
# pair of every width up to 10 x 10, and 1e7 corner and random pairs at
# 24 x 24, 25 x 24 and 32 x 32, against the exact product.
add_executable(fastpow-mul-tb tb/tb_mul.cpp)
foreach(top mul_small_widths mul_design_widths)
  verilate(fastpow-mul-tb PREFIX V${top} TOP_MODULE ${top}
           SOURCES ${FASTPOW_HW_DIR}/tb/mul_reductions.v ${rtl}/mul_booth_wallace.v ${rtl}/mul_csa.v
           VERILATOR_ARGS -O3 -Wall -Wno-fatal OPT_FAST -O2 OPT_SLOW -O1 OPT_GLOBAL -O2)
endforeach()
target_compile_features(fastpow-mul-tb PRIVATE cxx_std_17)
target_compile_options(fastpow-mul-tb PRIVATE -O2)
add_test(NAME hw-mul COMMAND fastpow-mul-tb)
set_tests_properties(hw-mul PROPERTIES TIMEOUT 600 LABELS hw)

# The merged multiplier and Fastpow unit beside the plain multiplier, in one
# testbench (hw/tb/tb_fmul.cpp): 2e7 interleaved inputs in the test command,
# --full for 1e9 multiply pairs and every float in [0, 1] per exponent.
add_executable(fastpow-fmul-tb tb/tb_fmul.cpp)
verilate(fastpow-fmul-tb PREFIX Vfastpow_fmul TOP_MODULE fastpow_fmul
         SOURCES ${FASTPOW_HW_fastpow_fmul}
         VERILATOR_ARGS -O3 -Wall -Wno-fatal OPT_FAST -O2 OPT_SLOW -O1 OPT_GLOBAL -O2)
verilate(fastpow-fmul-tb PREFIX Vfmul32 TOP_MODULE fmul32
         SOURCES ${FASTPOW_HW_fmul32}
         VERILATOR_ARGS -O3 -Wall -Wno-fatal OPT_FAST -O2 OPT_SLOW -O1 OPT_GLOBAL -O2)
target_link_libraries(fastpow-fmul-tb PRIVATE fastpow_runtime)
target_compile_features(fastpow-fmul-tb PRIVATE cxx_std_17)
# -O2 whatever the build type; never -ffast-math: the reference is the
# host's IEEE multiply, subnormals included.
target_compile_options(fastpow-fmul-tb PRIVATE -O2 -fno-fast-math)
add_test(NAME hw-fmul COMMAND fastpow-fmul-tb)
set_tests_properties(hw-fmul PROPERTIES TIMEOUT 600 LABELS hw)
