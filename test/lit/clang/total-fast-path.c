// policy=total in a loop that vectorizes: the shared sequence's vector
// variant computes the fmul datapath (on [+0, 1] with s in (0, 65536) the
// total form has its bits, Datapath.h) and checks the lanes once; a vector
// with a lane outside that domain calls the branch-free total form for it.
// Scalar code keeps the total form alone. (AVX2: eight lanes clear the
// default margin.)
// RUN: %clang-fastpow -O3 -march=x86-64-v3 -mllvm -fast-specular -mllvm -fast-specular-policy=total -mllvm -fast-specular-inline-sites=0 -Rpass=fastpow -S -emit-llvm -fno-discard-value-names -o - %s 2>%t.remarks | FileCheck %s
// RUN: FileCheck --check-prefix=REMARK %s < %t.remarks
// RUN: %clang-fastpow -O3 -march=x86-64-v3 -mllvm -fast-specular -mllvm -fast-specular-policy=total -S -emit-llvm -fno-discard-value-names -o - %s | FileCheck %s --check-prefix=INLINED
// REQUIRES: x86_64

#include <math.h>

// REMARK: total-fast-path.c:[[@LINE+5]]:14: remark: replaced 'powf' (lowering total-branch-free, exponent 20.3, {{.*}}). Vectorized, a vector whose lanes all pass x >= 0, x <= 1 takes the inline-fmul sequence alone (the same bits there).
// CHECK-LABEL: @unclamped(
// CHECK:       call <8 x float> @fastpow.seq.powf.[[SEQ:[0-9A-F]+]].N8(
void unclamped(float *restrict out, const float *restrict in, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = powf(in[i], 20.3f);
}

// REMARK: total-fast-path.c:[[@LINE+4]]:14: remark: replaced 'powf' (lowering total-branch-free, run-time exponent, {{.*}}). Vectorized, a vector whose lanes all pass 0 < s < 65536 takes the inline-fmul sequence alone (the same bits there).
// CHECK-LABEL: @invariant(
void invariant(float *restrict out, const float *restrict in, int n, float s) {
  for (int i = 0; i < n; ++i)
    out[i] = powf(fmaxf(fminf(in[i], 1.f), 0.f), s);
}

// The scalar remainder's helper: the total form, branch-free.
// CHECK:       define internal float @fastpow.seq.powf.[[SEQ]](
// CHECK-NOT:   br
// CHECK:       ret float

// The vector variant: the fmul datapath with its constant exponent's log
// clamp (no special cases beyond x == 1) for every vector, then one test of
// all lanes (sign bit clear, x <= 1), and where one fails, the total form
// out of line for those lanes.
// CHECK:       define internal <8 x float> @fastpow.seq.powf.[[SEQ]].N8(
// CHECK-NOT:   2143289344
// CHECK:       call <8 x i32> @llvm.umin.v8i32(
// CHECK:       fmul <8 x float> %{{.*}}, {{splat \(float 0x40344CCCC0000000\)|<float 0x40344CCCC0000000,}}
// CHECK:       icmp slt <8 x i32> %{{.*}}, zeroinitializer
// CHECK:       fcmp ugt <8 x float> %{{.*}}, {{splat \(float 1.000000e\+00\)|<float 1.000000e\+00,}}
// CHECK:       br i1 %{{.*}}, !prof
// CHECK:       call <8 x float> @fastpow.seq.powf.[[SEQ]].N8.total(<8 x float> %{{.*}}, <8 x float> %{{.*}}, <8 x i1> %{{.*}}, <8 x float> %{{.*}})
// CHECK:       phi <8 x float>
// CHECK:       ret <8 x float>
// The total form: infinities and NaN results, into the datapath's result
// on the failing lanes.
// CHECK:       define internal <8 x float> @fastpow.seq.powf.[[SEQ]].N8.total(<8 x float> %0, <8 x float> %1, <8 x i1> %2, <8 x float> %3)
// CHECK:       i32 2139095040
// CHECK:       i32 2143289344
// CHECK:       select <8 x i1> %2, <8 x float> %{{.*}}, <8 x float> %3
// CHECK:       ret <8 x float>

// Inlined into the loop (a module of few sites), the invariant exponent's
// checks leave the loop: the vector body branches on a value from before it.
// INLINED-LABEL: @invariant(
// INLINED:       vector.ph:
// INLINED:       fcmp {{.*}}<8 x float> %{{[^,]+}}, {{splat \(float 6.553600e\+04\)|<float 6.553600e\+04,}}
// INLINED:       vector.body:
// INLINED-NOT:   6.553600e+04
// INLINED:       call <8 x float> @fastpow.seq.powf.{{[0-9A-F]+}}.N8.total(
