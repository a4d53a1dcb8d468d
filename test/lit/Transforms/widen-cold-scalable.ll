; Scalable variants: where the function's target has SVE (or RVV, from
; LLVM 22), the cold wrapper also declares one masked variant of the
; VFABI's scalable width, so the vectorizer can widen the guard at
; vscale x 4; fastpow-finalize expands its call into a lane loop that runs
; to vscale x 4 and calls powf on each lane the mask has on. A target
; without scalable vectors gets the fixed variants only.
; RUN: %fastpow-opt -passes='function(fastpow),fastpow-widen-cold' -S %s | FileCheck %s --check-prefixes=WIDE,SVE
; RUN: %fastpow-opt -passes='function(fastpow),fastpow-widen-cold,function(loop-vectorize),fastpow-finalize' -scalable-vectorization=on -force-vector-width=4 -S %s | FileCheck %s
; RUN: sed 's/"target-features"="+sve"/"target-features"="+neon"/' %s > %t.neon.ll
; RUN: %fastpow-opt -passes='function(fastpow),fastpow-widen-cold' -S %t.neon.ll | FileCheck %s --check-prefixes=WIDE,NEON
; RUN: %if llvm22 %{ sed -e 's/aarch64-unknown-linux-gnu/riscv64-unknown-linux-gnu/' -e 's/"+sve"/"+v,+d,+f"/' -e 's/^target datalayout.*$//' %s > %t.rvv.ll %}
; RUN: %if llvm22 %{ %fastpow-opt -passes='function(fastpow),fastpow-widen-cold' -S %t.rvv.ll | FileCheck %s --check-prefixes=WIDE,RVV %}
; RUN: %if llvm22 %{ %fastpow-opt -passes='function(fastpow),fastpow-widen-cold,function(loop-vectorize),fastpow-finalize' -force-vector-width=4 -scalable-vectorization=on -S %t.rvv.ll | FileCheck %s %}

target datalayout = "e-m:e-i8:8:32-i16:16:32-i64:64-i128:128-n32:64-S128-Fn32"
target triple = "aarch64-unknown-linux-gnu"

; WIDE-LABEL: @below_only(
; WIDE:       call float @fastpow.cold.powf(float %c, float 0x4037B33340000000) #[[ATTR:[0-9]+]]
; The failing lanes out of line: one call of a cold function a vector,
; which loops over the run-time lane count.
; CHECK-LABEL: @below_only(
; CHECK:       vector.body:
; CHECK:       call <vscale x 4 x float> @fastpow.cold.powf.Mx.lanes(<vscale x 4 x float> %{{.*}}, <vscale x 4 x float> {{.*}}, <vscale x 4 x i1> %{{.*}}, <vscale x 4 x float> poison)
; CHECK:       fmul <vscale x 4 x float>
; CHECK-NOT:   @fastpow.cold.powf(
; CHECK:       ret void
; CHECK-LABEL: define internal <vscale x 4 x float> @fastpow.cold.powf.Mx.lanes(
; CHECK:       fastpow.lanes:
; CHECK:       extractelement <vscale x 4 x i1>
; CHECK:       call float @powf(
; CHECK:       call i32 @llvm.vscale.i32()
define void @below_only(ptr noalias %out, ptr noalias %in, i64 %n) #0 {
entry:
  br label %loop
loop:
  %i = phi i64 [ 0, %entry ], [ %i.next, %loop ]
  %p = getelementptr inbounds float, ptr %in, i64 %i
  %x = load float, ptr %p
  %c = call float @llvm.maxnum.f32(float %x, float 0.0)
  %r = call float @powf(float %c, float 0x4037B33340000000)
  %q = getelementptr inbounds float, ptr %out, i64 %i
  store float %r, ptr %q
  %i.next = add nuw i64 %i, 1
  %done = icmp eq i64 %i.next, %n
  br i1 %done, label %exit, label %loop
exit:
  ret void
}

; SVE:  attributes #[[ATTR]] = { "vector-function-abi-variant"="{{.*}},_ZGV_LLVM_M32vv_fastpow.cold.powf(fastpow.cold.powf.M32),_ZGVsMxvv_fastpow.cold.powf(fastpow.cold.powf.Mx)" }
; RVV:  attributes #[[ATTR]] = { "vector-function-abi-variant"="{{.*}},_ZGV_LLVM_M32vv_fastpow.cold.powf(fastpow.cold.powf.M32),_ZGVrMxvv_fastpow.cold.powf(fastpow.cold.powf.Mx)" }
; NEON: attributes #[[ATTR]] = { "vector-function-abi-variant"="{{.*}},_ZGV_LLVM_M32vv_fastpow.cold.powf(fastpow.cold.powf.M32)" }
; WIDE-NOT: .Mx

declare float @powf(float, float)
declare float @llvm.maxnum.f32(float, float)

attributes #0 = { "target-features"="+sve" }
