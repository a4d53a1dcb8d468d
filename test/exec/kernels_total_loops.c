/* Loops compiled with -fast-specular-policy=total and the cost model on (a
 * low margin, so that every target's vector width takes the form): where
 * they vectorize, each vector takes the fmul datapath alone when all its
 * lanes lie in that datapath's domain and the branch-free total form
 * otherwise; both give the total form's bits (the reference's). */
#include <math.h>

void KERNEL(unclamped)(float *restrict out, const float *restrict in, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = powf(in[i], 20.3f);
}

void KERNEL(below_only)(float *restrict out, const float *restrict in, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = powf(fmaxf(in[i], 0.f), 23.7f);
}

void KERNEL(invariant)(float *restrict out, const float *restrict in, int n, float s) {
  for (int i = 0; i < n; ++i)
    out[i] = powf(in[i], s);
}

void KERNEL(per_element)(float *restrict out, const float *restrict in,
                         const float *restrict s, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = powf(in[i], s[i]);
}
