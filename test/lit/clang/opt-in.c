// Per-function control from source, with and without -fast-specular. In a
// FASTPOW_ENABLE function the user has decided: the cost model, which keeps
// straight-line calls on baseline x86-64 (they do not pay on every CPU),
// does not veto there.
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

// PLUGIN-LABEL: @plain(
// PLUGIN:       call float @powf
// FLAG-LABEL:   @plain(
// FLAG:         call float @powf
float plain(float d) { return powf(clamp01(d), 47.3f); }
