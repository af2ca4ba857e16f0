/* -dry_run: the plan of a run, measured on the scene as laid, without running it or writing anything. */
#include <sys/resource.h>
#include "sph_sim.h"

/* Wall seconds per step, from n steps of the laid scene after a first one that also allocates (the scene is then
   discarded). A scene that fails within them is an error with the failure's message: no plan for a run that
   cannot start. */
static PetscErrorCode TimeSteps(Sim *sim, PetscInt n, PetscReal *per_step, PetscReal *dt)
{
  PetscLogDouble t0, t1;

  PetscFunctionBeginUser;
  PetscCall(SimStep(sim));
  PetscCallMPI(MPI_Barrier(sim->comm));
  PetscCall(PetscTime(&t0));
  for (PetscInt k = 0; k < n && sim->fault.cause == SPH_HEALTHY; k++) PetscCall(SimStep(sim));
  PetscCallMPI(MPI_Barrier(sim->comm));
  PetscCall(PetscTime(&t1));
  if (sim->fault.cause != SPH_HEALTHY) {
    char msg[1024];
    PetscCall(SimFaultMessage(sim, msg, sizeof(msg)));
    SETERRQ(sim->comm, PETSC_ERR_NOT_CONVERGED, "-dry_run: %s", msg);
  }
  *per_step = (PetscReal)(t1 - t0) / n;
  *dt       = sim->dt;
  PetscFunctionReturn(0);
}

PetscErrorCode SimPlan(Sim *sim)
{
  const SPHParams *par = &sim->par;
  ParticleView     P;
  PetscInt64       loc[2]   = {0, 0}, mn[2], mx[2];
  PetscReal        per_step = 0, dt = 0, rss_loc, rss_max, steps, nsnap, bytes_snap;
  struct rusage    ru;

  PetscFunctionBeginUser;
  PetscCall(SimGetParticles(sim, &P));
  for (PetscInt p = 0; p < P.n; p++) loc[P.kind[p] == SPH_KIND_FLUID ? 0 : 1]++;
  PetscCall(SimRestoreParticles(sim, &P));
  PetscCallMPI(MPI_Allreduce(loc, mn, 2, MPIU_INT64, MPI_MIN, sim->comm));
  PetscCallMPI(MPI_Allreduce(loc, mx, 2, MPIU_INT64, MPI_MAX, sim->comm));
  PetscCall(TimeSteps(sim, 5, &per_step, &dt));
  getrusage(RUSAGE_SELF, &ru);
  rss_loc = (PetscReal)ru.ru_maxrss / 1024.0; /* MB */
  PetscCallMPI(MPI_Allreduce(&rss_loc, &rss_max, 1, MPIU_REAL, MPI_MAX, sim->comm));
  steps      = par->tfinal / dt;
  nsnap      = par->output_interval > 0 ? PetscFloorReal(par->tfinal / par->output_interval + 1e-9) + 1 : 0;
  bytes_snap = (PetscReal)(sim->mig.inv.nfluid + sim->mig.inv.nbound) *
               (2 * 8 + 2 * 8 + 8 + 8 + 4 + 8 + 4); /* x, v, rho, p, kind, id, rank */
  PetscCall(PetscPrintf(sim->comm, "sphwave: dry run of scene %s (nothing is written)\n", sim->scene.name));
  PetscCall(PetscPrintf(sim->comm,
                        "  particles: %" PetscInt_FMT " fluid + %" PetscInt_FMT " boundary on %d ranks (%" PetscInt_FMT
                        " x %" PetscInt_FMT "); per rank %" PetscInt64_FMT "-%" PetscInt64_FMT
                        " fluid, %" PetscInt64_FMT "-%" PetscInt64_FMT " boundary\n",
                        sim->mig.inv.nfluid, sim->mig.inv.nbound, (int)sim->size, sim->dec.pm, sim->dec.pn, mn[0],
                        mx[0], mn[1], mx[1]));
  PetscCall(PetscPrintf(sim->comm,
                        "  time step: %.3g s at the start (CFL %g, h %g m, c0 %g m/s; it shrinks when the flow speeds "
                        "up), so at least %.0f steps to t = %g s\n",
                        (double)dt, (double)par->cfl, (double)par->h, (double)par->c0, (double)steps,
                        (double)par->tfinal));
  PetscCall(PetscPrintf(
      sim->comm, "  wall time: %.3g s per step (measured over 5 steps), so %.0f s (%.2g h) or more for the run\n",
      (double)per_step, (double)(per_step * steps), (double)(per_step * steps / 3600.0)));
  PetscCall(PetscPrintf(sim->comm, "  memory: %.0f MB on the largest rank after set-up\n", (double)rss_max));
  PetscCall(PetscPrintf(sim->comm, "  output: %.0f snapshots of %.3g MB (%.3g GB) in %s, plus the CSV records\n",
                        (double)nsnap, (double)(bytes_snap / 1e6), (double)(nsnap * bytes_snap / 1e9),
                        par->output_dir));
  PetscFunctionReturn(0);
}
