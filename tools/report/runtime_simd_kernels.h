/* The runtime's vector variants as the report times them (runtime_simd_kernels.c). */
#ifndef FASTPOW_REPORT_RUNTIME_SIMD_KERNELS_H
#define FASTPOW_REPORT_RUNTIME_SIMD_KERNELS_H

#ifdef __cplusplus
extern "C" {
#endif

typedef void runtime_simd_loop_fn(const float *, float, float *, int);
typedef float runtime_simd_chain_fn(float, float, int);

/* The widest variant this CPU has, or with \p widest ("avx512f", "avx2",
 * "sse2"; NULL or "" for none) the widest of that one and those below. */
struct runtime_simd_entry {
  const char *isa;
  int lanes;
  runtime_simd_loop_fn *loop;        /* the vector variant, then scalar */
  runtime_simd_loop_fn *scalar_loop; /* the scalar entry point */
  runtime_simd_chain_fn *chain;      /* latency */
};

struct runtime_simd_entry runtime_simd_select(const char *widest);

#ifdef __cplusplus
}
#endif

#endif
