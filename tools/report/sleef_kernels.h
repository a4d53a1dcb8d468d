/* SLEEF's powf and fastpowf as the report times them (sleef_kernels.c). */
#ifndef FASTPOW_REPORT_SLEEF_KERNELS_H
#define FASTPOW_REPORT_SLEEF_KERNELS_H

#ifdef __cplusplus
extern "C" {
#endif

typedef void sleef_loop_fn(const float *, float, float *, int);
typedef float sleef_chain_fn(float, float, int);

/* The entry points at the widest vector ISA this CPU has, or, with
 * \p widest ("avx512f", "avx2", "sse4.1" or "sse2"; NULL or "" for none),
 * at the widest this CPU has of that one and those below it. */
struct sleef_entry {
  const char *isa; /* "AVX-512F", "AVX2", "SSE4.1", "SSE2" or "scalar" */
  int lanes;
  sleef_loop_fn *loop_u10, *loop_fast_u3500;               /* vectorized */
  sleef_loop_fn *scalar_loop_u10, *scalar_loop_fast_u3500; /* one at a time */
  sleef_chain_fn *chain_u10, *chain_fast_u3500;            /* latency */
};

struct sleef_entry sleef_select(const char *widest);

#ifdef __cplusplus
}
#endif

#endif
