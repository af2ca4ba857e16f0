/* A prescribed motion given as samples (t_k, y_k): a natural cubic spline through them, so the value, its rate and
   its second derivative (the acceleration a moving frame needs) are continuous. Before the first sample and after
   the last the value is held and both derivatives are zero. Pure functions, no MPI. */
#ifndef SPHWAVE_SERIES_H
#define SPHWAVE_SERIES_H

typedef struct {
  int     n;
  double *t, *y, *m; /* samples (t increasing) and the spline's second derivatives at them */
} SPHSeries;

/* Copies n >= 2 samples (t strictly increasing) and solves for the second derivatives; returns 0, or -1 if t is not
   strictly increasing or n < 2, or -2 if memory runs out. */
int  sph_series_create(int n, const double *t, const double *y, SPHSeries *s);
void sph_series_destroy(SPHSeries *s);
/* Value, first and second derivative at time t (any of the pointers may be NULL). */
void sph_series_eval(const SPHSeries *s, double t, double *y, double *dy, double *d2y);
#endif
