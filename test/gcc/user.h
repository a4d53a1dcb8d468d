/* The user's functions (user.c) as clang's loops (user_loops.c) see them:
 * declared `declare simd`, which names their vector variants. */
#ifndef FASTPOW_TEST_USER_H
#define FASTPOW_TEST_USER_H

#pragma omp declare simd
float shade(float x, float s);
#pragma omp declare simd uniform(s)
float shade_uniform(float x, float s);
#pragma omp declare simd uniform(s) linear(i)
float shade_linear(float x, float s, int i);
#pragma omp declare simd
double shade_double(double x, double s);

void user_row(float *restrict out, const float *restrict x, const float *restrict s, int n);
void user_row_if(float *restrict out, const float *restrict x, const float *restrict s, int n);
void user_row_uniform(float *restrict out, const float *restrict x, float s, int n);
void user_row_linear(float *restrict out, const float *restrict x, float s, int n);
void user_row_double_if(double *restrict out, const double *restrict x,
                        const double *restrict s, int n);

#endif
