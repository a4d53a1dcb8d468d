// OpenCL C kernels, for AMDGPU and NVPTX: pow, powr (defined for x >= 0
// only) and native_powr, in their mangled names, lowered to the hardware's
// units.
// RUN: %clang-fastpow -x cl -cl-std=CL2.0 -target amdgcn-amd-amdhsa -mcpu=gfx90a -nogpulib -Xclang -finclude-default-header -O2 -S -o - %s -mllvm -fast-specular | FileCheck %s --check-prefix=GCN
// RUN: %clang-fastpow -x cl -cl-std=CL2.0 -target amdgcn-amd-amdhsa -mcpu=gfx90a -nogpulib -Xclang -finclude-default-header -O2 -S -o /dev/null %s -mllvm -fast-specular -Rpass=fastpow 2>&1 | FileCheck %s --check-prefix=REMARK
// RUN: %clang-fastpow -x cl -cl-std=CL2.0 -target nvptx64-nvidia-nvcl -Xclang -finclude-default-header -Xclang -target-feature -Xclang +ptx80 -O2 -S -o - %s -mllvm -fast-specular | FileCheck %s --check-prefix=PTX

// REMARK-DAG: opencl.cl:[[@LINE+6]]:{{[0-9]+}}: remark: replaced '_Z3powff' (lowering guarded-inline-hw, run-time exponent
// GCN-LABEL: spec:
// GCN: v_log_f32
// GCN: v_exp_f32
// PTX: lg2.approx.f32
kernel void spec(global float *out, global const float *in, float s) {
  out[get_global_id(0)] = pow(clamp(in[get_global_id(0)], 0.0f, 1.0f), s);
}

// REMARK-DAG: opencl.cl:[[@LINE+2]]:{{[0-9]+}}: remark: replaced '_Z4powrff' (lowering inline-hw, exponent 24.6
kernel void specr(global float *out, global const float *in) {
  out[get_global_id(0)] = powr(fmin(in[get_global_id(0)], 1.0f), 24.6f);
}

// REMARK-DAG: opencl.cl:[[@LINE+2]]:{{[0-9]+}}: remark: replaced '_Z11native_powrff' (lowering inline-hw, exponent 60.5
kernel void specn(global float *out, global const float *in) {
  out[get_global_id(0)] = native_powr(fmin(in[get_global_id(0)], 1.0f), 60.5f);
}

// On NVPTX OpenCL's fmin and clamp stay calls; the range analysis reads
// them, so only the run-time exponent is checked.
// RUN: %clang-fastpow -x cl -cl-std=CL2.0 -target nvptx64-nvidia-nvcl -Xclang -finclude-default-header -Xclang -target-feature -Xclang +ptx80 -O2 -S -o /dev/null %s -mllvm -fast-specular -Rpass=fastpow 2>&1 | FileCheck %s --check-prefix=NVCL
// NVCL-DAG: remark: replaced '_Z3powff' (lowering guarded-inline-hw, run-time exponent, multiplied in float, max abs error 5e-05; guarded by 0 < s < 256;
// NVCL-DAG: remark: replaced '_Z4powrff' (lowering inline-hw, exponent 24.6, max abs error 5e-05; left out: range guard
