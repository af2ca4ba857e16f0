#include "sph_scene.h"

/* Plain gravity along -y: the body force of every scene in a fixed frame. */
PetscErrorCode SceneBodyForceGravity(Scene *scene, const SPHParams *par, PetscReal t, PetscReal f[2])
{
  PetscFunctionBeginUser;
  (void)scene;
  (void)t;
  f[0] = 0.0;
  f[1] = -par->g;
  PetscFunctionReturn(0);
}
