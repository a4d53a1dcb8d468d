// Per-function control from source, with and without -fast-specular. In a
// FASTPOW_ENABLE function the user has decided: the cost model, which keeps
// a guarded straight-line call with a run-time exponent on baseline x86-64
// (it does not pay on every CPU), does not veto there.
// RUN: %clang-fastpow -I%fastpow-include -O2 -S -emit-llvm -o - %s | FileCheck %s --check-prefix=PLUGIN
// RUN: %clang-fastpow -I%fastpow-include -O2 -mllvm -fast-specular -S -emit-llvm -o - %s | FileCheck %s --check-prefix=FLAG

#include <fastpow/fastpow.h>
#include <math.h>

static inline float clamp01(float x) { return fminf(fmaxf(x, 0.f), 1.f); }

// PLUGIN-LABEL: @opted_in(
// PLUGIN-NOT:   call {{.*}}@powf
// FLAG-LABEL:   @opted_in(
// FLAG-NOT:     call {{.*}}@powf
FASTPOW_ENABLE float opted_in(float d) { return powf(clamp01(d), 47.3f); }

// PLUGIN-LABEL: @opted_out(
// PLUGIN:       call float @powf
// FLAG-LABEL:   @opted_out(
// FLAG:         call float @powf
FASTPOW_DISABLE float opted_out(float d) { return powf(clamp01(d), 47.3f); }

// A clamped base and a constant exponent pay on their own (the paper's
// integer datapath in straight-line code).
// PLUGIN-LABEL: @plain(
// PLUGIN:       call float @powf
// FLAG-LABEL:   @plain(
// FLAG-NOT:     call {{.*}}@powf
float plain(float d) { return powf(clamp01(d), 47.3f); }

// A run-time exponent behind its guard does not, unless the user says so.
// PLUGIN-LABEL: @opted_in_runtime(
// PLUGIN:       fcmp olt float %{{.*}}, 6.553600e+04
// FLAG-LABEL:   @opted_in_runtime(
// FLAG:         fcmp olt float %{{.*}}, 6.553600e+04
FASTPOW_ENABLE float opted_in_runtime(float d, float s) { return powf(clamp01(d), s); }

// PLUGIN-LABEL: @plain_runtime(
// PLUGIN-NOT:   6.553600e+04
// PLUGIN:       call float @powf
// FLAG-LABEL:   @plain_runtime(
// FLAG-NOT:     6.553600e+04
// FLAG:         call float @powf
float plain_runtime(float d, float s) { return powf(clamp01(d), s); }
