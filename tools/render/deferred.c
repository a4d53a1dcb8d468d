/* The paper's experiment as real renderers shade many pixels: a deferred
 * pass. KERNEL(gbuffer) writes each pixel's unit normal and material once
 * (no pow: the same in every build); KERNEL(light) then shades the G-buffer
 * a tile at a time, one light at a time over the tile's pixels, in loops the
 * vectorizer widens: the exponent is the pixel's material's, the base is
 * clamped from below only. The same phong.h arithmetic, in the same order,
 * as the per-pixel render (shade.c), so that with pow both give the same
 * image. Compiled plainly and with -fast-specular at the defaults (the cost
 * model on), at -O2 and at -O2 -march=native. */
#include <math.h>

#define FP_FUNC static inline
#define FP_POW powf
#include "phong.h"

void KERNEL(gbuffer)(const struct fp_scene *sc, struct fp_gbuffer *g) {
  for (int y = 0; y < sc->height; ++y)
    for (int x = 0; x < sc->width; ++x) {
      int i = y * sc->width + x;
      float n[3];
      int hit = fp_surface(sc, x, y, n);
      const struct fp_material *m = hit < 0 ? 0 : &sc->materials[sc->spheres[hit].material];
      g->nx[i] = n[0], g->ny[i] = n[1], g->nz[i] = n[2];
      for (int k = 0; k < 3; ++k) {
        g->ka[k][i] = m ? m->ka[k] : 0.f;
        g->kd[k][i] = m ? m->kd[k] : 0.f;
        g->ks[k][i] = m ? m->ks[k] : 0.f;
      }
      g->shininess[i] = m ? m->shininess : 1.f;
    }
}

/* Tiles small enough that a tile's channels stay in the L1 cache across
 * the lights. */
enum { TILE = 512 };

void KERNEL(light)(const struct fp_scene *restrict sc, const struct fp_gbuffer *restrict g,
                   unsigned char *restrict rgb) {
  for (int t = 0; t < g->pixels; t += TILE) {
    const int len = g->pixels - t < TILE ? g->pixels - t : TILE;
    float c[3][TILE];
    for (int k = 0; k < 3; ++k) {
      const float *restrict ka = g->ka[k] + t;
      for (int i = 0; i < len; ++i)
        c[k][i] = sc->ambient[k] * ka[i];
    }
    const float *restrict nx = g->nx + t, *restrict ny = g->ny + t, *restrict nz = g->nz + t;
    const float *restrict shininess = g->shininess + t;
    const float *restrict kd0 = g->kd[0] + t, *restrict kd1 = g->kd[1] + t, *restrict kd2 = g->kd[2] + t;
    const float *restrict ks0 = g->ks[0] + t, *restrict ks1 = g->ks[1] + t, *restrict ks2 = g->ks[2] + t;
    for (int l = 0; l < sc->nlights; ++l) {
      const struct fp_light li = sc->lights[l];
      for (int i = 0; i < len; ++i) {
        float n[3] = {nx[i], ny[i], nz[i]};
        float ndl = fp_dot3(n, li.dir);
        float spec = fp_specular(n, li.dir, ndl, shininess[i]);
        /* The per-pixel loop's "if (N.L <= 0) continue", branch-free:
         * adding +0 leaves a channel as it was. The material is read for
         * every pixel, so that the loads are not conditional (which would
         * make them, and the stores to c, masked memory operations in a
         * vector loop). */
        int lit = ndl > 0.f;
        float d0 = kd0[i], d1 = kd1[i], d2 = kd2[i], s0 = ks0[i], s1 = ks1[i], s2 = ks2[i];
        c[0][i] += lit ? fp_light_channel(&li, 0, d0, s0, ndl, spec) : 0.f;
        c[1][i] += lit ? fp_light_channel(&li, 1, d1, s1, ndl, spec) : 0.f;
        c[2][i] += lit ? fp_light_channel(&li, 2, d2, s2, ndl, spec) : 0.f;
      }
    }
    for (int i = 0; i < len; ++i)
      for (int k = 0; k < 3; ++k)
        rgb[3 * (t + i) + k] = fp_level(c[k][i]);
  }
}
