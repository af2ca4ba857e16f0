/* Unit tests of a moving tank's body force (sph_frame.h) and of prescribed motions (sph_series.h). */
#include <check.h>
#include <math.h>
#include <stdlib.h>
#include "sph_frame.h"
#include "sph_series.h"

/* A tank that surges with X(t) and rolls with theta(t) about a pivot that sits at piv in tank coordinates and at
   piv + (X, 0) in the laboratory. */
static const double G = 9.81, PIV[2] = {0.8, 0.1};
static double       Xs(double t) { return 0.05 * sin(2.1 * t) + 0.01 * t * t; }
static double       Th(double t) { return 0.3 * sin(1.7 * t + 0.4); }

/* Laboratory position at time t of the point with tank coordinates r0 + u t. */
static void Lab(double t, const double r0[2], const double u[2], double p[2])
{
  const double th = Th(t), c = cos(th), s = sin(th);
  const double rx = r0[0] + u[0] * t - PIV[0], ry = r0[1] + u[1] * t - PIV[1];
  p[0] = PIV[0] + Xs(t) + c * rx - s * ry;
  p[1] = PIV[1] + s * rx + c * ry;
}

static void State(double t, SPHFrameState *st)
{
  const double e = 1e-4;
  st->theta      = Th(t);
  st->omega      = (Th(t + e) - Th(t - e)) / (2 * e);
  st->alpha      = (Th(t + e) - 2 * Th(t) + Th(t - e)) / (e * e);
  st->accel[0]   = (Xs(t + e) - 2 * Xs(t) + Xs(t - e)) / (e * e);
  st->accel[1]   = 0;
  st->pivot[0]   = PIV[0];
  st->pivot[1]   = PIV[1];
  st->g          = G;
}

/* A point that moves at constant velocity u in the tank has no relative acceleration, so the force that is not
   gravity, F = a_lab - g_lab, must balance the frame's body force: R^T (g_lab - a_lab) = f. The laboratory
   acceleration comes from finite differences of the path, so every term (rotated gravity, surge, Euler,
   centrifugal, Coriolis) is checked against kinematics, not against the formula's own algebra. */
START_TEST(frame_force_is_the_kinematics_of_the_tank)
{
  const double r0[2][2] = {{0.2, 0.5}, {1.5, -0.3}}, u[3][2] = {{0, 0}, {0.7, -0.4}, {-1.1, 2.0}};
  for (int i = 0; i < 2; i++)
    for (int j = 0; j < 3; j++)
      for (double t = 0.1; t < 3; t += 0.7) {
        const double  e = 1e-3;
        double        pm[2], p0[2], pp[2], alab[2], x[2], f[2], fi[2], want[2];
        SPHFrameState st;
        Lab(t - e, r0[i], u[j], pm);
        Lab(t, r0[i], u[j], p0);
        Lab(t + e, r0[i], u[j], pp);
        for (int d = 0; d < 2; d++) alab[d] = (pp[d] - 2 * p0[d] + pm[d]) / (e * e);
        State(t, &st);
        x[0] = r0[i][0] + u[j][0] * t;
        x[1] = r0[i][1] + u[j][1] * t;
        sph_frame_uniform(&st, f);
        sph_frame_inertial(&st, x, u[j], fi);
        {
          const double c = cos(st.theta), s = sin(st.theta), gx = -alab[0], gy = -G - alab[1];
          want[0] = c * gx + s * gy;
          want[1] = -s * gx + c * gy;
        }
        ck_assert_double_eq_tol(f[0] + fi[0], want[0], 2e-4 * G);
        ck_assert_double_eq_tol(f[1] + fi[1], want[1], 2e-4 * G);
      }
}
END_TEST

/* At rest the frame gives plain gravity and no inertial term, bit for bit. */
START_TEST(frame_at_rest_is_gravity)
{
  SPHFrameState st = {0, 0, 0, {0, 0}, {0.5, 0}, G};
  double        f[2], a[2], x[2] = {0.3, 0.2}, v[2] = {1, -2};
  sph_frame_uniform(&st, f);
  sph_frame_inertial(&st, x, v, a);
  ck_assert(f[0] == 0 && f[1] == -G && a[0] == 0 && a[1] == 0);
}
END_TEST

/* The spline through samples of a sine gives its value, rate and acceleration (what a surge from a file needs),
   with the error of a cubic spline, O(dt^4) in the value and O(dt^2) in the second derivative; it holds the ends. */
START_TEST(series_reproduces_a_sine_and_its_derivatives)
{
  const int n = 401;
  double    t[401], y[401], w = 2 * M_PI / 1.3;
  SPHSeries s;
  double    v, dv, d2v, emax[3] = {0, 0, 0};
  for (int k = 0; k < n; k++) {
    t[k] = 0.01 * k;
    y[k] = 0.032 * sin(w * t[k]) * sin(w * t[k]); /* starts and ends at rest in value and slope */
  }
  ck_assert_int_eq(sph_series_create(n, t, y, &s), 0);
  for (double tt = 0.5; tt < 3.5; tt += 0.0037) {
    sph_series_eval(&s, tt, &v, &dv, &d2v);
    const double ex = 0.032 * sin(w * tt) * sin(w * tt), edv = 0.032 * w * sin(2 * w * tt),
                 ed2 = 0.032 * 2 * w * w * cos(2 * w * tt);
    emax[0]          = fmax(emax[0], fabs(v - ex));
    emax[1]          = fmax(emax[1], fabs(dv - edv));
    emax[2]          = fmax(emax[2], fabs(d2v - ed2));
  }
  ck_assert_double_le(emax[0], 1e-7);
  ck_assert_double_le(emax[1], 1e-4);
  ck_assert_double_le(emax[2], 0.01 * 0.032 * 2 * w * w);
  sph_series_eval(&s, -1, &v, &dv, &d2v);
  ck_assert(v == y[0] && dv == 0 && d2v == 0);
  sph_series_eval(&s, 10, &v, &dv, &d2v);
  ck_assert(v == y[n - 1] && dv == 0 && d2v == 0);
  /* through the samples themselves */
  sph_series_eval(&s, t[17], &v, NULL, NULL);
  ck_assert_double_eq_tol(v, y[17], 1e-15);
  sph_series_destroy(&s);
  {
    const double tb[3] = {0, 1, 1}, yb[3] = {0, 1, 2};
    ck_assert_int_eq(sph_series_create(3, tb, yb, &s), -1); /* times must increase */
    ck_assert_int_eq(sph_series_create(1, tb, yb, &s), -1);
  }
}
END_TEST

int main(void)
{
  Suite   *s  = suite_create("motion");
  TCase   *tc = tcase_create("core");
  SRunner *sr;
  int      nf;

  tcase_add_test(tc, frame_force_is_the_kinematics_of_the_tank);
  tcase_add_test(tc, frame_at_rest_is_gravity);
  tcase_add_test(tc, series_reproduces_a_sine_and_its_derivatives);
  suite_add_tcase(s, tc);
  sr = srunner_create(s);
  srunner_run_all(sr, CK_NORMAL);
  nf = srunner_ntests_failed(sr);
  srunner_free(sr);
  return nf ? EXIT_FAILURE : EXIT_SUCCESS;
}
