/* Phong shading of one pixel (Eq. 1 of the paper), shared by shade.c (CPU)
 * and shade.cu (CUDA): ambient, and per light diffuse and (R.V)^S, per
 * channel, with per-pixel normals on spheres, into 8-bit RGB. The including
 * file defines FP_FUNC (its function qualifiers) and FP_POW (its powf). */
#ifndef FASTPOW_RENDER_PHONG_H
#define FASTPOW_RENDER_PHONG_H

#include "scene_abi.h"

FP_FUNC float fp_dot3(const float *a, const float *b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* Shades pixel (x, y) of an orthographic view down -z into out[0..2];
 * returns whether a sphere covers it. */
FP_FUNC int fp_shade_pixel(const struct fp_scene *sc, int x, int y, unsigned char *out) {
  const float view[3] = {0.f, 0.f, 1.f};
  float aspect = (float)sc->width / (float)sc->height;
  float px = ((x + 0.5f) / sc->width * 2.f - 1.f) * aspect * sc->view;
  float py = (1.f - (y + 0.5f) / sc->height * 2.f) * sc->view;
  int hit = -1;
  float best = -__builtin_inff(), n[3] = {0, 0, 0};
  for (int s = 0; s < sc->nspheres; ++s) {
    const struct fp_sphere *sp = &sc->spheres[s];
    float dx = px - sp->centre[0], dy = py - sp->centre[1];
    float h = sp->radius * sp->radius - dx * dx - dy * dy;
    if (h < 0.f)
      continue;
    float z = sp->centre[2] + __builtin_sqrtf(h);
    if (z > best) {
      best = z, hit = s;
      n[0] = dx / sp->radius, n[1] = dy / sp->radius;
      n[2] = (z - sp->centre[2]) / sp->radius;
    }
  }
  if (hit < 0) {
    out[0] = out[1] = out[2] = 0;
    return 0;
  }
  const struct fp_material *m = &sc->materials[sc->spheres[hit].material];
  float c[3];
  for (int k = 0; k < 3; ++k)
    c[k] = sc->ambient[k] * m->ka[k];
  for (int l = 0; l < sc->nlights; ++l) {
    const struct fp_light *li = &sc->lights[l];
    float ndl = fp_dot3(n, li->dir);
    if (ndl <= 0.f)
      continue;
    /* R = 2 (N.L) N - L; the specular term is (R.V)^S, clamped from below
     * only, as shading code writes it. */
    float r[3] = {2.f * ndl * n[0] - li->dir[0], 2.f * ndl * n[1] - li->dir[1],
                  2.f * ndl * n[2] - li->dir[2]};
    float spec = FP_POW(__builtin_fmaxf(fp_dot3(r, view), 0.f), m->shininess);
    for (int k = 0; k < 3; ++k)
      c[k] += li->color[k] * (m->kd[k] * ndl + m->ks[k] * spec);
  }
  for (int k = 0; k < 3; ++k) {
    float v = c[k] < 1.f ? c[k] : 1.f;
    out[k] = (unsigned char)(v * 255.f + 0.5f);
  }
  return 1;
}

#endif
