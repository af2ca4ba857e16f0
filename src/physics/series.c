/* Natural cubic spline through a motion's samples (sph_series.h). */
#include <stdlib.h>
#include <string.h>
#include "sph_series.h"

int sph_series_create(int n, const double *t, const double *y, SPHSeries *s)
{
  double *c;

  memset(s, 0, sizeof(*s));
  if (n < 2) return -1;
  for (int k = 1; k < n; k++)
    if (!(t[k] > t[k - 1])) return -1;
  s->t = malloc(3 * (size_t)n * sizeof(double));
  c    = malloc((size_t)n * sizeof(double));
  if (!s->t || !c) {
    free(s->t);
    free(c);
    s->t = NULL;
    return -2;
  }
  s->n = n;
  s->y = s->t + n;
  s->m = s->t + 2 * n;
  memcpy(s->t, t, (size_t)n * sizeof(double));
  memcpy(s->y, y, (size_t)n * sizeof(double));
  /* tridiagonal system for the second derivatives, m_0 = m_{n-1} = 0 (natural ends), by the Thomas algorithm */
  s->m[0] = c[0] = 0;
  for (int k = 1; k < n - 1; k++) {
    const double h0 = t[k] - t[k - 1], h1 = t[k + 1] - t[k];
    const double rhs = 6.0 * ((y[k + 1] - y[k]) / h1 - (y[k] - y[k - 1]) / h0);
    const double piv = 2.0 * (h0 + h1) - h0 * c[k - 1];
    c[k]             = h1 / piv;
    s->m[k]          = (rhs - h0 * s->m[k - 1]) / piv;
  }
  s->m[n - 1] = 0;
  for (int k = n - 2; k > 0; k--) s->m[k] -= c[k] * s->m[k + 1];
  free(c);
  return 0;
}

void sph_series_destroy(SPHSeries *s)
{
  free(s->t);
  memset(s, 0, sizeof(*s));
}

void sph_series_eval(const SPHSeries *s, double t, double *y, double *dy, double *d2y)
{
  double v = 0, d = 0, d2 = 0;
  int    lo = 0, hi = s->n - 1;

  if (t <= s->t[0])
    v = s->y[0];
  else if (t >= s->t[hi])
    v = s->y[hi];
  else {
    while (hi - lo > 1) { /* bisection: the interval [t_lo, t_hi] holding t */
      const int mid = (lo + hi) / 2;
      if (s->t[mid] <= t)
        lo = mid;
      else
        hi = mid;
    }
    const double h = s->t[hi] - s->t[lo], a = (s->t[hi] - t) / h, b = (t - s->t[lo]) / h;
    const double ma = s->m[lo], mb = s->m[hi];
    v  = a * s->y[lo] + b * s->y[hi] + ((a * a * a - a) * ma + (b * b * b - b) * mb) * h * h / 6.0;
    d  = (s->y[hi] - s->y[lo]) / h + ((1.0 - 3.0 * a * a) * ma + (3.0 * b * b - 1.0) * mb) * h / 6.0;
    d2 = a * ma + b * mb;
  }
  if (y) *y = v;
  if (dy) *dy = d;
  if (d2y) *d2y = d2;
}
