/* Compiled with -fast-specular-policy=total: nothing known of the inputs. */
#include <math.h>

float KERNEL(total_any)(float d) { return powf(d, 6.35f); }
float KERNEL(total_runtime)(float d, float s) { return powf(d, s); }
