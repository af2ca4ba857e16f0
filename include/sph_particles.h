/* The particle module: what a particle is (its kind), the one table of its fields, and a view of the owned
   particles that io and scenes take instead of the simulation. Registration in the DMSwarm, get/restore, the
   ghosts, the snapshots and the checkpoints all read the table, so adding a field is one entry in
   src/particles/particles.c and one member of ParticleView. */
#ifndef SPHWAVE_PARTICLES_H
#define SPHWAVE_PARTICLES_H
#include <petscdmswarm.h>

/* Fluid moves by the sums; boundary particles are fixed; moving boundary particles follow their body's prescribed
   rigid motion (a wavemaker). Every non-fluid kind takes part in the sums the same way. */
enum { SPH_KIND_FLUID = 0, SPH_KIND_BOUNDARY = 1, SPH_KIND_MOVING = 2 };
#define SPH_NO_BODY    (-1)
#define SPH_MAX_FIELDS 16 /* entries the field table may grow to */

/* The owned particles of one rank: arrays of n entries (x, v, xb interleaved: x0, y0, x1, y1, ...). */
typedef struct {
  MPI_Comm    comm;
  PetscInt    n;
  PetscReal  *x;    /* position, m */
  PetscReal  *v;    /* velocity, m/s */
  PetscReal  *rho;  /* density, kg/m^3 */
  PetscReal  *m;    /* mass, kg per m of span */
  PetscInt   *kind; /* SPH_KIND_* */
  PetscInt64 *gid;  /* global id, the builder's order */
  PetscReal  *xb;   /* where the particle was laid (a moving body moves it from there), m */
  PetscInt   *body; /* index of the solid it belongs to, or SPH_NO_BODY */
} ParticleView;

/* What reads a field: its ghost copies (the sums read it on neighbouring ranks), snapshots, checkpoints, and the
   ghost copies of the reproducible mode only (the global id that orders each particle's sum). SPH_FIELD_STATE: a
   real field a step changes (position, velocity, density), the only ones a ghost refresh sends again. */
enum {
  SPH_FIELD_GHOST      = 1,
  SPH_FIELD_SNAPSHOT   = 2,
  SPH_FIELD_CHECKPOINT = 4,
  SPH_FIELD_ORDER      = 8,
  SPH_FIELD_STATE      = 16
};

typedef struct {
  const char   *name;     /* DMSwarm field name */
  const char   *snapshot; /* dataset name in the snapshot (with SPH_FIELD_SNAPSHOT) */
  PetscInt      bs;       /* components */
  PetscDataType type;     /* PETSC_REAL, PETSC_INT or PETSC_INT64 */
  size_t        offset;   /* of the array pointer in ParticleView */
  PetscInt      flags;
} ParticleField;

extern const ParticleField SPHParticleFields[];
extern const PetscInt      SPHParticleNumFields;

/* The array of field f in a view. */
static inline void *ParticleFieldArray(const ParticleView *P, const ParticleField *f)
{
  return *(void *const *)((const char *)P + f->offset);
}
static inline void **ParticleFieldSlot(ParticleView *P, const ParticleField *f)
{
  return (void **)((char *)P + f->offset);
}
/* Bytes of one particle's entry of field f. */
size_t ParticleFieldSize(const ParticleField *f);

/* The one growth rule of every buffer (particles, pairs, ghosts, lists being filled): the capacity of a buffer of
   capacity old that must hold need entries. The first allocation (old = 0) leaves 1/16 for the counts to drift, a
   later growth at least 1/4 of need and half of old, so memory stays close to what it holds, regrowth is rare, and
   a buffer filled one entry at a time grows geometrically. */
static inline PetscInt ParticleCapacity(PetscInt old, PetscInt need)
{
  return need + (old ? PetscMax(need / 4, old / 2) : need / 16) + 64;
}

/* Registers every field of the table in a DMSWARM_BASIC swarm (then finalises the registration). */
PetscErrorCode ParticlesRegisterFields(DM sw);
/* Read-write access to the owned particles; restore before the swarm changes (migration) or is read again. */
PetscErrorCode ParticlesGetView(DM sw, ParticleView *P);
PetscErrorCode ParticlesRestoreView(DM sw, ParticleView *P);
#endif
