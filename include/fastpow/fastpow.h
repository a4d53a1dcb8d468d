/*===- fastpow/fastpow.h - Fastpow runtime reference, C API -------*- C -*-===*\
 *
 * The reference implementation of every Fastpow variant. The compiler plugin
 * emits IR that computes exactly these bits; tests check it.
 *
\*===----------------------------------------------------------------------===*/

#ifndef FASTPOW_FASTPOW_H
#define FASTPOW_FASTPOW_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Per-function control of the compiler plugin: opt a function in even
 * without -fast-specular, or out of it. */
#if defined(__clang__)
#define FASTPOW_ENABLE __attribute__((annotate("fastpow")))
#define FASTPOW_DISABLE __attribute__((annotate("no-fastpow")))
#else
#define FASTPOW_ENABLE
#define FASTPOW_DISABLE
#endif

/* The float entry points a loop would call have vector variants in the
 * runtime (fastpow/VectorVariants.def lists them: the x86-64 vector function
 * ABI's SSE2, AVX, AVX2 and AVX-512 ones, AArch64's Advanced SIMD ones,
 * unmasked and masked, each lane the scalar function's bits). GCC calls them
 * from the loops it vectorizes (-O3, or -O2 -ftree-vectorize; -fopenmp-simd
 * is not needed): `simd` names the variants, `const` says the functions read
 * no memory and set no errno. clang sees `const` alone; with the plugin
 * loaded its vectorizer calls the same variants (the plugin knows them from
 * VectorVariants.def, so no -fopenmp-simd is needed either). The runtime's
 * own sources define FASTPOW_RUNTIME_BUILD, so that GCC does not make
 * variants of its own from them. */
#if defined(__GNUC__) && !defined(__clang__) && (defined(__x86_64__) || defined(__aarch64__)) && \
    !defined(FASTPOW_RUNTIME_BUILD)
#define FASTPOW_VECTOR __attribute__((simd, const))
#elif defined(__GNUC__)
#define FASTPOW_VECTOR __attribute__((const))
#else
#define FASTPOW_VECTOR
#endif

/* Largest value of the 8.16 exponent register (255 + 65535/65536). */
#define FASTPOW_FIXED_MAX 0x00FFFFFFu

/* |s| in 8.16 fixed point: rounded to nearest (ties up), at least 1 for any
 * s != 0, FASTPOW_FIXED_MAX for |s| >= 256 and for NaN. */
uint32_t fastpow_exponent_to_fixed(float s);

/* Nonzero when s is in [0, 256), the exponents the datapath represents. */
int fastpow_exponent_in_range(float s);

/* The paper's datapath: base^(s_fixed / 65536) for base in [0, 1] (-0 is 0).
 * Defined bit for bit on every input; meaningful only on that domain. */
float fastpow_fixed(float base, uint32_t s_fixed);

/* fastpow_fixed(base, fastpow_exponent_to_fixed(s)). */
FASTPOW_VECTOR float fastpowf(float base, float s);

/* The same functions on raw IEEE bits, for exhaustive tests. */
uint32_t fastpow_bits(uint32_t base_bits, uint32_t s_fixed);

/* The wide core, for exponents in [256, 65536): |s| in 16.16 (saturating at
 * 0xFFFFFFFF), the full 8.23 log times it. */
uint32_t fastpow_exponent_to_fixed_wide(float s);
uint32_t fastpow_wide_bits(uint32_t base_bits, uint32_t s_fixed_wide);
float fastpowf_wide(float base, float s);

/* The fmul core (the pass's default for float): the same log and 2^eta
 * segments with the full 8.23 log, multiplied by s in float, for base in
 * [0, 1] and s in [0, 65536), where the bound holds (it computes any s >= 0):
 * no exponent register. */
uint32_t fastpow_fmul_bits(uint32_t base_bits, float s);
FASTPOW_VECTOR float fastpowf_fmul(float base, float s);

/* The accuracy ladder (fastpow/Rungs.h has the table): rungs 0 to
 * fastpow_rung_count() - 1, from the paper's datapath to polynomials. Each
 * computes base^s for base in [0, 1] and s in [0, its exponent limit), the
 * bits the pass emits for that rung. */
int fastpow_rung_count(void);
const char *fastpow_rung_name(int rung);
int fastpow_rung_find(const char *name); /* -1 when there is none */
double fastpow_rung_max_abs_error(int rung);
double fastpow_rung_max_rel_error(int rung); /* inf: unbounded */
double fastpow_rung_exponent_limit(int rung);
uint32_t fastpow_rung_bits(int rung, uint32_t base_bits, float s);
float fastpowf_rung(int rung, float base, float s);
/* A polynomial rung's fused form (one fmaf a Horner term), which the pass
 * emits where the target has fast FMA; the other rungs' as above. */
uint32_t fastpow_rung_bits_fused(int rung, uint32_t base_bits, float s);
float fastpowf_rung_fused(int rung, float base, float s);

/* Double base in [0, 1], 8.16 exponent; the result is a float widened.
 * fastpow_f64 converts s to float, then to 8.16. */
double fastpow_f64_fixed(double base, uint32_t s_fixed);
double fastpow_f64(double base, double s);

/* Every float x and s: IEEE special cases exactly as C's powf, the
 * approximation (the fmul core's segments on the signed log) elsewhere:
 * within 0.0197 on [0, 1], 2^(0.0236 |s|) * 1.0171 - 1 relative outside. */
FASTPOW_VECTOR float fastpowf_total(float x, float s);

/* The polynomial rungs by name: fastpowf_rung(fastpow_rung_find("polyN"), ...). */
FASTPOW_VECTOR float fastpowf_poly3(float base, float s);
FASTPOW_VECTOR float fastpowf_poly4(float base, float s);
FASTPOW_VECTOR float fastpowf_poly5(float base, float s);
FASTPOW_VECTOR float fastpowf_poly6(float base, float s);

/* x^n by the multiply chain the pass emits for small integer exponents
 * (n >= 1; n = 0 gives 1). */
float fastpow_chain_f32(float x, unsigned n);
double fastpow_chain_f64(double x, unsigned n);

/* The Fastpow instruction (docs/XFASTPOW.md): rd's low 32 bits for its
 * funct3 (0: rs2 is the 8.16 exponent, its low 24 bits; 1: 16.16) and the
 * operands' low 32 bits. The paper rung's datapath: what hw/'s unit computes. */
uint32_t fastpow_xfastpow(uint32_t funct3, uint32_t rs1, uint32_t rs2);

/* Trap and emulate the instruction where the core lacks the unit: on RISC-V
 * Linux a SIGILL handler computes it with the reference. Installed at
 * start-up in every program with xfastpow code; 0 on success (also when it
 * already is), -1 elsewhere. Other illegal instructions go to the previous
 * handler. */
int fastpow_install_emulation(void);

/* How many fastpow instructions the handler has emulated. */
unsigned long fastpow_emulated_count(void);

/* The largest |fastpowf(x, s) - pow(x, s)| for x in [0, 1], s in [0, 256),
 * as measured in docs/ACCURACY.md; the pass's remarks quote the same bound. */
double fastpow_max_abs_error(void);

/* The maximum absolute error the paper reports, on its own grid. */
#define FASTPOW_PAPER_MAX_ABS_ERROR 0.019217

#ifdef __cplusplus
}
#endif

#endif /* FASTPOW_FASTPOW_H */
