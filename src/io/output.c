/* Diagnostics and summary files; snapshot fields are assembled here and written by snapshot.c. */
#include "sph_output.h"
#include "sph_eos.h"

PetscErrorCode OutputCreate(Sim *sim, Output *out)
{
  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(out, sizeof(*out)));
  /* the writer creates the directory (also needed for diagnostics and the scene's own files) */
  PetscCall(SnapshotWriterCreate(sim->comm, sim->par.output_dir, &out->snap));
  if (sim->rank == 0) {
    char path[PETSC_MAX_PATH_LEN];
    PetscCall(PetscSNPrintf(path, sizeof(path), "%s/diagnostics.csv", sim->par.output_dir));
    out->diag = fopen(path, "w");
    PetscCheck(out->diag, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "Cannot write %s (check -output_dir)", path);
    fprintf(out->diag, "t_s,dt_s,steps,fluid_particles,kinetic_J_per_m,potential_J_per_m,max_speed_m_s,max_density_dev,leaked_particles\n");
  }
  PetscFunctionReturn(0);
}

PetscErrorCode OutputDestroy(Output *out)
{
  PetscFunctionBeginUser;
  if (out->diag) fclose(out->diag);
  PetscCall(SnapshotWriterDestroy(&out->snap));
  PetscCall(PetscFree(out->pbuf));
  PetscFunctionReturn(0);
}

PetscErrorCode OutputSnapshot(Sim *sim, Output *out)
{
  SimParticles P;
  SnapshotData d;

  PetscFunctionBeginUser;
  PetscCall(SimGetParticles(sim, &P));
  if (P.n > out->pcap) {
    PetscCall(PetscFree(out->pbuf));
    out->pcap = P.n + P.n / 4 + 64;
    PetscCall(PetscMalloc1(out->pcap, &out->pbuf));
  }
  for (PetscInt p = 0; p < P.n; p++) out->pbuf[p] = sph_eos_pressure(P.rho[p], sim->par.rho0, sim->par.B, sim->par.gamma);
  d.n = P.n; d.x = P.x; d.v = P.v; d.rho = P.rho; d.p = out->pbuf; d.kind = P.kind; d.gid = P.gid;
  PetscCall(SnapshotWriterWrite(out->snap, out->nsnap++, sim->t, &d));
  PetscCall(SimRestoreParticles(sim, &P));
  PetscFunctionReturn(0);
}

PetscErrorCode OutputDiagnostics(Sim *sim, Output *out)
{
  SimParticles    P;
  const Scene    *sc = &sim->scene;
  PetscReal       ls[4] = {0, 0, 0, 0}, gs[4], lm[2] = {0, 0}, gm[2];

  PetscFunctionBeginUser;
  PetscCall(SimGetParticles(sim, &P));
  for (PetscInt p = 0; p < P.n; p++) {
    if (P.kind[p] != SPH_KIND_FLUID) continue;
    const PetscReal x = P.x[2 * p], y = P.x[2 * p + 1], v2 = P.v[2 * p] * P.v[2 * p] + P.v[2 * p + 1] * P.v[2 * p + 1];
    ls[0] += 1;
    ls[1] += 0.5 * P.m[p] * v2;
    ls[2] += P.m[p] * sim->par.g * y;
    if (sc->leaked(sc, sim->t, x, y)) ls[3] += 1;
    lm[0] = PetscMax(lm[0], v2);
    lm[1] = PetscMax(lm[1], PetscAbsReal(P.rho[p] / sim->par.rho0 - 1.0));
  }
  PetscCall(SimRestoreParticles(sim, &P));
  PetscCallMPI(MPI_Allreduce(ls, gs, 4, MPIU_REAL, MPI_SUM, sim->comm));
  PetscCallMPI(MPI_Allreduce(lm, gm, 2, MPIU_REAL, MPI_MAX, sim->comm));
  if (out->diag) {
    fprintf(out->diag, "%.8e,%.6e,%" PetscInt_FMT ",%.0f,%.10e,%.10e,%.6e,%.6e,%.0f\n", (double)sim->t, (double)sim->dt, sim->step, (double)gs[0], (double)gs[1], (double)gs[2], (double)PetscSqrtReal(gm[0]), (double)gm[1], (double)gs[3]);
    fflush(out->diag);
  }
  if (sim->scene.monitor) PetscCall(sim->scene.monitor(&sim->scene, sim, PETSC_FALSE));
  PetscFunctionReturn(0);
}

/* JSON string escaping for the options line (quotes and backslashes only appear in odd paths). */
static void JsonString(FILE *f, const char *s)
{
  fputc('"', f);
  for (; s && *s; s++) {
    if (*s == '"' || *s == '\\') fputc('\\', f);
    if ((unsigned char)*s >= 0x20) fputc(*s, f);
  }
  fputc('"', f);
}

PetscErrorCode OutputSummary(Sim *sim, PetscLogDouble wall)
{
  char *opts;

  PetscFunctionBeginUser;
  PetscCall(PetscOptionsGetAll(NULL, &opts));
  if (sim->rank == 0) {
    char  path[PETSC_MAX_PATH_LEN];
    FILE *f;
    const SPHParams *p = &sim->par;
    PetscCall(PetscSNPrintf(path, sizeof(path), "%s/summary.json", p->output_dir));
    f = fopen(path, "w");
    PetscCheck(f, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "Cannot write %s", path);
    fprintf(f, "{\n  \"scene\": \"%s\",\n  \"ranks\": %d,\n  \"fluid_particles\": %" PetscInt_FMT ",\n  \"boundary_particles\": %" PetscInt_FMT ",\n", sim->scene.name, (int)sim->size, sim->nfluid, sim->nbound);
    fprintf(f, "  \"steps\": %" PetscInt_FMT ",\n  \"migrations\": %" PetscInt_FMT ",\n  \"t_final_s\": %.10g,\n  \"wall_seconds\": %.6g,\n", sim->step, sim->nmigrate, (double)sim->t, (double)wall);
    fprintf(f, "  \"fluid_particle_steps_per_second\": %.6g,\n", wall > 0 ? (double)sim->nfluid * (double)sim->step / (double)wall : 0.0);
    fprintf(f, "  \"parameters\": {\"dx\": %g, \"h\": %g, \"rho0\": %g, \"gamma\": %g, \"B\": %.10g, \"c0\": %.10g, \"H\": %g, \"alpha\": %g, \"beta\": %g, \"visc_boundary\": %g, \"delta\": %g, \"delta_hydrostatic\": %d, \"boundary_clamp\": %d, \"cfl\": %g, \"wall_rows\": %" PetscInt_FMT ", \"g\": %g},\n", (double)p->dx, (double)p->h, (double)p->rho0, (double)p->gamma, (double)p->B, (double)p->c0, (double)sim->scene.H, (double)p->alpha, (double)p->beta, (double)p->visc_boundary, (double)p->delta, (int)p->delta_hydrostatic, (int)p->boundary_clamp, (double)p->cfl, p->wall_rows, (double)p->g);
    fprintf(f, "  \"cell_grid\": [%" PetscInt_FMT ", %" PetscInt_FMT "],\n  \"rank_grid\": [%" PetscInt_FMT ", %" PetscInt_FMT "],\n", sim->dec.M, sim->dec.N, sim->dec.pm, sim->dec.pn);
    fprintf(f, "  \"options\": ");
    JsonString(f, opts);
    fprintf(f, "\n}\n");
    fclose(f);
  }
  PetscCall(PetscFree(opts));
  PetscFunctionReturn(0);
}
