/* The Fastpow instruction end to end, run under qemu-riscv64 (or on any
 * RISC-V Linux): kernels built with -fast-specular-isa=xfastpow, executed
 * through the runtime's trap-and-emulate handler, against the runtime's
 * paper rung, bit for bit. Also counts that the instruction, not a software
 * fallback, produced the in-domain results. Exits nonzero on any mismatch. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fastpow/fastpow.h"
#include "../../tools/render/scene_abi.h"

/* kernels_xfastpow.c */
void xk_row_clamped(float *restrict out, const float *restrict in, int n);
void xk_row_wide(float *restrict out, const float *restrict in, int n);
void xk_row_raw(float *restrict out, const float *restrict in, int n);
void xk_row_per_element(float *restrict out, const float *restrict in,
                        const float *restrict s, int n);
/* test/exec/kernels.c */
float xf_clamp(float d);
float xf_max0(float d);
float xf_s635(float d);
float xf_s255(float d);
float xf_shalf(float d);
float xf_below_only(float d);
struct material {
  float kd, shininess;
};
float xf_material(const struct material *m, float d);
void xf_row_s635(float *restrict out, const float *restrict in, int n);
void xf_row_shalf(float *restrict out, const float *restrict in, int n);
void xf_row_below_only(float *restrict out, const float *restrict in, int n);
void xf_row_invariant(float *restrict out, const float *restrict in, int n, float s);
void xf_row_per_element(float *restrict out, const float *restrict in,
                        const int *restrict mat, const float *shininess, int n);
/* tools/render/shade.c with xfastpow, and shade_reference.c. */
int xf_render(const struct fp_scene *sc, unsigned char *rgb);
int reference_render(const struct fp_scene *sc, unsigned char *rgb);

static int Paper;
static unsigned long Checked, Mismatches;

static uint32_t bits(float F) {
  uint32_t B;
  memcpy(&B, &F, sizeof B);
  return B;
}
static float fromBits(uint32_t B) {
  float F;
  memcpy(&F, &B, sizeof F);
  return F;
}

/* What the pass's code computes: the paper rung inside its guard (a base
 * whose sign bit is clear where the kernel checks it, at most 1, not NaN;
 * a run-time exponent in [0, 256)), the library's powf outside. */
enum { SignChecked = 1, ExponentChecked = 2 };
static float expected(float X, float S, int Checks) {
  int InDomain = X <= 1.f && (!(Checks & SignChecked) || !(bits(X) >> 31)) &&
                 (!(Checks & ExponentChecked) || (S >= 0.f && S < 256.f));
  return InDomain ? fastpowf_rung(Paper, X, S) : powf(X, S);
}

static void check(const char *Kernel, float Got, float Want, float X, float S) {
  ++Checked;
  if (bits(Got) == bits(Want))
    return;
  if (++Mismatches <= 10)
    fprintf(stderr, "MISMATCH %s: x = %a (0x%08x), s = %a: got 0x%08x, want 0x%08x\n", Kernel,
            X, bits(X), S, bits(Got), bits(Want));
}

/* Bases: [0, 1] at a stride, then the edges and what lies outside. */
static float *Bases;
static int NumBases;
static void makeBases(void) {
  static const uint32_t Edges[] = {0x00000000u, 0x80000000u, 0x00000001u, 0x007FFFFFu,
                                   0x00800000u, 0x3F7FFFFFu, 0x3F800000u, 0x3F800001u,
                                   0xBF800000u, 0x7F800000u, 0x7FC00000u, 0xFF800000u,
                                   0x40000000u, 0x3E800000u, 0x3F400000u, 0x3F000000u};
  int Stride = 8191, N = 0x3F800000 / Stride + 1;
  NumBases = N + (int)(sizeof Edges / sizeof Edges[0]);
  Bases = malloc(sizeof(float) * (size_t)NumBases);
  for (int I = 0; I < N; ++I)
    Bases[I] = fromBits((uint32_t)I * (uint32_t)Stride);
  for (size_t I = 0; I < sizeof Edges / sizeof Edges[0]; ++I)
    Bases[N + (int)I] = fromBits(Edges[I]);
}

static float belowOnly(float D) { return D > 0.f ? D : 0.f; }

typedef void RowFn(float *restrict, const float *restrict, int);
static void checkRow(const char *Name, RowFn *Row, float S, float (*Base)(float), int Checks) {
  float *Out = malloc(sizeof(float) * (size_t)NumBases);
  Row(Out, Bases, NumBases);
  for (int I = 0; I < NumBases; ++I) {
    float X = Base ? Base(Bases[I]) : Bases[I];
    check(Name, Out[I], expected(X, S, Checks), X, S);
  }
  free(Out);
}

static void checkScalar(const char *Name, float (*Kernel)(float), float S,
                        float (*Base)(float), int Checks) {
  for (int I = 0; I < NumBases; ++I) {
    float X = Base(Bases[I]);
    check(Name, Kernel(Bases[I]), expected(X, S, Checks), X, S);
  }
}

/* Run-time exponents: [0, 300) at a stride, and the edges of the guard. */
static float exponentAt(int I) {
  static const float Edges[] = {0.f, -0.f, 0x1p-20f, 1.f, 10.f, 60.f, 255.99998f,
                                256.f, -1.f, 1000.f};
  int NumEdges = (int)(sizeof Edges / sizeof Edges[0]);
  return I % 7 == 0 ? Edges[(I / 7) % NumEdges] : (float)(I % 30011) * 0.01f;
}

static void checkExponents(void) {
  int N = NumBases;
  float *S = malloc(sizeof(float) * (size_t)N), *Out = malloc(sizeof(float) * (size_t)N);
  for (int I = 0; I < N; ++I)
    S[I] = exponentAt(I);
  xk_row_per_element(Out, Bases, S, N);
  for (int I = 0; I < N; ++I)
    check("xk_row_per_element", Out[I], expected(xf_max0(Bases[I]), S[I], ExponentChecked),
          xf_max0(Bases[I]), S[I]);
  /* The exec kernels' run-time exponents: a material, a loop invariant,
   * a table. */
  static const float Shininess[] = {1.5f, 10.f, 60.f, 127.3f, 255.9f, 300.f, 0.f};
  int NumShininess = (int)(sizeof Shininess / sizeof Shininess[0]);
  int *Mat = malloc(sizeof(int) * (size_t)N);
  for (int I = 0; I < N; ++I)
    Mat[I] = I % NumShininess;
  xf_row_per_element(Out, Bases, Mat, Shininess, N);
  for (int I = 0; I < N; ++I) {
    float X = xf_clamp(Bases[I]), Sh = Shininess[Mat[I]];
    check("row_per_element", Out[I], expected(X, Sh, ExponentChecked), X, Sh);
  }
  for (int K = 0; K < NumShininess; ++K) {
    struct material M = {0.5f, Shininess[K]};
    for (int I = K; I < N; I += 13) {
      float X = xf_clamp(Bases[I]);
      check("material", xf_material(&M, Bases[I]), expected(X, M.shininess, ExponentChecked), X,
            M.shininess);
    }
    xf_row_invariant(Out, Bases, N, Shininess[K]);
    for (int I = 0; I < N; ++I) {
      float X = xf_clamp(Bases[I]);
      check("row_invariant", Out[I], expected(X, Shininess[K], ExponentChecked), X, Shininess[K]);
    }
  }
  free(S), free(Out), free(Mat);
}

/* The paper's scenes (tools/render/scenes/): its ball at S = 10 and S = 60,
 * and three materials up to S = 700 (beyond the guard: libm). */
static void checkRender(const char *Name, const struct fp_scene *Sc) {
  size_t Size = (size_t)Sc->width * (size_t)Sc->height * 3;
  unsigned char *Got = calloc(Size, 1), *Want = calloc(Size, 1);
  int GotShaded = xf_render(Sc, Got), WantShaded = reference_render(Sc, Want);
  size_t Differ = 0;
  for (size_t I = 0; I < Size; ++I)
    Differ += Got[I] != Want[I];
  Checked += Size;
  if (Differ || GotShaded != WantShaded) {
    ++Mismatches;
    fprintf(stderr, "MISMATCH render %s: %zu of %zu bytes differ, %d against %d pixels shaded\n",
            Name, Differ, Size, GotShaded, WantShaded);
  }
  printf("render %s: %dx%d, %d pixels shaded, %zu bytes differ\n", Name, Sc->width, Sc->height,
         GotShaded, Differ);
  free(Got), free(Want);
}

static void checkRenders(void) {
  static const struct fp_light Light[] = {{{-0.4f, 0.5f, 0.768f}, {1, 1, 1}}};
  static const struct fp_sphere Ball[] = {{{0, 0, 0}, 0.7815f, 0}};
  static struct fp_material BallMat[] = {
      {{0.1f, 0.02f, 0.02f}, {0.6f, 0.15f, 0.15f}, {0.5f, 0.5f, 0.5f}, 10.f}};
  struct fp_scene Sc = {160, 160, 1.f, {1, 1, 1}, 1, 1, Light, Ball, BallMat};
  checkRender("ball-s10", &Sc);
  BallMat[0].shininess = 60.f;
  checkRender("ball-s60", &Sc);
  static const struct fp_light Lights[] = {{{-0.4f, 0.5f, 0.768f}, {0.8f, 0.8f, 0.8f}},
                                           {{0.6f, 0.3f, 0.742f}, {0.4f, 0.4f, 0.5f}}};
  static const struct fp_material Mats[] = {
      {{0.05f, 0.05f, 0.1f}, {0.2f, 0.3f, 0.7f}, {0.6f, 0.6f, 0.6f}, 12.f},
      {{0.05f, 0.08f, 0.05f}, {0.25f, 0.55f, 0.25f}, {0.8f, 0.8f, 0.8f}, 48.5f},
      {{0.05f, 0.05f, 0.05f}, {0.15f, 0.15f, 0.15f}, {1, 1, 1}, 700.f}};
  static const struct fp_sphere Spheres[] = {
      {{-0.95f, 0, 0}, 0.45f, 0}, {{0, 0, 0}, 0.45f, 1}, {{0.95f, 0, 0}, 0.45f, 2}};
  struct fp_scene Three = {240, 160, 1.f, {1, 1, 1}, 2, 3, Lights, Spheres, Mats};
  checkRender("materials", &Three);
}

int main(void) {
  Paper = fastpow_rung_find("paper");
  if (fastpow_install_emulation() != 0) {
    fprintf(stderr, "xfastpow: the emulation is not available here\n");
    return 2;
  }
  makeBases();
  /* In domain, every result comes from one instruction. */
  unsigned long Before = fastpow_emulated_count();
  float *Clamped = malloc(sizeof(float) * (size_t)NumBases);
  for (int I = 0; I < NumBases; ++I)
    Clamped[I] = xf_clamp(Bases[I]);
  float *Out = malloc(sizeof(float) * (size_t)NumBases);
  xk_row_clamped(Out, Clamped, NumBases);
  unsigned long Executed = fastpow_emulated_count() - Before;
  if (Executed != (unsigned long)NumBases) {
    fprintf(stderr, "FAIL: %d clamped results took %lu instructions\n", NumBases, Executed);
    ++Mismatches;
  }
  free(Out);
  free(Clamped);

  checkRow("xk_row_clamped", xk_row_clamped, 20.5f, xf_clamp, 0);
  checkRow("xk_row_wide", xk_row_wide, 300.25f, xf_clamp, 0);
  checkRow("xk_row_raw", xk_row_raw, 6.35f, NULL, SignChecked);
  checkRow("row_s635", xf_row_s635, 6.35f, xf_clamp, 0);
  checkRow("row_shalf", xf_row_shalf, 0.5f, xf_clamp, 0);
  checkRow("row_below_only", xf_row_below_only, 23.7f, xf_max0, 0);
  checkScalar("s635", xf_s635, 6.35f, xf_clamp, 0);
  checkScalar("s255", xf_s255, 255.99998f, xf_clamp, 0);
  checkScalar("shalf", xf_shalf, 0.5f, xf_clamp, 0);
  checkScalar("below_only", xf_below_only, 47.3f, belowOnly, 0);
  checkExponents();
  checkRenders();
  printf("xfastpow: %lu results checked against the paper rung, %lu mismatches, "
         "%lu instructions emulated\n",
         Checked, Mismatches, fastpow_emulated_count());
  return Mismatches != 0;
}
