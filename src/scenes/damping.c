/* The damping zone's options; the zone itself is data the step applies (include/sph_damping.h). */
#include "sph_scene.h"

PetscErrorCode DampingZoneFromOptions(MPI_Comm comm, PetscReal length, PetscReal omega, DampingZone *zone)
{
  PetscReal len = 0, rate = 2.5 * omega;

  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, NULL, "Damping zone (wave absorber at the far end)", "sphwave");
  PetscCall(PetscOptionsReal("-tank_damping_length",
                             "Length of a damping zone ending at the end wall, where fluid velocity relaxes to rest so "
                             "waves do not reflect (m); 0: none. A wavelength absorbs all but about 3 % of a long wave",
                             "", len, &len, NULL));
  PetscCall(PetscOptionsReal("-tank_damping_rate",
                             "Full relaxation rate at the end of the damping zone (1/s); default 2.5 times the "
                             "paddle's angular frequency (that of k d = 1 without one)",
                             "", rate, &rate, NULL));
  PetscOptionsEnd();
  PetscCheck(len >= 0 && len < length, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-tank_damping_length %g must be in [0, -tank_length = %g) m", (double)len, (double)length);
  PetscCheck(rate >= 0 && rate <= 1e4, comm, PETSC_ERR_ARG_OUTOFRANGE, "-tank_damping_rate %g must be in [0, 1e4] 1/s",
             (double)rate);
  zone->x0   = length - len;
  zone->x1   = length;
  zone->rate = len > 0 ? rate : 0;
  PetscFunctionReturn(0);
}
