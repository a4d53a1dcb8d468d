// FASTPOW_OPTIONS holds the same words as -mllvm, for hosts that parse
// their LLVM options before they load plugins (rustc's -C llvm-args, clang
// before 22); a bad word stops the compiler with LLVM's own line for it, as
// on clang's command line.
// RUN: env FASTPOW_OPTIONS="-fast-specular -fast-specular-cost-model=false" %clang-fastpow -O2 -Rpass=fastpow -S -o /dev/null %s 2>&1 | FileCheck %s
// RUN: env FASTPOW_OPTIONS="-fast-specular -fast-specular-cost-model=false" %clang-fastpow -O2 -mllvm -fast-specular -Rpass=fastpow -S -o /dev/null %s 2>&1 | FileCheck %s
// RUN: not env FASTPOW_OPTIONS="-fast-specular -fast-specular-variant=bogus" %clang-fastpow -O2 -S -o /dev/null %s 2>&1 | FileCheck --check-prefix=BAD %s
// RUN: not env FASTPOW_OPTIONS="-fast-specular -no-such-option" %clang-fastpow -O2 -S -o /dev/null %s 2>&1 | FileCheck --check-prefix=UNKNOWN %s
// RUN: env FASTPOW_OPTIONS= %clang-fastpow -O2 -Rpass=fastpow -S -o /dev/null %s 2>&1 | FileCheck --check-prefix=NONE --allow-empty %s

// CHECK: remark: replaced 'powf'
// BAD: fastpow (FASTPOW_OPTIONS): for the --fast-specular-variant option: Cannot find option named 'bogus'!
// UNKNOWN: fastpow (FASTPOW_OPTIONS): Unknown command line argument '-no-such-option'.
// NONE-NOT: remark

float shade(float x, float s) {
  return __builtin_powf(x < 0.f ? 0.f : x > 1.f ? 1.f : x, s);
}
