/* The wavemaker at the left end of the flume: a piston or a flap moving with a prescribed stroke, periodic with a
   ramp (the stroke given directly or as the wave height wanted, through Biesel's transfer function) or Goring's
   solitary-wave stroke. */
#include "sph_flume.h"
#include "sph_waves.h"

PetscErrorCode WavemakerFromOptions(MPI_Comm comm, PetscReal depth, PetscReal g, Wavemaker *wm)
{
  const char *types[]   = {"none", "piston", "flap", "WavemakerType", "WAVEMAKER_", NULL};
  const char *strokes[] = {"periodic", "solitary", "StrokeType", "STROKE_", NULL};
  PetscBool   set_s = PETSC_FALSE, set_h = PETSC_FALSE;
  PetscReal   hd = 0.2;

  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(wm, sizeof(*wm)));
  wm->type        = WAVEMAKER_NONE;
  wm->stroke_type = STROKE_PERIODIC;
  wm->depth       = depth;
  wm->g           = g;
  wm->period      = 1.0;
  wm->ramp        = -1.0;
  PetscOptionsBegin(comm, NULL, "Wavemaker (left end of the flume)", "sphwave");
  PetscCall(PetscOptionsEnum("-wavemaker", "Left boundary: none (a fixed wall), piston or flap", "", types,
                             (PetscEnum)wm->type, (PetscEnum *)&wm->type, NULL));
  PetscCall(PetscOptionsEnum("-wavemaker_stroke_type",
                             "Stroke: periodic (sinusoid with a ramp) or solitary (Goring 1978)", "", strokes,
                             (PetscEnum)wm->stroke_type, (PetscEnum *)&wm->stroke_type, NULL));
  PetscCall(PetscOptionsReal("-wavemaker_period", "Periodic stroke: period (s)", "", wm->period, &wm->period, NULL));
  PetscCall(PetscOptionsReal("-wavemaker_stroke", "Periodic stroke: full stroke S at the mean water level (m)", "",
                             wm->stroke, &wm->stroke, &set_s));
  PetscCall(PetscOptionsReal("-wavemaker_height",
                             "Periodic stroke: wave height wanted (m); sets the stroke by Biesel's transfer function",
                             "", wm->height, &wm->height, &set_h));
  PetscCall(PetscOptionsReal("-wavemaker_ramp", "Periodic stroke: half-cosine ramp-up time (s); default two periods",
                             "", wm->ramp, &wm->ramp, NULL));
  PetscCall(PetscOptionsReal("-wavemaker_hd", "Solitary stroke: wave height over depth H/d (1)", "", hd, &hd, NULL));
  PetscCall(PetscOptionsReal("-wavemaker_hinge",
                             "Flap: hinge height above the bed (m); 0 hinges at the bed, < 0 below it", "", wm->hinge,
                             &wm->hinge, NULL));
  PetscCall(PetscOptionsReal("-wavemaker_start", "Time the paddle starts moving (s)", "", wm->start, &wm->start, NULL));
  PetscOptionsEnd();
  if (wm->type == WAVEMAKER_NONE) PetscFunctionReturn(0);
  PetscCheck(wm->start >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-wavemaker_start %g must be >= 0 s", (double)wm->start);
  PetscCheck(wm->type != WAVEMAKER_FLAP || wm->hinge < depth, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-wavemaker_hinge %g must be below the still-water level (-tank_depth %g m)", (double)wm->hinge,
             (double)depth);
  if (wm->stroke_type == STROKE_SOLITARY) {
    PetscCheck(wm->type == WAVEMAKER_PISTON, comm, PETSC_ERR_ARG_OUTOFRANGE,
               "-wavemaker_stroke_type solitary needs -wavemaker piston (Goring's method is for a piston)");
    PetscCheck(hd > 0 && hd <= 0.78, comm, PETSC_ERR_ARG_OUTOFRANGE,
               "-wavemaker_hd %g must be in (0, 0.78] (above it no solitary wave exists)", (double)hd);
    wm->height = hd * depth;
    wm->stroke = sph_goring_stroke(wm->height, depth);
    wm->back   = 0.0;
    PetscFunctionReturn(0);
  }
  PetscCheck(wm->period > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-wavemaker_period %g must be > 0 s", (double)wm->period);
  PetscCheck(set_s != set_h, comm, PETSC_ERR_ARG_WRONG,
             "Give exactly one of -wavemaker_stroke (m) and -wavemaker_height (m) for a periodic wavemaker");
  wm->kd = sph_dispersion_k(2.0 * PETSC_PI / wm->period, depth, g) * depth;
  {
    const PetscReal hs =
        wm->type == WAVEMAKER_PISTON ? sph_biesel_piston(wm->kd) : sph_biesel_flap(wm->kd, wm->hinge / depth);
    if (set_h) {
      PetscCheck(wm->height > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-wavemaker_height %g must be > 0 m",
                 (double)wm->height);
      wm->stroke = wm->height / hs;
    } else {
      PetscCheck(wm->stroke > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-wavemaker_stroke %g must be > 0 m",
                 (double)wm->stroke);
      wm->height = wm->stroke * hs;
    }
  }
  PetscCheck(wm->stroke < depth, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "The stroke %g m is not smaller than the depth %g m: lower -wavemaker_height or -wavemaker_stroke",
             (double)wm->stroke, (double)depth);
  if (wm->ramp < 0) wm->ramp = 2.0 * wm->period;
  wm->back = 0.5 * wm->stroke;
  PetscFunctionReturn(0);
}

void WavemakerStroke(const Wavemaker *wm, PetscReal t, PetscReal *X, PetscReal *V)
{
  const PetscReal s = t - wm->start;
  if (wm->type == WAVEMAKER_NONE || s <= 0) {
    *X = 0;
    *V = 0;
    return;
  }
  if (wm->stroke_type == STROKE_SOLITARY)
    sph_stroke_goring(wm->height, wm->depth, wm->g, s, X, V);
  else
    sph_stroke_periodic(wm->stroke, wm->period, wm->ramp, s, X, V);
}

/* The stroke's acceleration at the mean water level. */
static PetscReal WavemakerAccel(const Wavemaker *wm, PetscReal t)
{
  const PetscReal s = t - wm->start;
  if (wm->type == WAVEMAKER_NONE || s <= 0) return 0.0;
  if (wm->stroke_type == STROKE_SOLITARY) return sph_stroke_goring_accel(wm->height, wm->depth, wm->g, s);
  return sph_stroke_periodic_accel(wm->stroke, wm->period, wm->ramp, s);
}

void WavemakerMotion(const Wavemaker *wm, PetscReal t, RigidMotion *m)
{
  PetscReal       X, V;
  const PetscReal A = WavemakerAccel(wm, t);

  PetscMemzero(m, sizeof(*m));
  WavemakerStroke(wm, t, &X, &V);
  if (wm->type == WAVEMAKER_PISTON) {
    m->disp[0] = X;
    m->vel[0]  = V;
    m->acc[0]  = A;
  } else if (wm->type == WAVEMAKER_FLAP) {
    /* the face at the mean water level moves by X: clockwise rotation about the hinge on the paddle face x = 0 */
    const PetscReal arm = wm->depth - wm->hinge, q = X / arm, dq = V / arm, d2q = A / arm;
    m->pivot[1] = wm->hinge;
    m->theta    = -PetscAtanReal(q);
    m->omega    = -dq / (1.0 + q * q);
    m->alpha    = -d2q / (1.0 + q * q) + 2.0 * q * dq * dq / ((1.0 + q * q) * (1.0 + q * q));
  }
}

PetscReal WavemakerFace(const Wavemaker *wm, PetscReal t, PetscReal y)
{
  PetscReal X, V;

  WavemakerStroke(wm, t, &X, &V);
  if (wm->type == WAVEMAKER_FLAP) return y > wm->hinge ? (y - wm->hinge) * X / (wm->depth - wm->hinge) : 0.0;
  return X;
}
