/* Phong shading of one pixel (Eq. 1 of the paper), shared by shade.c (CPU),
 * deferred.c (CPU, a G-buffer and a lighting pass) and shade.cu (CUDA):
 * ambient, and per light diffuse and (R.V)^S, per channel, with per-pixel
 * normals on spheres, into 8-bit RGB. The including file defines FP_FUNC
 * (its function qualifiers) and FP_POW (its powf). */
#ifndef FASTPOW_RENDER_PHONG_H
#define FASTPOW_RENDER_PHONG_H

#include "scene_abi.h"

FP_FUNC float fp_dot3(const float *a, const float *b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* The sphere seen at pixel (x, y) of an orthographic view down -z, and its
 * unit normal there in n[0..2]; -1 where none is (n is then 0). */
FP_FUNC int fp_surface(const struct fp_scene *sc, int x, int y, float *n) {
  float aspect = (float)sc->width / (float)sc->height;
  float px = ((x + 0.5f) / sc->width * 2.f - 1.f) * aspect * sc->view;
  float py = (1.f - (y + 0.5f) / sc->height * 2.f) * sc->view;
  int hit = -1;
  float best = -__builtin_inff();
  n[0] = n[1] = n[2] = 0.f;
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
  return hit;
}

/* The specular term (R.V)^S of one light (unit vector dir, ndl = N.L) at a
 * unit normal n, the viewer along +z: R = 2 (N.L) N - L, and R.V clamped
 * from below only, as shading code writes it. With V = (0, 0, 1), R.V is
 * R's z component (the other products are zeros, which C's float rules
 * would otherwise make the code compute). */
FP_FUNC float fp_specular(const float *n, const float *dir, float ndl, float shininess) {
  float rv = 2.f * ndl * n[2] - dir[2];
  return FP_POW(__builtin_fmaxf(rv, 0.f), shininess);
}

/* Channel k's light: color (kd N.L + ks (R.V)^S). */
FP_FUNC float fp_light_channel(const struct fp_light *li, int k, float kd, float ks, float ndl,
                               float spec) {
  return li->color[k] * (kd * ndl + ks * spec);
}

/* A channel in [0, 1] as an 8-bit level (above 1 saturates). */
FP_FUNC unsigned char fp_level(float c) {
  float v = c < 1.f ? c : 1.f;
  return (unsigned char)(v * 255.f + 0.5f);
}

/* Shades pixel (x, y) into out[0..2]; returns whether a sphere covers it. */
FP_FUNC int fp_shade_pixel(const struct fp_scene *sc, int x, int y, unsigned char *out) {
  float n[3];
  int hit = fp_surface(sc, x, y, n);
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
    float spec = fp_specular(n, li->dir, ndl, m->shininess);
    for (int k = 0; k < 3; ++k)
      c[k] += fp_light_channel(li, k, m->kd[k], m->ks[k], ndl, spec);
  }
  for (int k = 0; k < 3; ++k)
    out[k] = fp_level(c[k]);
  return 1;
}

#endif
