/* Unit tests of the walls' geometry and kinematics: the nearest point of a polygon, the no-penetration guard on
   fixed, translating and turning solids, and a rigid body's acceleration. */
#include <check.h>
#include <math.h>
#include "sph_guard.h"
#include "check_petsc_main.h"

/* Distance and outward normal to a square from outside, inside and on an edge, either orientation. */
START_TEST(polygon_nearest)
{
  SPHPolygon P, Q;
  double     n[2], d;
  sph_polygon_rect(0, 0, 1, 1, &P);
  Q = P; /* clockwise */
  for (int k = 0; k < 4; k++) {
    Q.x[k] = P.x[3 - k];
    Q.y[k] = P.y[3 - k];
  }
  for (int o = 0; o < 2; o++) {
    const SPHPolygon *S = o ? &Q : &P;
    d                   = sph_polygon_nearest(S, 0.5, 1.2, n);
    ck_assert_msg(fabs(d - 0.2) < 1e-14 && fabs(n[0]) < 1e-14 && fabs(n[1] - 1) < 1e-14, "above: d %g n (%g, %g)", d,
                  n[0], n[1]);
    d = sph_polygon_nearest(S, 0.9, 0.5, n);
    ck_assert_msg(fabs(d + 0.1) < 1e-14 && fabs(n[0] - 1) < 1e-14 && fabs(n[1]) < 1e-14,
                  "inside near the right edge: d %g n (%g, %g)", d, n[0], n[1]);
    d = sph_polygon_nearest(S, 1.3, 1.4, n);
    ck_assert_msg(fabs(d - 0.5) < 1e-14 && fabs(n[0] - 0.6) < 1e-14 && fabs(n[1] - 0.8) < 1e-14,
                  "off the corner: d %g n (%g, %g)", d, n[0], n[1]);
    d = sph_polygon_nearest(S, 0.0, 0.5, n);
    ck_assert_msg(fabs(d) < 1e-14 && fabs(n[0] + 1) < 1e-14 && fabs(n[1]) < 1e-14, "on the left edge: d %g n (%g, %g)",
                  d, n[0], n[1]);
    ck_assert(fabs(sph_polygon_nearest(S, 0.3, 0.45, n) - sph_polygon_signed_distance(S, 0.3, 0.45)) < 1e-15);
  }
}
END_TEST

static SceneSolid Solid(double x0, double y0, double x1, double y1, PetscInt body)
{
  SceneSolid S;
  sph_polygon_rect(x0, y0, x1, y1, &S.poly);
  sph_polygon_box(&S.poly, S.box);
  S.body = body;
  return S;
}

/* A fixed bed and wall: a particle that went into the bed comes back onto its surface, keeping its speed along it
   and losing its speed into it; one in the corner ends outside both; one outside, or moving away, is left alone. */
START_TEST(guard_fixed)
{
  SceneSolid S[2] = {Solid(-0.02, -0.02, 1.0, 0.0, SPH_NO_BODY), Solid(-0.02, 0.0, 0.0, 0.5, SPH_NO_BODY)};
  SPHGuard   g;
  S[1].poly.wet[SPH_RECT_BOTTOM] = 0; /* the wall stands on the bed */
  PetscReal x[2] = {0.5, -0.003}, v[2] = {0.1, -0.5};
  memset(&g, 0, sizeof(g));
  g.n     = 2;
  g.solid = S;
  g.eps   = 1e-8;
  ck_assert(sph_guard_point(&g, x, v));
  ck_assert_msg(fabs(x[0] - 0.5) < 1e-15 && fabs(x[1] - 1e-8) < 1e-15 && v[0] == 0.1 && fabs(v[1]) < 1e-15,
                "bed: x (%g, %g) v (%g, %g)", x[0], x[1], v[0], v[1]);
  x[0] = -0.002;
  x[1] = -0.001;
  v[0] = -1;
  v[1] = -1;
  ck_assert(sph_guard_point(&g, x, v));
  ck_assert_msg(x[0] >= 0 && x[1] >= 0 && x[0] < 1e-6 && x[1] < 1e-6 && fabs(v[0]) < 1e-12 && fabs(v[1]) < 1e-12,
                "corner: x (%g, %g) v (%g, %g)", x[0], x[1], v[0], v[1]);
  x[0] = 0.3;
  x[1] = 0.004;
  v[0] = 0;
  v[1] = -2;
  ck_assert(!sph_guard_point(&g, x, v) && x[1] == 0.004 && v[1] == -2);
  x[0] = 0.3;
  x[1] = -0.001;
  v[0] = 0;
  v[1] = 0.3; /* inside but already leaving: placed out, speed kept */
  ck_assert(sph_guard_point(&g, x, v) && x[1] > 0 && v[1] == 0.3);
}
END_TEST

/* A piston that has moved 0.05 m at 0.2 m/s: a particle at rest that it overtook is put on its face and takes its
   speed; a flap turned 0.1 rad clockwise about its hinge: the particle comes out along the turned face's normal. */
START_TEST(guard_moving)
{
  const SceneSolid S[1] = {Solid(-0.02, -0.02, 0.0, 0.3, 0)};
  SPHGuard         g;
  PetscReal        x[2] = {0.045, 0.1}, v[2] = {0, 0.01};
  memset(&g, 0, sizeof(g));
  g.n            = 1;
  g.solid        = S;
  g.eps          = 0;
  g.m[0].disp[0] = 0.05;
  g.m[0].vel[0]  = 0.2;
  g.c[0]         = 1;
  g.s[0]         = 0;
  ck_assert(sph_guard_point(&g, x, v));
  ck_assert_msg(fabs(x[0] - 0.05) < 1e-12 && fabs(x[1] - 0.1) < 1e-12 && fabs(v[0] - 0.2) < 1e-12 &&
                    fabs(v[1] - 0.01) < 1e-12,
                "piston: x (%g, %g) v (%g, %g)", x[0], x[1], v[0], v[1]);
  memset(&g.m[0], 0, sizeof(g.m[0]));
  g.m[0].theta = -0.1;
  g.m[0].omega = -0.5;
  g.c[0]       = cos(-0.1);
  g.s[0]       = sin(-0.1);
  { /* a point just inside the turned face at height 0.2 above the hinge (0, 0) */
    const double fx = 0.2 * sin(0.1), fy = 0.2 * cos(0.1), nx = cos(0.1), ny = -sin(0.1);
    x[0] = fx - 0.001 * nx;
    x[1] = fy - 0.001 * ny;
    v[0] = 0;
    v[1] = 0;
    ck_assert(sph_guard_point(&g, x, v));
    ck_assert_msg(fabs(x[0] - fx) < 1e-12 && fabs(x[1] - fy) < 1e-12, "flap: x (%g, %g), face at (%g, %g)", x[0], x[1],
                  fx, fy);
    /* the face moves at omega x r = -0.5 k x (fx, fy): its normal part is what the particle takes */
    const double vwx = 0.5 * fy, vwy = -0.5 * fx, vn = vwx * nx + vwy * ny;
    ck_assert_msg(fabs(v[0] - vn * nx) < 1e-12 && fabs(v[1] - vn * ny) < 1e-12, "flap: v (%g, %g), want (%g, %g)", v[0],
                  v[1], vn * nx, vn * ny);
  }
}
END_TEST

/* The acceleration of a body's point is the rate of RigidMotionApply's velocity, for a motion that turns and
   translates with both accelerating. */
static void MotionAt(double t, RigidMotion *m)
{
  memset(m, 0, sizeof(*m));
  m->pivot[0] = 0.3;
  m->pivot[1] = -0.1;
  m->theta    = 0.4 * sin(2 * t);
  m->omega    = 0.8 * cos(2 * t);
  m->alpha    = -1.6 * sin(2 * t);
  m->disp[0]  = 0.1 * t * t;
  m->disp[1]  = 0.05 * sin(t);
  m->vel[0]   = 0.2 * t;
  m->vel[1]   = 0.05 * cos(t);
  m->acc[0]   = 0.2;
  m->acc[1]   = -0.05 * sin(t);
}

START_TEST(rigid_acceleration)
{
  const PetscReal xb[2] = {0.7, 0.4};
  const double    e     = 1e-6;
  for (double t = 0.1; t < 3; t += 0.37) {
    RigidMotion m, mp, mm;
    PetscReal   x[2], v[2], vp[2], vm[2], a[2];
    MotionAt(t, &m);
    MotionAt(t + e, &mp);
    MotionAt(t - e, &mm);
    RigidMotionApply(&m, xb, x, v);
    RigidMotionApply(&mp, xb, x, vp);
    RigidMotionApply(&mm, xb, x, vm);
    RigidMotionApply(&m, xb, x, v);
    RigidMotionAcceleration(&m, x, a);
    for (int k = 0; k < 2; k++)
      ck_assert_msg(fabs((vp[k] - vm[k]) / (2 * e) - a[k]) < 1e-7, "t = %g: a[%d] %.10g vs FD %.10g", t, k, a[k],
                    (vp[k] - vm[k]) / (2 * e));
  }
}
END_TEST

int main(int argc, char **argv)
{
  Suite *s  = suite_create("guard");
  TCase *tc = tcase_create("core");
  tcase_add_test(tc, polygon_nearest);
  tcase_add_test(tc, guard_fixed);
  tcase_add_test(tc, guard_moving);
  tcase_add_test(tc, rigid_acceleration);
  suite_add_tcase(s, tc);
  return CheckRunWithPetsc(&argc, &argv, s);
}
