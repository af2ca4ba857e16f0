/* Set-up: options, the scene, a decomposition balanced on the scene's particle work, and the particles laid by the
   scene's builder into the swarm. */
#include "sph_sim.h"
#include "sph_input.h"

/* ---- work histogram: a first pass of the builder counts particles per cell column and row ---- */
typedef struct {
  PetscReal  lo[2], w[2];
  PetscInt   M, N;
  PetscReal *wx, *wy;
} WorkSink;

static PetscErrorCode WorkEmit(ParticleSink *sink, PetscReal x, PetscReal y, PetscInt kind, PetscInt body,
                               PetscReal rho)
{
  WorkSink       *s  = (WorkSink *)sink->ctx;
  const PetscReal wt = ParticleWork(kind);
  const PetscInt  i  = DecompCellIndex((x - s->lo[0]) / s->w[0], s->M);
  const PetscInt  j  = DecompCellIndex((y - s->lo[1]) / s->w[1], s->N);

  PetscFunctionBeginUser;
  (void)rho;
  (void)body;
  s->wx[i] += wt;
  s->wy[j] += wt;
  PetscFunctionReturn(0);
}

/* Cuts the cell grid where the particle work of the scene balances. */
static PetscErrorCode Decompose(Sim *sim, PetscReal cellw)
{
  WorkSink     ws;
  ParticleSink sink;

  PetscFunctionBeginUser;
  PetscCall(DecompGridSize(sim->scene.lo, sim->scene.hi, cellw, &ws.M, &ws.N));
  PetscCheck(ws.M >= 1 && ws.N >= 1, sim->comm, PETSC_ERR_ARG_OUTOFRANGE,
             "Scene %s is smaller than one cell of 2h(1 + skin) = %g m", sim->scene.name, (double)cellw);
  for (int d = 0; d < 2; d++) ws.lo[d] = sim->scene.lo[d];
  ws.w[0] = (sim->scene.hi[0] - sim->scene.lo[0]) / ws.M;
  ws.w[1] = (sim->scene.hi[1] - sim->scene.lo[1]) / ws.N;
  PetscCall(PetscCalloc2(ws.M, &ws.wx, ws.N, &ws.wy));
  sink.emit = WorkEmit;
  sink.ctx  = &ws;
  PetscCall(sim->scene.lay(&sim->scene, &sim->par, &sink));
  PetscCall(DecompCreate(sim->comm, sim->scene.lo, sim->scene.hi, cellw, ws.wx, ws.wy, &sim->dec));
  PetscCall(PetscFree2(ws.wx, ws.wy));
  PetscFunctionReturn(0);
}

/* ---- laying particles: every rank runs the builder and keeps what it owns; ids follow the builder's order ---- */
typedef struct {
  const Decomp *dec;
  PetscMPIInt   rank;
  PetscInt64    next_id;
  PetscInt      n, cap;
  PetscReal    *buf;  /* x, y, rho per kept particle */
  PetscInt     *kind; /* kind, body per kept particle */
  PetscInt64   *gid;
} LaySink;

static PetscErrorCode LayEmit(ParticleSink *sink, PetscReal x, PetscReal y, PetscInt kind, PetscInt body, PetscReal rho)
{
  LaySink *s = (LaySink *)sink->ctx;

  PetscFunctionBeginUser;
  const PetscInt64 id = s->next_id++;
  if (DecompOwner(s->dec, x, y) != s->rank) PetscFunctionReturn(0);
  if (s->n == s->cap) {
    PetscInt    ncap = ParticleCapacity(s->cap, s->n + 1);
    PetscReal  *nb;
    PetscInt   *nk;
    PetscInt64 *ng;
    PetscCall(PetscMalloc3(3 * ncap, &nb, 2 * ncap, &nk, ncap, &ng));
    PetscCall(PetscArraycpy(nb, s->buf, 3 * s->n));
    PetscCall(PetscArraycpy(nk, s->kind, 2 * s->n));
    PetscCall(PetscArraycpy(ng, s->gid, s->n));
    PetscCall(PetscFree3(s->buf, s->kind, s->gid));
    s->buf  = nb;
    s->kind = nk;
    s->gid  = ng;
    s->cap  = ncap;
  }
  s->buf[3 * s->n]      = x;
  s->buf[3 * s->n + 1]  = y;
  s->buf[3 * s->n + 2]  = rho;
  s->kind[2 * s->n]     = kind;
  s->kind[2 * s->n + 1] = body;
  s->gid[s->n]          = id;
  s->n++;
  PetscFunctionReturn(0);
}

/* Runs the builder into the swarm: every particle carries rho0 dx^2, starts at rest (or with the scene's initial
   velocity) and remembers where it was laid. */
static PetscErrorCode Lay(Sim *sim)
{
  LaySink         ls;
  ParticleSink    sink;
  ParticleView    P;
  const Scene    *sc   = &sim->scene;
  const PetscReal mass = sim->par.rho0 * sim->par.dx * sim->par.dx;
  PetscInt        nmov = 0;

  PetscFunctionBeginUser;
  PetscCall(PetscLogEventBegin(SimLogEvents.lay, 0, 0, 0, 0));
  PetscCall(PetscMemzero(&ls, sizeof(ls)));
  ls.dec    = &sim->dec;
  ls.rank   = sim->rank;
  sink.emit = LayEmit;
  sink.ctx  = &ls;
  PetscCall(sim->scene.lay(&sim->scene, &sim->par, &sink));

  PetscCall(DMCreate(sim->comm, &sim->sw));
  PetscCall(DMSetType(sim->sw, DMSWARM));
  PetscCall(DMSetDimension(sim->sw, 2));
  PetscCall(DMSwarmSetType(sim->sw, DMSWARM_BASIC));
  PetscCall(ParticlesRegisterFields(sim->sw));
  PetscCall(DMSwarmSetLocalSizes(sim->sw, ls.n, 256)); /* a small buffer keeps point removal cheap */
  PetscCall(SimGetParticles(sim, &P));
  for (PetscInt p = 0; p < ls.n; p++) {
    P.x[2 * p]     = ls.buf[3 * p];
    P.x[2 * p + 1] = ls.buf[3 * p + 1];
    P.v[2 * p] = P.v[2 * p + 1] = 0.0;
    if (sc->initial_velocity && ls.kind[2 * p] == SPH_KIND_FLUID)
      sc->initial_velocity(&sim->scene, &sim->par, P.x[2 * p], P.x[2 * p + 1], &P.v[2 * p]);
    P.rho[p]        = ls.buf[3 * p + 2];
    P.m[p]          = mass;
    P.kind[p]       = ls.kind[2 * p];
    P.body[p]       = ls.kind[2 * p + 1];
    P.gid[p]        = ls.gid[p];
    P.xb[2 * p]     = P.x[2 * p];
    P.xb[2 * p + 1] = P.x[2 * p + 1];
    PetscCheck(P.body[p] < sc->nbody, PETSC_COMM_SELF, PETSC_ERR_PLIB,
               "Scene %s laid a particle on body %" PetscInt_FMT " of %" PetscInt_FMT, sc->name, P.body[p], sc->nbody);
    if (P.kind[p] == SPH_KIND_MOVING) {
      PetscCheck(P.body[p] >= 0 && sc->body[P.body[p]].moving && sc->motion, PETSC_COMM_SELF, PETSC_ERR_PLIB,
                 "Scene %s laid a moving particle on a body without a motion", sc->name);
      nmov++;
    }
  }
  PetscCall(SimRestoreParticles(sim, &P));
  PetscCallMPI(MPI_Allreduce(&nmov, &sim->nmoving, 1, MPIU_INT, MPI_SUM, sim->comm));
  PetscCall(PetscFree3(ls.buf, ls.kind, ls.gid));
  PetscCall(PetscLogEventEnd(SimLogEvents.lay, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

PetscErrorCode SimCreate(MPI_Comm comm, Sim **simp)
{
  Sim      *sim;
  PetscReal cellw, skin_dist;

  PetscFunctionBeginUser;
  PetscCall(SimRegisterEvents());
  PetscCall(PetscNew(&sim));
  sim->comm = comm;
  PetscCallMPI(MPI_Comm_rank(comm, &sim->rank));
  PetscCallMPI(MPI_Comm_size(comm, &sim->size));
  PetscCall(SPHParamsFromOptions(comm, &sim->par));
  PetscCall(SceneCreateFromOptions(comm, &sim->par, &sim->scene));
  PetscCall(SPHParamsSetDepth(&sim->par, sim->scene.H));
  PetscCall(InputWarnResolution(comm, sim->scene.H, sim->par.dx, sim->par.c0, sim->par.g > 0 ? sim->par.g : 9.81));
  PetscCall(InputWarnWallRows(comm, sim->par.wall_rows, sim->par.hcoef,
                              sim->par.wall == SPH_WALL_ADAMI ? PETSC_TRUE : PETSC_FALSE, sim->par.kernel));
  /* cells 2h + skin wide; a particle may drift skin/2 before its rank must hand it over */
  cellw     = 2.0 * sim->par.h * (1.0 + sim->par.skin);
  skin_dist = 0.5 * (cellw - 2.0 * sim->par.h);
  PetscCall(Decompose(sim, cellw));
  PetscCall(HaloCreate(comm, 2.0 * sim->par.h + skin_dist + sim->par.list_skin * sim->par.h,
                       SPH_FIELD_GHOST | (sim->par.reproducible ? SPH_FIELD_ORDER : 0), &sim->halo));
  sim->slots.ordered = sim->par.reproducible;
  PetscCall(CellListCreate(&sim->dec, sim->halo.radius, (2.0 + sim->par.list_skin) * sim->par.h, &sim->cl));
  PetscCall(Lay(sim));
  PetscCall(MigratorCreate(sim->sw, skin_dist, sim->par.cfl, sim->par.h, sim->par.c0, &sim->mig));
  for (int d = 0; d < 2; d++) {
    sim->health.lo[d] = sim->scene.lo[d];
    sim->health.hi[d] = sim->scene.hi[d];
  }
  sim->health.wall_top        = sim->scene.tank_hi[1];
  sim->health.open_top        = !sim->scene.roof;
  sim->health.rho0            = sim->par.rho0;
  sim->health.max_density_dev = sim->par.max_density_dev;
  PetscCheck(sim->mig.inv.nfluid > 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "Scene %s laid no fluid particles: check -sph_dx %g against the scene's sizes", sim->scene.name,
             (double)sim->par.dx);
  PetscCall(CheckpointOptionsRead(comm, &sim->par, &sim->ckpt));
  sim->run.next_ckpt      = sim->ckpt.interval;
  sim->run.runup_max      = -PETSC_MAX_REAL;
  sim->run.film_runup_max = -PETSC_MAX_REAL;
  if (sim->ckpt.restart[0])
    PetscCall(SimRestart(sim, sim->ckpt.restart)); /* the scene as laid is replaced */
  else
    PetscCall(SimBalanceLaid(sim));
  *simp = sim;
  PetscFunctionReturn(0);
}
