/* The body force of a moving tank's frame (the seed computes sloshing in the tank's frame: the tank stays fixed and
   the body force changes in time). The frame's origin, the pivot, moves with the laboratory acceleration A of
   the tank's surge, and the frame turns counter-clockwise by theta(t) about it. A particle at x with velocity v
   relative to the tank feels, per unit mass,
     f = R(theta)^T (g - A)                   uniform over the tank: the rotated gravity and the surge
       - theta'' k x r                        Euler,        r = x - pivot
       - theta'^2 k x (k x r) = theta'^2 r    centrifugal
       - 2 theta' k x v                       Coriolis
   (k the unit normal out of the plane). Pure functions, no MPI. */
#ifndef SPHWAVE_FRAME_H
#define SPHWAVE_FRAME_H
#include <math.h>

typedef struct {
  double theta, omega, alpha; /* roll angle (rad, counter-clockwise), its rate (1/s) and acceleration (1/s^2) */
  double accel[2];            /* laboratory acceleration of the pivot (m/s^2): the surge X'' along x */
  double pivot[2];            /* in tank coordinates (m) */
  double g;                   /* gravity along the laboratory's -y (m/s^2) */
} SPHFrameState;

/* The uniform part, R^T (g - A): the same for every particle (walls included). */
static inline void sph_frame_uniform(const SPHFrameState *s, double f[2])
{
  const double c = cos(s->theta), sn = sin(s->theta);
  const double lx = -s->accel[0], ly = -s->g - s->accel[1];
  f[0] = c * lx + sn * ly;
  f[1] = -sn * lx + c * ly;
}

/* The Euler, centrifugal and Coriolis terms at x with relative velocity v. */
static inline void sph_frame_inertial(const SPHFrameState *s, const double x[2], const double v[2], double a[2])
{
  const double rx = x[0] - s->pivot[0], ry = x[1] - s->pivot[1], w = s->omega;
  a[0] = s->alpha * ry + w * w * rx + 2.0 * w * v[1];
  a[1] = -s->alpha * rx + w * w * ry - 2.0 * w * v[0];
}
#endif
