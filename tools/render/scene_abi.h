/* The scene as the shading kernels see it (C, shared with render.cpp). */
#ifndef FASTPOW_RENDER_SCENE_ABI_H
#define FASTPOW_RENDER_SCENE_ABI_H

struct fp_material {
  float ka[3], kd[3], ks[3], shininess;
};
struct fp_light {
  float dir[3], color[3]; /* dir: unit vector towards the light. */
};
struct fp_sphere {
  float centre[3], radius;
  int material;
};
struct fp_scene {
  int width, height;
  float view; /* Orthographic camera down -z: half the view's height. */
  float ambient[3];
  int nlights, nspheres;
  const struct fp_light *lights;
  const struct fp_sphere *spheres;
  const struct fp_material *materials;
};

/* A deferred renderer's G-buffer (deferred.c), one plane a field: per pixel
 * the unit normal and the material's coefficients and exponent (0, and
 * exponent 1, where no sphere is). */
struct fp_gbuffer {
  int pixels;
  float *nx, *ny, *nz;
  float *ka[3], *kd[3], *ks[3];
  float *shininess;
};

#endif
