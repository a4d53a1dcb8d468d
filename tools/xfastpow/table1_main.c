/* Table I's regions, each between a call of table1_begin and one of
 * table1_end, which table1.py finds in qemu's execution log: one powf call,
 * one Phong pixel shaded with powf, the same pixel with the Fastpow
 * instruction (the paper's Fig. 11 ball, S = 10, a lit pixel), and one
 * float multiply (an fmul.s, or without F the soft-float __mulsf3 call: the
 * cost of a multiply chain's step). Each region runs twice; table1.py takes
 * the second (warm, as in a render loop). */
#include <math.h>
#include <stdio.h>

#include "fastpow/fastpow.h"
#include "scene_abi.h"

int libm_pixel(const struct fp_scene *sc, int x, int y, unsigned char *out);
int xfastpow_pixel(const struct fp_scene *sc, int x, int y, unsigned char *out);

__attribute__((noinline)) void table1_begin(int region) { __asm__ volatile("" : : "r"(region)); }
__attribute__((noinline)) void table1_end(int region) { __asm__ volatile("" : : "r"(region)); }

volatile float Base = 0.8125f, Exponent = 10.f;
volatile float Sink;

int main(void) {
  static const struct fp_light Light[] = {{{-0.4f, 0.5f, 0.768f}, {1, 1, 1}}};
  static const struct fp_sphere Ball[] = {{{0, 0, 0}, 0.7815f, 0}};
  static const struct fp_material Mat[] = {
      {{0.1f, 0.02f, 0.02f}, {0.6f, 0.15f, 0.15f}, {0.5f, 0.5f, 0.5f}, 10.f}};
  struct fp_scene Sc = {160, 160, 1.f, {1, 1, 1}, 1, 1, Light, Ball, Mat};
  /* A pixel whose specular term is lit (n . l > 0, a pow to compute). */
  int X = 60, Y = 55;
  unsigned char A[3], B[3];
  int Shaded = 0;
  unsigned long Before = fastpow_emulated_count(); /* (Linux: the start-up probe's) */
  for (int Pass = 0; Pass < 2; ++Pass) {
    float Bv = Base, Sv = Exponent;
    table1_begin(1);
    float R = powf(Bv, Sv);
    table1_end(1);
    Sink = R;
    table1_begin(2);
    Shaded += libm_pixel(&Sc, X, Y, A);
    table1_end(2);
    table1_begin(3);
    Shaded += xfastpow_pixel(&Sc, X, Y, B);
    table1_end(3);
    float M = Base, N = Exponent;
    table1_begin(4);
    M = M * N;
    table1_end(4);
    Sink = M;
  }
  unsigned long Emulated = fastpow_emulated_count() - Before;
  printf("table1: shaded=%d libm=(%d,%d,%d) xfastpow=(%d,%d,%d) emulated=%lu\n", Shaded, A[0],
         A[1], A[2], B[0], B[1], B[2], Emulated);
  return Shaded != 4 || Emulated != 2;
}
