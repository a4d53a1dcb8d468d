/* xfastpow code linked without the runtime: the link must fail, naming the
 * emulation it needs (xfastpow-needs-runtime). */
void xk_row_clamped(float *restrict out, const float *restrict in, int n);

int main(void) {
  float In[2] = {0.5f, 0.25f}, Out[2];
  xk_row_clamped(Out, In, 2);
  return Out[0] > Out[1];
}
