#include "sph_params.h"
#include "sph_eos.h"

PetscErrorCode SPHParamsFromOptions(MPI_Comm comm, SPHParams *par)
{
  PetscFunctionBeginUser;
  par->dx              = 0.0;
  par->hcoef           = 1.3;
  par->skin            = 0.2;
  par->rho0            = 1000.0;
  par->gamma           = 7.0;
  par->bcoef           = 200.0;
  par->g               = 9.81;
  par->alpha           = 0.1;
  par->beta            = 0.0;
  par->visc_boundary   = 1.0;
  par->delta           = 0.0;
  par->delta_hydrostatic = PETSC_TRUE;
  par->wall_rows       = 2;
  par->boundary_clamp  = PETSC_FALSE;
  par->kgc             = PETSC_FALSE;
  par->cfl             = 0.3;
  par->tfinal          = 1.0;
  par->max_steps       = -1;
  par->output_interval = 0.0;
  par->diag_interval   = -1.0;
  par->quiet           = PETSC_FALSE;
  PetscCall(PetscStrcpy(par->output_dir, "output"));
  PetscOptionsBegin(comm, NULL, "SPH scheme (Dalrymple & Knio 2001 / Monaghan 1994)", "sphwave");
  PetscCall(PetscOptionsReal("-sph_dx", "Particle spacing (m); required by every scene", "", par->dx, &par->dx, NULL));
  PetscCall(PetscOptionsReal("-sph_hcoef", "Smoothing length h = hcoef * dx (1)", "", par->hcoef, &par->hcoef, NULL));
  PetscCall(PetscOptionsReal("-sph_skin", "Cell skin as a fraction of 2h: migration only after a particle moved skin*h (1)", "", par->skin, &par->skin, NULL));
  PetscCall(PetscOptionsReal("-sph_rho0", "Reference density rho0 (kg/m^3)", "", par->rho0, &par->rho0, NULL));
  PetscCall(PetscOptionsReal("-sph_gamma", "Tait exponent gamma (1)", "", par->gamma, &par->gamma, NULL));
  PetscCall(PetscOptionsReal("-sph_bcoef", "Tait coefficient: B = bcoef rho0 g H / gamma (1)", "", par->bcoef, &par->bcoef, NULL));
  PetscCall(PetscOptionsReal("-sph_g", "Gravity (m/s^2)", "", par->g, &par->g, NULL));
  PetscCall(PetscOptionsReal("-sph_alpha", "Artificial viscosity alpha (1); alpha = beta = 0 skips the term", "", par->alpha, &par->alpha, NULL));
  PetscCall(PetscOptionsReal("-sph_beta", "Artificial viscosity beta (1)", "", par->beta, &par->beta, NULL));
  PetscCall(PetscOptionsReal("-sph_visc_boundary", "Factor in [0, 1] on the artificial viscosity between fluid and boundary particles (DualSPHysics' ViscoBoundFactor): 1 is the seed's scheme, 0 free-slip walls (no wall boundary layer)", "", par->visc_boundary, &par->visc_boundary, NULL));
  PetscCall(PetscOptionsReal("-sph_delta", "Density diffusion delta of Molteni & Colagrossi (1), usual 0.1; 0 is off (the seed's scheme)", "", par->delta, &par->delta, NULL));
  PetscCall(PetscOptionsBool("-sph_delta_hydrostatic", "Subtract the hydrostatic density difference from the diffusion (Fourtakas et al. 2019)", "", par->delta_hydrostatic, &par->delta_hydrostatic, NULL));
  PetscCall(PetscOptionsBool("-sph_kgc", "Kernel gradient correction of the pressure gradient (Bonet & Lok 1999), against the dissipation of periodic waves; off is the seed's scheme", "", par->kgc, &par->kgc, NULL));
  PetscCall(PetscOptionsInt("-sph_wall_rows", "Rows of fixed boundary particles on every wall (1)", "", par->wall_rows, &par->wall_rows, NULL));
  PetscCall(PetscOptionsBool("-sph_boundary_clamp", "Keep boundary-particle density at or above rho0, so walls never pull fluid in by tension (DualSPHysics' rule; off is the seed's scheme)", "", par->boundary_clamp, &par->boundary_clamp, NULL));
  PetscCall(PetscOptionsReal("-sph_cfl", "Time-step factor on Monaghan's force and acoustic criteria (1)", "", par->cfl, &par->cfl, NULL));
  PetscCall(PetscOptionsReal("-sph_tfinal", "End time (s)", "", par->tfinal, &par->tfinal, NULL));
  PetscCall(PetscOptionsInt("-sph_max_steps", "Stop after this many steps; -1 for no limit (1)", "", par->max_steps, &par->max_steps, NULL));
  PetscCall(PetscOptionsString("-output_dir", "Output directory, created if missing", "", par->output_dir, par->output_dir, sizeof(par->output_dir), NULL));
  PetscCall(PetscOptionsReal("-output_interval", "Simulated time between snapshots (s); 0 writes none", "", par->output_interval, &par->output_interval, NULL));
  PetscCall(PetscOptionsReal("-output_diag_interval", "Simulated time between diagnostics.csv rows (s); default: the snapshot interval, or tfinal/100", "", par->diag_interval, &par->diag_interval, NULL));
  PetscCall(PetscOptionsBool("-quiet", "Silence the progress line", "", par->quiet, &par->quiet, NULL));
  PetscOptionsEnd();
  {
    PetscBool help = PETSC_FALSE;
    PetscCall(PetscOptionsHasHelp(NULL, &help));
    if (help && par->dx <= 0) par->dx = 0.01; /* -help lists every option: let the scene options be read too */
  }
  PetscCheck(par->dx > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-sph_dx %g must be > 0 (particle spacing in m)", (double)par->dx);
  PetscCheck(par->hcoef >= 0.8 && par->hcoef <= 3.0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-sph_hcoef %g must be in [0.8, 3] (the seed: 1.2-1.3)", (double)par->hcoef);
  PetscCheck(par->skin >= 0.0 && par->skin <= 2.0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-sph_skin %g must be in [0, 2]", (double)par->skin);
  PetscCheck(par->rho0 > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-sph_rho0 %g must be > 0 kg/m^3", (double)par->rho0);
  PetscCheck(par->gamma >= 1.0 && par->gamma <= 10.0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-sph_gamma %g must be in [1, 10]", (double)par->gamma);
  PetscCheck(par->bcoef > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-sph_bcoef %g must be > 0", (double)par->bcoef);
  PetscCheck(par->g >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-sph_g %g must be >= 0 m/s^2", (double)par->g);
  PetscCheck(par->alpha >= 0 && par->beta >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-sph_alpha %g and -sph_beta %g must be >= 0", (double)par->alpha, (double)par->beta);
  PetscCheck(par->visc_boundary >= 0 && par->visc_boundary <= 1.0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-sph_visc_boundary %g must be in [0, 1]", (double)par->visc_boundary);
  PetscCheck(par->delta >= 0 && par->delta <= 1.0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-sph_delta %g must be in [0, 1] (usual 0.1)", (double)par->delta);
  PetscCheck(par->wall_rows >= 1 && par->wall_rows <= 8, comm, PETSC_ERR_ARG_OUTOFRANGE, "-sph_wall_rows %" PetscInt_FMT " must be in [1, 8]", par->wall_rows);
  PetscCheck(par->cfl > 0 && par->cfl <= 1.0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-sph_cfl %g must be in (0, 1]", (double)par->cfl);
  PetscCheck(par->tfinal >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-sph_tfinal %g must be >= 0 s", (double)par->tfinal);
  PetscCheck(par->output_interval >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-output_interval %g must be >= 0 s", (double)par->output_interval);
  par->h = par->hcoef * par->dx;
  if (par->diag_interval <= 0) par->diag_interval = par->output_interval > 0 ? par->output_interval : (par->tfinal > 0 ? par->tfinal / 100.0 : 1.0);
  PetscFunctionReturn(0);
}

PetscErrorCode SPHParamsSetDepth(SPHParams *par, PetscReal H)
{
  PetscFunctionBeginUser;
  PetscCheck(H > 0, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "Representative depth H = %g must be > 0 m", (double)H);
  par->B  = sph_eos_tait_b(par->bcoef, par->rho0, par->g > 0 ? par->g : 9.81, H, par->gamma);
  par->c0 = sph_eos_sound_speed(par->rho0, par->rho0, par->B, par->gamma);
  PetscFunctionReturn(0);
}
