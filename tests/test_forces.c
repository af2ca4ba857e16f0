/* The pair sums of eq. 4 on a hand-built cell list of two particles (serial; PETSc only for its allocator). */
#include "check_petsc_main.h"
#include <math.h>
#include "sph_forces.h"
#include "sph_scene.h"

typedef struct {
  CellList  cl;
  PetscInt  start[2], nown[1], owner[2], slot[2], kind[2];
  PetscReal x[2], y[2], vx[2], vy[2], rho[2], p[2], m[2], drho[2], ax[2], ay[2], mu[2];
} Pair;

/* Particle 0 (fluid) moves at 1 m/s toward particle 1 (kind k1, at rest) one spacing away, both at rho0 so the
   pressures vanish and only the viscosity acts. */
static void PairSetup(Pair *P, PetscInt k1)
{
  CellList *cl = &P->cl;
  memset(P, 0, sizeof(*P));
  P->start[0] = 0; P->start[1] = 2; P->nown[0] = 2;
  P->owner[0] = 0; P->owner[1] = 1; P->slot[0] = 0; P->slot[1] = 1;
  P->kind[0] = SPH_KIND_FLUID; P->kind[1] = k1;
  P->x[1] = 0.01;
  P->vx[0] = 1.0;
  for (int i = 0; i < 2; i++) { P->rho[i] = 1000.0; P->m[i] = 0.1; }
  cl->n = cl->cap = 2; cl->gx = cl->gy = 1; cl->nowned = 2;
  cl->start = P->start; cl->nown = P->nown; cl->owner = P->owner; cl->slot = P->slot; cl->kind = P->kind;
  cl->x = P->x; cl->y = P->y; cl->vx = P->vx; cl->vy = P->vy; cl->rho = P->rho; cl->p = P->p; cl->m = P->m;
  cl->drho = P->drho; cl->ax = P->ax; cl->ay = P->ay; cl->mu = P->mu;
}

static PetscReal ViscousAx(PetscInt k1, PetscReal visc_boundary)
{
  Pair            P;
  SPHParams       par;
  const PetscReal f[2] = {0, 0};
  memset(&par, 0, sizeof(par));
  par.dx = 0.01; par.h = 0.013; par.rho0 = 1000; par.gamma = 7; par.B = 1e5; par.c0 = 10;
  par.alpha = 0.1; par.visc_boundary = visc_boundary;
  PairSetup(&P, k1);
  ck_assert_int_eq(SPHComputeRates(&P.cl, &par, f), 0);
  ck_assert_double_eq_tol(P.ax[0] + P.ax[1], 0.0, 1e-12); /* equal masses: the pair conserves momentum */
  return P.ax[0];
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

int main(int argc, char **argv)
{
  Suite *s  = suite_create("forces");
  TCase *tc = tcase_create("core");

  tcase_add_test(tc, visc_boundary_factor);
  suite_add_tcase(s, tc);
  return CheckRunWithPetsc(&argc, &argv, s);
}
