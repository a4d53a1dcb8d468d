/* A user's own library of `declare simd` functions, built by GCC, which
 * defines every variant the declarations name (x86-64 'b', 'c', 'd', 'e';
 * AArch64 'n'; unmasked and masked): what clang's loops in user_loops.c
 * call through the plugin. Without contraction, so that a variant's lanes
 * and the scalar function round alike. */
#include "user.h"

#pragma omp declare simd
float shade(float x, float s) { return x * s + 0.25f; }

#pragma omp declare simd uniform(s)
float shade_uniform(float x, float s) { return x * x * s; }

#pragma omp declare simd uniform(s) linear(i)
float shade_linear(float x, float s, int i) { return x * s + (float)i; }

#pragma omp declare simd
double shade_double(double x, double s) { return x * s - 0.125; }
