/* Scene registry: -scene NAME picks a builder; everything else about a scene comes from its options. */
#include "sph_scene.h"
#include "sph_guard.h"

/* The scenes: adding one is its builder file and one row here. */
typedef PetscErrorCode (*SceneBuilder)(MPI_Comm, const SPHParams *, Scene *);
PetscErrorCode SceneCreate_DamBreak(MPI_Comm, const SPHParams *, Scene *);
PetscErrorCode SceneCreate_Still(MPI_Comm, const SPHParams *, Scene *);
PetscErrorCode SceneCreate_Flume(MPI_Comm, const SPHParams *, Scene *);
PetscErrorCode SceneCreate_Slosh(MPI_Comm, const SPHParams *, Scene *);
PetscErrorCode SceneCreate_Drop(MPI_Comm, const SPHParams *, Scene *);
static const struct {
  const char  *name;
  SceneBuilder build;
  const char  *help;
} scene_table[] = {
    {"dambreak", SceneCreate_DamBreak, "Martin & Moyce column collapsing along a dry bed"},
    {"still", SceneCreate_Still, "still water in a tank"},
    {"flume", SceneCreate_Flume, "the numerical wave tank: wavemaker, beach, obstacles, solitary waves"},
    {"slosh", SceneCreate_Slosh,
     "a sloshing tank: free sloshing from a tilted surface, surge and roll by the body force"},
    {"drop", SceneCreate_Drop, "a block of fluid, from one particle to a column, dropped onto the bed"},
};
static const int nscene = (int)(sizeof(scene_table) / sizeof(scene_table[0]));

/* "a, b, c" or "a (what), b (what), ..." from the table. */
static PetscErrorCode SceneNames(PetscBool with_help, char *buf, size_t len)
{
  PetscFunctionBeginUser;
  buf[0] = 0;
  for (int s = 0; s < nscene; s++) {
    char item[256];
    if (with_help)
      PetscCall(
          PetscSNPrintf(item, sizeof(item), "%s%s (%s)", s ? ", " : "", scene_table[s].name, scene_table[s].help));
    else
      PetscCall(PetscSNPrintf(item, sizeof(item), "%s%s", s ? ", " : "", scene_table[s].name));
    PetscCall(PetscStrlcat(buf, item, len));
  }
  PetscFunctionReturn(0);
}

PetscErrorCode SceneCreateFromOptions(MPI_Comm comm, const SPHParams *par, Scene *scene)
{
  char      name[64] = "dambreak", help[1024], names[256];
  PetscBool found = PETSC_FALSE, has_help = PETSC_FALSE;

  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(scene, sizeof(*scene)));
  scene->paddle_body = SPH_NO_BODY;
  PetscCall(SceneNames(PETSC_TRUE, names, sizeof(names)));
  PetscCall(PetscSNPrintf(help, sizeof(help), "Scene to run: %s", names));
  PetscOptionsBegin(comm, NULL, "Scene", "sphwave");
  PetscCall(PetscOptionsString("-scene", help, "", name, name, sizeof(name), NULL));
  PetscOptionsEnd();
  PetscCall(PetscOptionsHasHelp(NULL, &has_help));
  for (int s = 0; has_help && s < nscene; s++) { /* -help: every scene lists its options */
    Scene other;
    PetscCall(PetscStrcmp(name, scene_table[s].name, &found));
    if (found) continue;
    PetscCall(PetscMemzero(&other, sizeof(other)));
    PetscCall(PetscStrncpy(other.name, scene_table[s].name, sizeof(other.name)));
    PetscCall(scene_table[s].build(comm, par, &other));
    PetscCall(SceneDestroy(&other));
  }
  for (int s = 0; s < nscene; s++) {
    PetscCall(PetscStrcmp(name, scene_table[s].name, &found));
    if (found) {
      PetscCall(PetscStrncpy(scene->name, scene_table[s].name, sizeof(scene->name)));
      PetscCall(scene_table[s].build(comm, par, scene));
      break;
    }
  }
  PetscCall(SceneNames(PETSC_FALSE, names, sizeof(names)));
  PetscCheck(found, comm, PETSC_ERR_ARG_UNKNOWN_TYPE, "-scene %s is not a scene; accepted: %s", name, names);
  PetscFunctionReturn(0);
}

PetscErrorCode SceneDestroy(Scene *scene)
{
  PetscFunctionBeginUser;
  if (scene->destroy) PetscCall(scene->destroy(scene));
  PetscCall(PetscFree(scene->ctx));
  PetscCall(PetscFree(scene->solid));
  scene->nsolid = scene->capsolid = 0;
  PetscFunctionReturn(0);
}

PetscErrorCode SceneAddSolid(Scene *scene, const SPHPolygon *P, PetscInt body)
{
  PetscFunctionBeginUser;
  PetscCheck(body == SPH_NO_BODY || (body >= 0 && body < scene->nbody && scene->body[body].moving), PETSC_COMM_SELF,
             PETSC_ERR_PLIB, "A solid's outline is carried by body %" PetscInt_FMT ", which is not a moving body",
             body);
  if (scene->nsolid == scene->capsolid) {
    SceneSolid *n;
    scene->capsolid = ParticleCapacity(scene->capsolid, scene->nsolid + 1);
    PetscCall(PetscMalloc1(scene->capsolid, &n));
    if (scene->nsolid) PetscCall(PetscArraycpy(n, scene->solid, scene->nsolid));
    PetscCall(PetscFree(scene->solid));
    scene->solid = n;
  }
  scene->solid[scene->nsolid].poly = *P;
  scene->solid[scene->nsolid].body = body;
  sph_polygon_box(P, scene->solid[scene->nsolid].box);
  scene->nsolid++;
  PetscFunctionReturn(0);
}

PetscErrorCode SceneGuardAt(Scene *scene, PetscReal t, PetscReal dx, SPHGuard *g)
{
  PetscFunctionBeginUser;
  g->n     = scene->nsolid;
  g->solid = scene->solid;
  g->eps   = 1e-6 * dx;
  for (PetscInt b = 0; b < scene->nbody; b++) {
    PetscCall(PetscMemzero(&g->m[b], sizeof(g->m[b])));
    if (scene->body[b].moving) PetscCall(scene->motion(scene, b, t, &g->m[b]));
    g->c[b] = PetscCosReal(g->m[b].theta);
    g->s[b] = PetscSinReal(g->m[b].theta);
  }
  PetscFunctionReturn(0);
}

PetscErrorCode SceneOpenCSV(const SPHParams *par, const char *name, const char *header, FILE **f)
{
  PetscFunctionBeginUser;
  if (*f) PetscFunctionReturn(0);
  PetscCall(CSVOpen(par->output_dir, name, header, f, NULL));
  PetscFunctionReturn(0);
}

PetscErrorCode SceneAddBody(MPI_Comm comm, Scene *scene, const char *name, PetscBool moving, PetscInt *body)
{
  PetscFunctionBeginUser;
  PetscCheck(scene->nbody < SPH_MAX_BODIES, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "Scene %s has more than %d solids with a measured force (obstacles, end wall, paddle)", scene->name,
             SPH_MAX_BODIES);
  PetscCall(PetscStrncpy(scene->body[scene->nbody].name, name, sizeof(scene->body[0].name)));
  scene->body[scene->nbody].moving = moving;
  *body                            = scene->nbody++;
  PetscFunctionReturn(0);
}
