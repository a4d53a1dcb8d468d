/* The paper's Fig. 11 scene (tools/render/scenes/ball-s10.scene) shaded
 * once by render(), which one of three builds of tools/render/shade.c
 * provides: libm's powf, the software sequence, or the Fastpow
 * instruction. tools/xfastpow/count_insns.py runs it under qemu-riscv64 and
 * counts the instructions executed per shaded pixel. */
#include <stdio.h>
#include <stdlib.h>

#include "fastpow/fastpow.h"
#include "../../tools/render/scene_abi.h"

int render(const struct fp_scene *sc, unsigned char *rgb);

int main(void) {
  static const struct fp_light Light[] = {{{-0.4f, 0.5f, 0.768f}, {1, 1, 1}}};
  static const struct fp_sphere Ball[] = {{{0, 0, 0}, 0.7815f, 0}};
  static const struct fp_material Mat[] = {
      {{0.1f, 0.02f, 0.02f}, {0.6f, 0.15f, 0.15f}, {0.5f, 0.5f, 0.5f}, 10.f}};
  struct fp_scene Sc = {160, 160, 1.f, {1, 1, 1}, 1, 1, Light, Ball, Mat};
  unsigned char *Rgb = calloc((size_t)Sc.width * (size_t)Sc.height * 3, 1);
  unsigned long Before = fastpow_emulated_count();
  int Shaded = render(&Sc, Rgb);
  unsigned long Sum = 0;
  for (int I = 0; I < Sc.width * Sc.height * 3; ++I)
    Sum = Sum * 31 + Rgb[I];
  printf("shaded=%d pixels=%d emulated=%lu checksum=%lu\n", Shaded, Sc.width * Sc.height,
         fastpow_emulated_count() - Before, Sum);
  return 0;
}
