/* Packing of the fluid against walls (sph_packing.h), serial: PETSc only for its allocator. */
#include "check_petsc_main.h"
#include <math.h>
#include "sph_packing.h"

/* A column of rows at x = 0..W-1: fixed boundary rows at y = -0.5 and -1.5, movable fluid rows y0 + k (k < nm),
   fixed fluid rows above them up to y = 8.5; the two outer columns are held, as the rest of the lattice would hold
   them. Returns the point count. */
static PetscInt Column(PetscReal *x, PetscReal *y, PetscBool *mv, PetscReal y0, PetscInt nm, PetscInt W)
{
  PetscInt n = 0;
  for (PetscInt i = 0; i < W; i++) {
    for (int r = 0; r < 2; r++) {
      x[n]    = i;
      y[n]    = -0.5 - r;
      mv[n++] = PETSC_FALSE;
    }
    for (PetscInt k = 0; k < nm; k++) {
      x[n]    = i;
      y[n]    = y0 + k;
      mv[n++] = i > 0 && i < W - 1;
    }
    for (PetscReal yy = y0 + nm; yy < 8.6; yy += 1.0) {
      x[n]    = i;
      y[n]    = yy;
      mv[n++] = PETSC_FALSE;
    }
  }
  return n;
}

static PetscReal Floor(void *ctx, PetscReal x, PetscReal y)
{
  (void)ctx;
  (void)x;
  return y;
} /* wall at y = 0 */

START_TEST(lattice_stays)
{
  PetscReal x[400], y[400], y1[400];
  PetscBool mv[400];
  PetscInt  n = Column(x, y, mv, 0.5, 4, 20), done;
  PetscReal last;
  for (PetscInt p = 0; p < n; p++) y1[p] = y[p];
  ck_assert_int_eq(SPHPack(&(SPHPackSet){n, x, y, mv}, 1.0, 50, Floor, NULL, 0.25, &done, &last), 0);
  ck_assert_int_eq(done, 1); /* nothing to do: stops at once */
  for (PetscInt p = 0; p < n; p++) ck_assert_double_eq_tol(y[p], y1[p], 1e-12);
}
END_TEST

/* Rows laid a half spacing too high (the staircase gap on a slope) spread down to an even spacing. */
START_TEST(gap_closes)
{
  PetscReal      x[400], y[400];
  PetscBool      mv[400];
  const PetscInt W = 20, nm = 4;
  PetscInt       n = Column(x, y, mv, 1.0, nm, W), done;
  PetscReal      last;
  ck_assert_int_eq(SPHPack(&(SPHPackSet){n, x, y, mv}, 1.0, 2000, Floor, NULL, 0.25, &done, &last), 0);
  ck_assert(last < 1e-4);
  /* the middle column (periodic along x in effect: its neighbours moved alike) */
  {
    const PetscInt  base = (W / 2) * (n / W) + 2; /* first movable point of that column */
    const PetscReal even = (5.0 - (-0.5)) / 5;    /* boundary row to the first fixed row above (y = 5), five gaps */
    for (PetscInt k = 0; k < nm; k++) ck_assert_double_eq_tol(y[base + k], -0.5 + (k + 1) * even, 0.03);
  }
}
END_TEST

/* A point laid nearly on the wall moves away from it, though it starts closer than the clearance allowed. */
START_TEST(too_close_moves_away)
{
  PetscReal      x[400], y[400];
  PetscBool      mv[400];
  const PetscInt W = 20;
  PetscInt       n = Column(x, y, mv, 0.5, 4, W), done, base = (W / 2) * (n / W) + 2;
  PetscReal      last;
  y[base] = 0.05;
  ck_assert_int_eq(SPHPack(&(SPHPackSet){n, x, y, mv}, 1.0, 2000, Floor, NULL, 0.25, &done, &last), 0);
  ck_assert(y[base] > 0.3);
  for (PetscInt k = 1; k < 4; k++) ck_assert(y[base + k] - y[base + k - 1] > 0.8);
}
END_TEST

int main(int argc, char **argv)
{
  Suite *s  = suite_create("packing");
  TCase *tc = tcase_create("core");

  tcase_add_test(tc, lattice_stays);
  tcase_add_test(tc, gap_closes);
  tcase_add_test(tc, too_close_moves_away);
  suite_add_tcase(s, tc);
  return CheckRunWithPetsc(&argc, &argv, s);
}
