/* The field table and the swarm access built on it. */
#include <stddef.h>
#include "sph_particles.h"

#define FIELD(member, snap, bs, type, flags)                       \
  {                                                                \
#    member, snap, bs, type, offsetof(ParticleView, member), flags \
  }
const ParticleField SPHParticleFields[] = {
    FIELD(x, "Coordinates", 2, PETSC_REAL,
          SPH_FIELD_GHOST | SPH_FIELD_STATE | SPH_FIELD_SNAPSHOT | SPH_FIELD_CHECKPOINT),
    FIELD(v, "Velocity", 2, PETSC_REAL, SPH_FIELD_GHOST | SPH_FIELD_STATE | SPH_FIELD_SNAPSHOT | SPH_FIELD_CHECKPOINT),
    FIELD(rho, "Density", 1, PETSC_REAL, SPH_FIELD_GHOST | SPH_FIELD_STATE | SPH_FIELD_SNAPSHOT | SPH_FIELD_CHECKPOINT),
    FIELD(m, NULL, 1, PETSC_REAL, SPH_FIELD_GHOST | SPH_FIELD_CHECKPOINT),
    FIELD(kind, "Kind", 1, PETSC_INT, SPH_FIELD_GHOST | SPH_FIELD_SNAPSHOT | SPH_FIELD_CHECKPOINT),
    FIELD(gid, "GlobalID", 1, PETSC_INT64, SPH_FIELD_ORDER | SPH_FIELD_SNAPSHOT | SPH_FIELD_CHECKPOINT),
    FIELD(xb, NULL, 2, PETSC_REAL, SPH_FIELD_CHECKPOINT),
    FIELD(body, NULL, 1, PETSC_INT, SPH_FIELD_CHECKPOINT),
};
#undef FIELD
const PetscInt SPHParticleNumFields = (PetscInt)(sizeof(SPHParticleFields) / sizeof(SPHParticleFields[0]));

size_t ParticleFieldSize(const ParticleField *f)
{
  const size_t one =
      f->type == PETSC_REAL ? sizeof(PetscReal) : (f->type == PETSC_INT64 ? sizeof(PetscInt64) : sizeof(PetscInt));
  return (size_t)f->bs * one;
}

PetscErrorCode ParticlesRegisterFields(DM sw)
{
  PetscFunctionBeginUser;
  for (PetscInt k = 0; k < SPHParticleNumFields; k++)
    PetscCall(DMSwarmRegisterPetscDatatypeField(sw, SPHParticleFields[k].name, SPHParticleFields[k].bs,
                                                SPHParticleFields[k].type));
  PetscCall(DMSwarmFinalizeFieldRegister(sw));
  PetscFunctionReturn(0);
}

PetscErrorCode ParticlesGetView(DM sw, ParticleView *P)
{
  PetscFunctionBeginUser;
  PetscCall(PetscObjectGetComm((PetscObject)sw, &P->comm));
  PetscCall(DMSwarmGetLocalSize(sw, &P->n));
  for (PetscInt k = 0; k < SPHParticleNumFields; k++)
    PetscCall(DMSwarmGetField(sw, SPHParticleFields[k].name, NULL, NULL, ParticleFieldSlot(P, &SPHParticleFields[k])));
  PetscFunctionReturn(0);
}

PetscErrorCode ParticlesRestoreView(DM sw, ParticleView *P)
{
  PetscFunctionBeginUser;
  for (PetscInt k = 0; k < SPHParticleNumFields; k++)
    PetscCall(
        DMSwarmRestoreField(sw, SPHParticleFields[k].name, NULL, NULL, ParticleFieldSlot(P, &SPHParticleFields[k])));
  PetscFunctionReturn(0);
}
