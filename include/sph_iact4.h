/* Seed eq. 4 over the pair list four partners at a time (AVX2): the pairs, the formulas and the masks of
   sph_iact_rates (with the kernel gradient correction when kgc is set), evaluated in vector lanes. Three of its four
   divisions become one: 1/r, 1/(r^2 + eta^2) and 1/(rho_i + rho_j) are products of one reciprocal, so the sums agree
   with the scalar loop to round-off, not bit for bit. Each slot's own sums stay in registers over its partners, whose
   sums are added lane by lane in list order (a slot's partners are distinct, so lanes never collide). Without AVX2 the
   scalar loop runs (SPH_HAVE_IACT4 0). */
#ifndef SPHWAVE_IACT4_H
#define SPHWAVE_IACT4_H
#include <stddef.h>
#include "sph_iact.h"
#include "sph_parallel.h"

#if defined(__AVX2__)
#  include <immintrin.h>
#  define SPH_HAVE_IACT4 1 /* its kernel and helpers are sph_kernel.h's */

/* Rows r0..r3 of four doubles to columns c[k] = {r0[k], r1[k], r2[k], r3[k]}. */
static inline __attribute__((always_inline)) void sph4_transpose(__m256d r0, __m256d r1, __m256d r2, __m256d r3,
                                                                 __m256d c[4])
{
  const __m256d t0 = _mm256_unpacklo_pd(r0, r1), t1 = _mm256_unpackhi_pd(r0, r1);
  const __m256d t2 = _mm256_unpacklo_pd(r2, r3), t3 = _mm256_unpackhi_pd(r2, r3);
  c[0] = _mm256_permute2f128_pd(t0, t2, 0x20);
  c[1] = _mm256_permute2f128_pd(t1, t3, 0x20);
  c[2] = _mm256_permute2f128_pd(t0, t2, 0x31);
  c[3] = _mm256_permute2f128_pd(t1, t3, 0x31);
}

static inline __attribute__((always_inline)) double sph4_hsum(__m256d v)
{
  double a[4];
  _mm256_storeu_pd(a, v);
  return (a[0] + a[1]) + (a[2] + a[3]);
}

/* The rates of every listed pair closer than sqrt(rc2) into rate[] (zeroed by the caller), as
   CellListForEachListedPair with sph_iact_rates(visc, diff, kgc), visc its bits (1 artificial, 2 laminar). part[]
   carries sph_part_derive's values; L the correction matrices (Lxx, Lxy, Lyy) per slot, read only with kgc. */
static inline __attribute__((always_inline)) void sph_rates_listed4(const CellList *cl, const SPHPart *part,
                                                                    SPHRate *rate, const SPHIactConsts *c,
                                                                    const PetscReal *L, PetscReal rc2, const int visc,
                                                                    const int diff, const int kgc)
{
  /* two halves of a slot's record: {vx, vy, rho, p} and {m, kind, pr, V} */
  _Static_assert(offsetof(SPHRate, drho) == 0 && offsetof(SPHRate, ax) == 8 && offsetof(SPHRate, ay) == 16 &&
                     offsetof(SPHRate, mu) == 24,
                 "SPHRate layout");
  _Static_assert(offsetof(SPHPart, vx) == 0 && offsetof(SPHPart, vy) == 8 && offsetof(SPHPart, rho) == 16 &&
                     offsetof(SPHPart, m) == 32 && offsetof(SPHPart, kind) == 40 && offsetof(SPHPart, pr) == 48 &&
                     offsetof(SPHPart, V) == 56 && sizeof(((SPHPart *)0)->kind) == 8,
                 "SPHPart layout");
  const PetscReal *x = cl->x, *y = cl->y;
  const PetscInt  *pstart = cl->pstart, *pj = cl->pj, n = cl->n;
  const __m256d    vrc2 = _mm256_set1_pd(rc2), vh2 = _mm256_set1_pd(c->kf[3]), two = _mm256_set1_pd(2.0);
  const __m256d    kf2 = _mm256_set1_pd(c->kf[2]), eta2 = _mm256_set1_pd(c->eta2);
  const __m256d    vh = _mm256_set1_pd(c->h), zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0);
  const __m256d    ac0f = _mm256_set1_pd(c->alpha_c0[0]), ac0b = _mm256_set1_pd(c->alpha_c0[1]);
  const __m256d    bf = _mm256_set1_pd(c->beta[0]), bb = _mm256_set1_pd(c->beta[1]);
  const __m256d    nu4f = _mm256_set1_pd(c->nu4[0]), nu4b = _mm256_set1_pd(c->nu4[1]);
  const __m256d dcoef = _mm256_set1_pd(c->dcoef), hyx = _mm256_set1_pd(c->hydro[0]), hyy = _mm256_set1_pd(c->hydro[1]);
  const __m256d hk0 = _mm256_set1_pd(c->hk[0]), hk1 = _mm256_set1_pd(c->hk[1]);
  const __m256d absmask = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7fffffffffffffffLL));
  const __m256i fluidk = _mm256_set1_epi64x(SPH_KIND_FLUID), lane = _mm256_set_epi64x(3, 2, 1, 0);

  for (PetscInt i = 0; i < n; i++) {
    const PetscInt k0 = pstart[i], k1 = pstart[i + 1];
    if (k0 == k1) continue;
    const SPHPart *a  = &part[i];
    const __m256d  xi = _mm256_set1_pd(x[i]), yi = _mm256_set1_pd(y[i]), vxi = _mm256_set1_pd(a->vx),
                  vyi  = _mm256_set1_pd(a->vy);
    const __m256d rhoi = _mm256_set1_pd(a->rho), pri = _mm256_set1_pd(a->pr), mi = _mm256_set1_pd(a->m),
                  Vi   = _mm256_set1_pd(a->V);
    const __m256d fi   = a->kind == SPH_KIND_FLUID ? _mm256_castsi256_pd(_mm256_set1_epi64x(-1)) : zero;
    const __m256d Lxxi = kgc ? _mm256_set1_pd(L[3 * i]) : zero, Lxyi = kgc ? _mm256_set1_pd(L[3 * i + 1]) : zero,
                  Lyyi = kgc ? _mm256_set1_pd(L[3 * i + 2]) : zero;
    __m256d sdrho = zero, sax = zero, say = zero, smu = zero;

    for (PetscInt k = k0; k < k1; k += 4) {
      const PetscInt m = k1 - k < 4 ? k1 - k : 4;
      /* spare lanes read the next slot's partners (the list is padded at its end), masked */
      const PetscInt *jj    = pj + k;
      const __m256d   valid = _mm256_castsi256_pd(_mm256_cmpgt_epi64(_mm256_set1_epi64x(m), lane));
      const __m256d   xj    = _mm256_set_pd(x[jj[3]], x[jj[2]], x[jj[1]], x[jj[0]]),
                    yj      = _mm256_set_pd(y[jj[3]], y[jj[2]], y[jj[1]], y[jj[0]]);
      __m256d A[4], B[4];
      sph4_transpose(_mm256_loadu_pd(&part[jj[0]].vx), _mm256_loadu_pd(&part[jj[1]].vx),
                     _mm256_loadu_pd(&part[jj[2]].vx), _mm256_loadu_pd(&part[jj[3]].vx), A);
      sph4_transpose(_mm256_loadu_pd(&part[jj[0]].m), _mm256_loadu_pd(&part[jj[1]].m), _mm256_loadu_pd(&part[jj[2]].m),
                     _mm256_loadu_pd(&part[jj[3]].m), B);
      const __m256d vxj = A[0], vyj = A[1], rhoj = A[2], mj = B[0], prj = B[2], Vj = B[3];
      const __m256d fj = _mm256_castsi256_pd(_mm256_cmpeq_epi64(_mm256_castpd_si256(B[1]), fluidk));
      const __m256d ff = _mm256_and_pd(fi, fj); /* both fluid */

      const __m256d dx = _mm256_sub_pd(xi, xj), dy = _mm256_sub_pd(yi, yj);
      const __m256d r2    = sph4_fma(dx, dx, _mm256_mul_pd(dy, dy));
      const __m256d in    = _mm256_and_pd(valid, _mm256_cmp_pd(r2, vrc2, _CMP_LT_OQ));
      const __m256d inner = _mm256_cmp_pd(r2, vh2, _CMP_LT_OQ);
      const __m256d r = _mm256_sqrt_pd(r2), q = _mm256_mul_pd(r, kf2);
      /* one reciprocal for three, of r^2 rather than r so that it need not wait for the square root: 1/r is
         r/r^2; r^2 is replaced by h^2 where the inner piece (which needs no 1/r) is taken, so nothing divides by
         zero when two particles coincide */
      const __m256d rr = sph4_sel(inner, vh2, r2), e = _mm256_add_pd(r2, eta2);
      const __m256d s  = visc ? _mm256_add_pd(rhoi, rhoj) : one;
      const __m256d es = _mm256_mul_pd(e, s), R = _mm256_div_pd(one, _mm256_mul_pd(rr, es));
      const __m256d ir = _mm256_mul_pd(_mm256_mul_pd(R, es), r), ie = _mm256_mul_pd(R, _mm256_mul_pd(rr, s));
      const __m256d F  = _mm256_and_pd(in, sph_kernel_f4(c->kf, q, ir, inner));
      const __m256d gx = _mm256_mul_pd(F, dx), gy = _mm256_mul_pd(F, dy);
      const __m256d vx = _mm256_sub_pd(vxi, vxj), vy = _mm256_sub_pd(vyi, vyj);
      const __m256d vg = sph4_fma(vx, gx, _mm256_mul_pd(vy, gy));
      const __m256d vr = sph4_fma(vx, dx, _mm256_mul_pd(vy, dy));
      const __m256d mu = _mm256_mul_pd(_mm256_mul_pd(vh, vr), ie);
      __m256d       P  = _mm256_add_pd(pri, prj);
      if (visc & 1) {
        const __m256d al = sph4_sel(ff, ac0f, ac0b), be = sph4_sel(ff, bf, bb);
        const __m256d Pi = _mm256_mul_pd(
            _mm256_mul_pd(sph4_fma(_mm256_mul_pd(be, mu), mu, _mm256_mul_pd(_mm256_sub_pd(zero, al), mu)), two),
            _mm256_mul_pd(R, _mm256_mul_pd(rr, e)));
        P = sph4_sel(_mm256_cmp_pd(vr, zero, _CMP_LT_OQ), _mm256_add_pd(P, Pi), P);
      }
      __m256d di = _mm256_mul_pd(mj, vg), dj = _mm256_mul_pd(mi, vg);
      if (diff) {
        const __m256d dh = diff == 2 ? _mm256_mul_pd(sph4_fma(hyx, dx, _mm256_mul_pd(hyy, dy)),
                                                     sph4_fma(hk1, _mm256_add_pd(rhoi, rhoj), hk0))
                                     : zero;
        const __m256d w =
            _mm256_and_pd(ff, _mm256_mul_pd(_mm256_mul_pd(dcoef, _mm256_sub_pd(zero, F)), _mm256_mul_pd(r2, ie)));
        di = sph4_fma(_mm256_mul_pd(w, _mm256_sub_pd(_mm256_sub_pd(rhoj, rhoi), dh)), Vj, di);
        dj = sph4_fma(_mm256_mul_pd(w, _mm256_add_pd(_mm256_sub_pd(rhoi, rhoj), dh)), Vi, dj);
      }
      __m256d Gx = gx, Gy = gy; /* the momentum equation's gradient: corrected by (L_i + L_j)/2 */
      if (kgc) {
        const __m256d half = _mm256_set1_pd(0.5);
        const __m256d Lxx  = _mm256_add_pd(Lxxi, _mm256_set_pd(L[3 * jj[3]], L[3 * jj[2]], L[3 * jj[1]], L[3 * jj[0]]));
        const __m256d Lxy =
            _mm256_add_pd(Lxyi, _mm256_set_pd(L[3 * jj[3] + 1], L[3 * jj[2] + 1], L[3 * jj[1] + 1], L[3 * jj[0] + 1]));
        const __m256d Lyy =
            _mm256_add_pd(Lyyi, _mm256_set_pd(L[3 * jj[3] + 2], L[3 * jj[2] + 2], L[3 * jj[1] + 2], L[3 * jj[0] + 2]));
        Gx = _mm256_mul_pd(half, sph4_fma(Lxx, gx, _mm256_mul_pd(Lxy, gy)));
        Gy = _mm256_mul_pd(half, sph4_fma(Lxy, gx, _mm256_mul_pd(Lyy, gy)));
      }
      __m256d PGx = _mm256_mul_pd(P, Gx), PGy = _mm256_mul_pd(P, Gy);
      if (visc & 2) { /* the laminar term, 1/(rho_i + rho_j) = R rr e, taken off the pressure's P grad W */
        const __m256d K = _mm256_mul_pd(_mm256_mul_pd(sph4_sel(ff, nu4f, nu4b), _mm256_mul_pd(F, r2)),
                                        _mm256_mul_pd(ie, _mm256_mul_pd(R, _mm256_mul_pd(rr, e))));
        PGx             = sph4_fnma(K, vx, PGx);
        PGy             = sph4_fnma(K, vy, PGy);
      }
      const __m256d amu = _mm256_and_pd(in, _mm256_and_pd(absmask, mu));
      sdrho             = _mm256_add_pd(sdrho, di);
      sax               = sph4_fnma(mj, PGx, sax);
      say               = sph4_fnma(mj, PGy, say);
      smu               = _mm256_max_pd(smu, amu);
      { /* partner l's record {drho, ax, ay, mu} is one vector: add the first three, take the larger mu */
        __m256d inc[4];
        sph4_transpose(dj, _mm256_mul_pd(mi, PGx), _mm256_mul_pd(mi, PGy), amu, inc);
        for (PetscInt l = 0; l < m; l++) {
          double       *rj  = &rate[jj[l]].drho;
          const __m256d old = _mm256_loadu_pd(rj);
          _mm256_storeu_pd(rj, _mm256_blend_pd(_mm256_add_pd(old, inc[l]), _mm256_max_pd(old, inc[l]), 0x8));
        }
      }
    }
    {
      SPHRate *ri = &rate[i];
      double   am[4];
      ri->drho += sph4_hsum(sdrho);
      ri->ax += sph4_hsum(sax);
      ri->ay += sph4_hsum(say);
      _mm256_storeu_pd(am, smu);
      for (int l = 0; l < 4; l++)
        if (am[l] > ri->mu) ri->mu = am[l];
    }
  }
}
#else
#  define SPH_HAVE_IACT4 0
#endif
#endif
