/* The no-penetration guard (-sph_wall_guard, beyond the seed): a kinematic correction that keeps every fluid
   particle out of the solids whatever the wall pressure does. A particle that ended a step inside a solid (beyond
   its surface, which lies half a spacing outside the first row of boundary particles) is moved back onto the
   surface along the outward normal, and the part of its velocity relative to the solid that points into it is
   removed (a contact without rebound). The fluid's first row sits half a spacing off the surface, so the guard
   does nothing in still water and in the validated flows; it catches the particles the wall pressure cannot
   hold: a lone splash with no fluid around it (its wall has no pressure to push with), a slow creeper in a thin
   film, a particle thrown at a wall by too large a step. Pure functions of the solids' outlines and motions, so a
   unit test calls them without MPI. */
#ifndef SPHWAVE_GUARD_H
#define SPHWAVE_GUARD_H
#include "sph_scene.h"

/* The solids at one instant: their outlines and the motion of every body that carries one. */
typedef struct {
  PetscInt          n;
  const SceneSolid *solid;
  RigidMotion       m[SPH_MAX_BODIES];
  PetscReal         c[SPH_MAX_BODIES], s[SPH_MAX_BODIES]; /* cos and sin of each body's rotation */
  PetscReal         eps;                                  /* how far outside the surface a particle is put, m */
} SPHGuard;

/* The solids of the scene at time t (the moving bodies' motions), for sph_guard_point; eps = 1e-6 dx
   (src/scenes/scene.c). */
PetscErrorCode SceneGuardAt(Scene *scene, PetscReal t, PetscReal dx, SPHGuard *g);

/* Puts a fluid particle at x with velocity v that is inside a solid back on the surface (eps outside it) and
   removes its velocity into the solid, relative to the solid's own; up to 4 times, for a particle in a corner
   where two solids meet. Returns whether it moved the particle. */
static inline int sph_guard_point(const SPHGuard *g, PetscReal x[2], PetscReal v[2])
{
  int moved = 0;
  for (int it = 0; it < 4; it++) {
    PetscReal dmin = 0, nrm[2] = {0, 0};
    PetscInt  hit = -1;
    for (PetscInt k = 0; k < g->n; k++) {
      const SceneSolid *S  = &g->solid[k];
      PetscReal         xl = x[0], yl = x[1], nl[2], d;
      if (S->body >= 0) { /* into the coordinates it was laid in */
        const RigidMotion *m  = &g->m[S->body];
        const PetscReal    rx = x[0] - m->disp[0] - m->pivot[0], ry = x[1] - m->disp[1] - m->pivot[1];
        xl = m->pivot[0] + g->c[S->body] * rx + g->s[S->body] * ry;
        yl = m->pivot[1] - g->s[S->body] * rx + g->c[S->body] * ry;
      }
      if (xl <= S->box[0] || xl >= S->box[1] || yl <= S->box[2] || yl >= S->box[3]) continue;
      d = sph_polygon_nearest(&S->poly, xl, yl, nl);
      if (d < dmin) {
        dmin = d;
        hit  = k;
        if (S->body >= 0) {
          nrm[0] = g->c[S->body] * nl[0] - g->s[S->body] * nl[1];
          nrm[1] = g->s[S->body] * nl[0] + g->c[S->body] * nl[1];
        } else {
          nrm[0] = nl[0];
          nrm[1] = nl[1];
        }
      }
    }
    if (hit < 0) break;
    x[0] += (g->eps - dmin) * nrm[0];
    x[1] += (g->eps - dmin) * nrm[1];
    {
      PetscReal vw[2] = {0, 0}, vn;
      if (g->solid[hit].body >= 0) {
        const RigidMotion *m  = &g->m[g->solid[hit].body];
        const PetscReal    rx = x[0] - m->disp[0] - m->pivot[0], ry = x[1] - m->disp[1] - m->pivot[1];
        vw[0] = m->vel[0] - m->omega * ry;
        vw[1] = m->vel[1] + m->omega * rx;
      }
      vn = (v[0] - vw[0]) * nrm[0] + (v[1] - vw[1]) * nrm[1];
      if (vn < 0) {
        v[0] -= vn * nrm[0];
        v[1] -= vn * nrm[1];
      }
    }
    moved = 1;
  }
  return moved;
}
#endif
