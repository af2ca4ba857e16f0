/* The pure pair interactions of sph_iact.h, called directly (no cell list, no MPI): the viscosity factor on
   fluid-boundary pairs, and the symmetric pair update against two one-sided calls, bitwise, for every variant. */
#include "check_petsc_main.h"
#include <math.h>
#include <stdlib.h>
#include "sph_iact.h"
#include "sph_rates.h"
#include "sph_eos.h"

static void Params(SPHParams *par, PetscReal alpha, PetscReal visc_boundary)
{
  memset(par, 0, sizeof(*par));
  par->dx            = 0.01;
  par->h             = 0.013;
  par->rho0          = 1000;
  par->gamma         = 7;
  par->B             = 1e5;
  par->c0            = 10;
  par->alpha         = alpha;
  par->beta          = 0.1 * alpha;
  par->visc_boundary = visc_boundary;
  par->delta         = 0.1;
  par->nu            = 1e-3;
}

/* Particle i (fluid) moves at 1 m/s toward particle j (kind kj, at rest) one spacing away, both at rho0 so the
   pressures vanish and only the viscosity acts. Returns a_x of i. */
static PetscReal ViscousAx(PetscInt kj, PetscReal visc_boundary)
{
  SPHParams       par;
  SPHIactConsts   k;
  const PetscReal f[2] = {0, 0};
  SPHPart         pi = {1.0, 0, 1000, 0, 0.1, SPH_KIND_FLUID, 0, 0}, pj = {0, 0, 1000, 0, 0.1, kj, 0, 0};
  SPHRate         ri = {0, 0, 0, 0}, rj = {0, 0, 0, 0};

  Params(&par, 0.1, visc_boundary);
  SPHIactConstsSet(&par, f, &k);
  sph_part_derive(&pi);
  sph_part_derive(&pj);
  sph_iact_rates(&k, &pi, &pj, NULL, NULL, -0.01, 0.0, 1e-4, &ri, &rj, 1, 0, 0);
  ck_assert_double_eq_tol(ri.ax + rj.ax, 0.0, 1e-12); /* equal masses: the pair conserves momentum */
  return ri.ax;
}

/* -sph_visc_boundary scales the viscosity of fluid-boundary pairs only. */
START_TEST(visc_boundary_factor)
{
  const PetscReal full = ViscousAx(SPH_KIND_BOUNDARY, 1.0);
  ck_assert(full < -1.0); /* the approaching pair is braked */
  ck_assert_double_eq_tol(ViscousAx(SPH_KIND_BOUNDARY, 0.0), 0.0, 1e-12);
  ck_assert_double_eq_tol(ViscousAx(SPH_KIND_BOUNDARY, 0.5), 0.5 * full, 1e-9 * fabs(full));
  ck_assert_double_eq_tol(ViscousAx(SPH_KIND_FLUID, 0.0), ViscousAx(SPH_KIND_FLUID, 1.0), 1e-12);
  ck_assert_double_eq_tol(ViscousAx(SPH_KIND_FLUID, 1.0), full, 1e-9 * fabs(full)); /* same pair, same braking */
}
END_TEST

static PetscReal Uniform(PetscReal a, PetscReal b) { return a + (b - a) * rand() / (PetscReal)RAND_MAX; }

static void RandomPart(SPHPart *p, PetscInt kind)
{
  p->vx   = Uniform(-1, 1);
  p->vy   = Uniform(-1, 1);
  p->rho  = Uniform(990, 1010);
  p->m    = Uniform(0.09, 0.11);
  p->kind = kind;
  p->p    = sph_eos_pressure(p->rho, 1000, 1e5, 7);
  sph_part_derive(p);
}

static void Variant(const SPHIactConsts *k, const SPHPart *pi, const SPHPart *pj, const PetscReal *Li,
                    const PetscReal *Lj, PetscReal dx, PetscReal dy, SPHRate *ri, SPHRate *rj, int v)
{
  const PetscReal r2 = dx * dx + dy * dy;
  /* visc (none, artificial, laminar, both), diff, kgc as compile-time constants, as in the rates' variant table */
#define V(n, VISC, DIFF, KGC)                                               \
  case n:                                                                   \
    sph_iact_rates(k, pi, pj, Li, Lj, dx, dy, r2, ri, rj, VISC, DIFF, KGC); \
    break;
  switch (v) {
    V(0, 0, 0, 0)
    V(1, 1, 0, 0) V(2, 0, 1, 0) V(3, 1, 1, 0) V(4, 0, 2, 0) V(5, 1, 2, 0) V(6, 0, 0, 1) V(7, 1, 0, 1) V(8, 0, 1, 1)
        V(9, 1, 1, 1) V(10, 0, 2, 1) V(11, 1, 2, 1) V(12, 2, 0, 0) V(13, 3, 0, 0) V(14, 2, 2, 0) V(15, 3, 2, 0)
            V(16, 2, 0, 1) V(17, 3, 2, 1) default : sph_iact_rates(k, pi, pj, Li, Lj, dx, dy, r2, ri, rj, 3, 1, 1);
    break;
  }
#undef V
}

static int SameRate(const SPHRate *a, const SPHRate *b)
{
  return a->drho == b->drho && a->ax == b->ax && a->ay == b->ay && a->mu == b->mu;
}

/* The symmetric update of both particles equals the i-side of (i, j) plus the i-side of (j, i), bit for bit,
   over random pairs of every kind combination and every variant; moving pairs also change something. */
START_TEST(pair_symmetric_equals_one_sided)
{
  SPHParams       par;
  SPHIactConsts   k;
  const PetscReal f[2]    = {0.3, -9.81};
  PetscInt        changed = 0;

  srand(4242);
  Params(&par, 0.1, 0.5);
  SPHIactConstsSet(&par, f, &k);
  for (int v = 0; v < 19; v++) {
    for (int trial = 0; trial < 200; trial++) {
      const PetscInt ki = trial % 3 == 2 ? SPH_KIND_BOUNDARY : SPH_KIND_FLUID,
                     kj = trial % 3 == 1 ? SPH_KIND_MOVING : SPH_KIND_FLUID;
      SPHPart   pi, pj;
      PetscReal Li[3]   = {Uniform(0.8, 1.2), Uniform(-0.1, 0.1), Uniform(0.8, 1.2)},
                Lj[3]   = {Uniform(0.8, 1.2), Uniform(-0.1, 0.1), Uniform(0.8, 1.2)};
      const PetscReal r = Uniform(0.05, 1.99) * par.h, th = Uniform(0, 2 * M_PI), dx = r * cos(th), dy = r * sin(th);
      SPHRate         ri = {0.5, 0.1, -0.2, 0}, rj = {-0.5, 0.2, 0.1, 0}, ri1 = ri, rj1 = rj, scratch = {0, 0, 0, 0};
      RandomPart(&pi, ki);
      RandomPart(&pj, kj);
      Variant(&k, &pi, &pj, Li, Lj, dx, dy, &ri, &rj, v);
      Variant(&k, &pi, &pj, Li, Lj, dx, dy, &ri1, &scratch, v);
      Variant(&k, &pj, &pi, Lj, Li, -dx, -dy, &rj1, &scratch, v);
      ck_assert_msg(SameRate(&ri, &ri1) && SameRate(&rj, &rj1),
                    "variant %d trial %d: the pair update is not the two one-sided updates", v, trial);
      if (ri.ax != 0.1) changed++;
    }
  }
  ck_assert_int_eq(changed, 19 * 200);
}
END_TEST

/* The laminar term (Lo & Shao 2002) on a lattice in a shear flow u = U sin(k y), at rest in pressure: the SPH sum
   is nu d2u/dy2 = -nu k^2 U sin(k y) at the particle where sin(k y) = 1, to a few per cent at 20 spacings a
   wavelength, scales with nu, is zero across boundary pairs at -sph_visc_boundary 0, and absent with visc bit 2 off. */
static PetscReal LaminarAx(PetscReal nu, PetscReal visc_boundary, PetscInt kind, int visc)
{
  SPHParams       par;
  SPHIactConsts   k;
  const PetscReal f[2] = {0, 0}, dx = 0.01, kw = 2 * M_PI / (20 * dx), U = 1.0, y0 = 0.5 * M_PI / kw;
  SPHPart         pi = {U * sin(kw * y0), 0, 1000, 0, 1000 * dx * dx, SPH_KIND_FLUID, 0, 0};
  SPHRate         ri = {0, 0, 0, 0}, scratch = {0, 0, 0, 0};

  Params(&par, 0.0, visc_boundary);
  par.nu = nu;
  SPHIactConstsSet(&par, f, &k);
  sph_part_derive(&pi);
  for (int a = -3; a <= 3; a++)
    for (int b = -3; b <= 3; b++) {
      const PetscReal ddx = -a * dx, ddy = -b * dx, r2 = ddx * ddx + ddy * ddy; /* x_i - x_j */
      SPHPart         pj = {U * sin(kw * (y0 + b * dx)), 0, 1000, 0, 1000 * dx * dx, kind, 0, 0};
      if ((a == 0 && b == 0) || r2 >= 4 * par.h * par.h) continue;
      sph_part_derive(&pj);
      if (visc == 2)
        sph_iact_rates(&k, &pi, &pj, NULL, NULL, ddx, ddy, r2, &ri, &scratch, 2, 0, 0);
      else
        sph_iact_rates(&k, &pi, &pj, NULL, NULL, ddx, ddy, r2, &ri, &scratch, 0, 0, 0);
    }
  ck_assert_double_eq_tol(ri.ay, 0.0, 1e-12);
  return ri.ax;
}

START_TEST(laminar_shear)
{
  const PetscReal nu = 1e-3, kw = 2 * M_PI / 0.2, exact = -nu * kw * kw;
  const PetscReal ax = LaminarAx(nu, 1.0, SPH_KIND_FLUID, 2);
  ck_assert_msg(fabs(ax / exact - 1) < 0.05, "laminar term %g against nu u'' = %g", (double)ax, (double)exact);
  ck_assert_double_eq_tol(LaminarAx(2 * nu, 1.0, SPH_KIND_FLUID, 2), 2 * ax, 1e-9 * fabs(ax));
  ck_assert_double_eq_tol(LaminarAx(nu, 0.0, SPH_KIND_FLUID, 2), ax, 1e-12); /* fluid pairs: the factor does not act */
  ck_assert_double_eq_tol(LaminarAx(nu, 0.0, SPH_KIND_BOUNDARY, 2), 0.0, 1e-12);
  ck_assert_double_eq_tol(LaminarAx(nu, 1.0, SPH_KIND_FLUID, 0), 0.0, 1e-12);
}
END_TEST

/* Two boundary particles never interact: rigid walls have no density rate between themselves. */
START_TEST(boundary_pairs_skipped)
{
  SPHParams       par;
  SPHIactConsts   k;
  const PetscReal f[2] = {0, -9.81};
  SPHPart         pi, pj;
  SPHRate         ri = {0, 0, 0, 0}, rj = {0, 0, 0, 0};
  PetscReal       M[6] = {0}, G[2] = {0};

  Params(&par, 0.1, 1.0);
  SPHIactConstsSet(&par, f, &k);
  RandomPart(&pi, SPH_KIND_BOUNDARY);
  RandomPart(&pj, SPH_KIND_MOVING);
  sph_iact_rates(&k, &pi, &pj, NULL, NULL, 0.005, 0.003, 3.4e-5, &ri, &rj, 1, 2, 0);
  sph_iact_correction(SPH_KERNEL_CUBIC, par.h, &pi, &pj, 0.005, 0.003, 3.4e-5, M, M + 3, G, G + 1);
  ck_assert(ri.drho == 0 && ri.ax == 0 && rj.ay == 0 && ri.mu == 0 && M[0] == 0 && G[1] == 0);
}
END_TEST

int main(int argc, char **argv)
{
  Suite *s  = suite_create("iact");
  TCase *tc = tcase_create("core");

  tcase_add_test(tc, visc_boundary_factor);
  tcase_add_test(tc, pair_symmetric_equals_one_sided);
  tcase_add_test(tc, boundary_pairs_skipped);
  tcase_add_test(tc, laminar_shear);
  suite_add_tcase(s, tc);
  return CheckRunWithPetsc(&argc, &argv, s);
}
