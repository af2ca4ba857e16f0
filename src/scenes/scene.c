/* Scene registry: -scene NAME picks a builder; everything else about a scene comes from its options. */
#include "sph_scene.h"

typedef PetscErrorCode (*SceneBuilder)(MPI_Comm, const SPHParams *, Scene *);
static const char *const   scene_names[] = {"dambreak", "still"};
static const SceneBuilder scene_builders[] = {SceneCreate_DamBreak, SceneCreate_Still};

PetscErrorCode SceneCreateFromOptions(MPI_Comm comm, const SPHParams *par, Scene *scene)
{
  char      name[64] = "dambreak";
  PetscBool found    = PETSC_FALSE;
  const int nscene   = (int)(sizeof(scene_names) / sizeof(scene_names[0]));

  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(scene, sizeof(*scene)));
  PetscOptionsBegin(comm, NULL, "Scene", "sphwave");
  PetscCall(PetscOptionsString("-scene", "Scene to run: dambreak (Martin & Moyce column) or still (still water in a tank)", "", name, name, sizeof(name), NULL));
  PetscOptionsEnd();
  for (int s = 0; s < nscene; s++) {
    PetscCall(PetscStrcmp(name, scene_names[s], &found));
    if (found) {
      PetscCall(PetscStrncpy(scene->name, scene_names[s], sizeof(scene->name)));
      PetscCall(scene_builders[s](comm, par, scene));
      break;
    }
  }
  PetscCheck(found, comm, PETSC_ERR_ARG_UNKNOWN_TYPE, "-scene %s is not a scene; accepted: dambreak, still", name);
  PetscFunctionReturn(0);
}

PetscErrorCode SceneDestroy(Scene *scene)
{
  PetscFunctionBeginUser;
  if (scene->destroy) PetscCall(scene->destroy(scene));
  PetscCall(PetscFree(scene->ctx));
  PetscFunctionReturn(0);
}
