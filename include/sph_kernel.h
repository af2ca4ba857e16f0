/* Cubic spline kernel of Monaghan & Lattanzio (1985), seed eq. 6, 2-D normalisation 10/(7 pi h^2), support 2h; and,
   beyond the seed (-sph_kernel wendland), the Wendland (1995) C2 kernel of the same support, W = 7/(4 pi h^2)
   (1 - q/2)^4 (1 + 2q), whose Fourier transform is positive, so particles do not pair at h = 1.5-2 dx (Dehnen & Aly
   2012). Pure functions: no MPI, no PETSc objects, so unit tests call them directly. */
#ifndef SPHWAVE_KERNEL_H
#define SPHWAVE_KERNEL_H
#include <math.h>
#include <stdint.h>
#include <string.h>

enum { SPH_KERNEL_CUBIC = 0, SPH_KERNEL_WENDLAND = 1 };

static inline double sph_kernel_sigma(double h) { return 10.0 / (7.0 * M_PI * h * h); }
static inline double sph_wendland_sigma(double h) { return 7.0 / (4.0 * M_PI * h * h); }

/* W(r, h) of eq. 6. */
static inline double sph_kernel_w(double r, double h)
{
  const double q = r / h, s = sph_kernel_sigma(h);
  if (q < 1.0) return s * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
  if (q < 2.0) {
    const double t = 2.0 - q;
    return 0.25 * s * t * t * t;
  }
  return 0.0;
}

/* dW/dr. */
static inline double sph_kernel_dwdr(double r, double h)
{
  const double q = r / h, s = sph_kernel_sigma(h);
  if (q < 1.0) return s / h * (-3.0 * q + 2.25 * q * q);
  if (q < 2.0) {
    const double t = 2.0 - q;
    return -0.75 * s / h * t * t;
  }
  return 0.0;
}

/* F(r) = (1/r) dW/dr, so grad_i W_ij = F(r_ij) (r_i - r_j). Written without the division for q < 1 so that it is
   finite at r = 0; callers pass r > 0 for q >= 1 (guaranteed since then r >= h). */
static inline double sph_kernel_f(double r, double h)
{
  const double q = r / h, s = sph_kernel_sigma(h);
  if (q < 1.0) return s / (h * h) * (-3.0 + 2.25 * q);
  if (q < 2.0) {
    const double t = 2.0 - q;
    return -0.75 * s / h * t * t / r;
  }
  return 0.0;
}
/* The Wendland C2 kernel: W(r, h) and F(r) = (1/r) dW/dr = -5 sigma/h^2 (1 - q/2)^3, finite at r = 0 without a
   second piece. */
static inline double sph_wendland_w(double r, double h)
{
  const double q = r / h, t = 1.0 - 0.5 * q;
  return q < 2.0 ? sph_wendland_sigma(h) * t * t * t * t * (1.0 + 2.0 * q) : 0.0;
}
static inline double sph_wendland_f(double r, double h)
{
  const double q = r / h, t = 1.0 - 0.5 * q;
  return q < 2.0 ? -5.0 * sph_wendland_sigma(h) / (h * h) * t * t * t : 0.0;
}

/* W and F of the kernel chosen by type (SPH_KERNEL_*). */
static inline double sph_kern_w(int type, double r, double h)
{
  return type == SPH_KERNEL_WENDLAND ? sph_wendland_w(r, h) : sph_kernel_w(r, h);
}
static inline double sph_kern_f(int type, double r, double h)
{
  return type == SPH_KERNEL_WENDLAND ? sph_wendland_f(r, h) : sph_kernel_f(r, h);
}

/* F from r^2 as the pair sums use it, constants computed once (sph_kernel_f_consts): kf = {sigma / h^2,
   -0.75 sigma / h, 1 / h, h^2, type, -5 sigma_W / h^2}. The branch tests r^2 rather than q, so it is decided without
   waiting for the square root, and q = r (1/h) saves a division: the same function as sph_kernel_f to a few ulp,
   not the same bits. */
static inline void sph_kernel_f_consts(int type, double h, double kf[6])
{
  const double s = sph_kernel_sigma(h);
  kf[0]          = s / (h * h);
  kf[1]          = -0.75 * s / h;
  kf[2]          = 1.0 / h;
  kf[3]          = h * h;
  kf[4]          = (double)type;
  kf[5]          = -5.0 * sph_wendland_sigma(h) / (h * h);
}

/* c ? a : b without a branch (the compiler turns a plain ?: of two computed values back into one): for choices
   the branch predictor cannot learn, such as which piece of the kernel a pair falls in. */
static inline double sph_select(int c, double a, double b)
{
  uint64_t       ua, ub;
  const uint64_t m = (uint64_t)0 - (uint64_t)(c != 0);
  double         r;
  memcpy(&ua, &a, sizeof ua);
  memcpy(&ub, &b, sizeof ub);
  ua = (ua & m) | (ub & ~m);
  memcpy(&r, &ua, sizeof r);
  return r;
}

static inline double sph_kernel_f_r2(double r2, const double kf[6])
{
  const double r = sqrt(r2), q = r * kf[2];
  if (kf[4] != 0.0) { /* Wendland: one piece (a branch on the run's kernel, the same for every pair) */
    const double t = 1.0 - 0.5 * q;
    return sph_select(q < 2.0, kf[5] * t * t * t, 0.0);
  }
  {
    const double t = 2.0 - q, inner = kf[0] * (-3.0 + 2.25 * q), outer = kf[1] * t * t / r;
    return sph_select(r2 < kf[3], inner, sph_select(q < 2.0, outer, 0.0));
  }
}
#if defined(__AVX2__)
#  include <immintrin.h>
/* The vector loop's helpers (sph_iact4.h): a where m is set, else b; a b + c and c - a b, fused where the machine
   has FMA. */
static inline __attribute__((always_inline)) __m256d sph4_sel(__m256d m, __m256d a, __m256d b)
{
  return _mm256_blendv_pd(b, a, m);
}
static inline __attribute__((always_inline)) __m256d sph4_fma(__m256d a, __m256d b, __m256d c)
{
#  if defined(__FMA__)
  return _mm256_fmadd_pd(a, b, c);
#  else
  return _mm256_add_pd(_mm256_mul_pd(a, b), c);
#  endif
}
static inline __attribute__((always_inline)) __m256d sph4_fnma(__m256d a, __m256d b, __m256d c)
{
#  if defined(__FMA__)
  return _mm256_fnmadd_pd(a, b, c);
#  else
  return _mm256_sub_pd(c, _mm256_mul_pd(a, b));
#  endif
}

/* sph_kernel_f_r2 four lanes at a time, for the vector loop: q = r/h, ir = 1/r (used only where the spline's outer
   piece is taken), inner = the lanes with r^2 < h^2; 0 beyond the support. The pieces and constants are those of
   sph_kernel_f_r2, so a change of the kernel is made here and there, side by side. */
static inline __attribute__((always_inline)) __m256d sph_kernel_f4(const double kf[6], __m256d q, __m256d ir,
                                                                   __m256d inner)
{
  const __m256d two = _mm256_set1_pd(2.0), supp = _mm256_cmp_pd(q, two, _CMP_LT_OQ);
  if (kf[4] != 0.0) { /* Wendland: kf[5] (1 - q/2)^3 */
    const __m256d tw = sph4_fnma(_mm256_set1_pd(0.5), q, _mm256_set1_pd(1.0));
    return _mm256_and_pd(supp, _mm256_mul_pd(_mm256_set1_pd(kf[5]), _mm256_mul_pd(_mm256_mul_pd(tw, tw), tw)));
  }
  {
    const __m256d t    = _mm256_sub_pd(two, q);
    const __m256d Fin  = _mm256_mul_pd(_mm256_set1_pd(kf[0]), sph4_fma(_mm256_set1_pd(2.25), q, _mm256_set1_pd(-3.0)));
    const __m256d Fout = _mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(_mm256_set1_pd(kf[1]), t), t), ir);
    return _mm256_and_pd(supp, sph4_sel(inner, Fin, Fout));
  }
}
#endif

/* The share of the kernel's weight in a wall of `rows` rows that a particle on the first fluid row sees, of what
   a wall as deep as the support would give: walls continue the lattice (spacing dx, h = hcoef dx), the first wall
   row a spacing from the particle. Cubic spline: 0.96 for 1 row at h = 1.3 dx, 0.975 for 2 rows at h = 2 dx, 0.73
   for 1 row. */
static inline double sph_kernel_wall_share(int type, double hcoef, int rows)
{
  double in = 0, all = 0;
  for (int j = 1; j <= (int)ceil(2 * hcoef); j++) {
    double row = 0;
    for (int i = -(int)ceil(2 * hcoef); i <= (int)ceil(2 * hcoef); i++)
      row += sph_kern_w(type, sqrt((double)(i * i + j * j)), hcoef);
    all += row;
    if (j <= rows) in += row;
  }
  return all > 0 ? in / all : 1.0;
}
#endif
