/* The closest-name suggestion of the unknown-option check, and the advice of a failed run's message, called
   directly. */
#include "check_petsc_main.h"
#include <stdlib.h>
#include <string.h>
#include "sph_input.h"
#include "sph_sim.h"

static const char *const names[] = {"-sph_dx", "-sph_delta", "-tank_height", "-tank_length", "-output_dir"};

START_TEST(closest_names)
{
  ck_assert_str_eq(InputClosestName("-sph_dxx", names, 5, 2), "-sph_dx");
  ck_assert_str_eq(InputClosestName("-tank_lenght", names, 5, 2), "-tank_length"); /* a swap is one edit */
  ck_assert_str_eq(InputClosestName("-tank_heigth", names, 5, 2), "-tank_height");
  ck_assert_str_eq(InputClosestName("-output_dir", names, 5, 0), "-output_dir");
  ck_assert_ptr_null(InputClosestName("-log_view", names, 5, 2)); /* nothing near: PETSc's, not ours */
  ck_assert_str_eq(InputClosestName("-outputdirectory", names, 5, 1000), "-output_dir");
}
END_TEST

/* A particle in a wall: a time step too large unless its last step moved it only a little (the two cases as
   measured: the stress test's leak and a slow particle in the dam break's late sloshing). */
START_TEST(leak_advice)
{
  Sim *sim = calloc(1, sizeof(*sim));
  char msg[1024];

  sim->par.dx         = 0.003;
  sim->par.cfl        = 1.0;
  sim->dt             = 1.6e-4;
  sim->par.wall_guard = PETSC_FALSE;
  SimFault f          = {.cause = SPH_FAULT_LEAK, .step = 98, .kind = SPH_KIND_FLUID, .t = 0.019};
  f.v[0]              = -0.52;
  f.v[1]              = -2.75;
  f.rho               = 1098;
  sim->fault          = f;
  ck_assert(SimFaultMessage(sim, msg, sizeof(msg)) == 0);
  ck_assert_msg(strstr(msg, "time step is too large") && strstr(msg, "reduce -sph_cfl (now 1"), "%s", msg);
  sim->par.dx     = 0.001;
  sim->par.cfl    = 0.3;
  sim->dt         = 2.6e-5;
  sim->fault.v[0] = 0.0243;
  sim->fault.v[1] = -0.11;
  ck_assert(SimFaultMessage(sim, msg, sizeof(msg)) == 0);
  ck_assert_msg(strstr(msg, "moved it 0.0029 of a spacing") && strstr(msg, "will not keep it out") &&
                    strstr(msg, "-sph_wall_guard") && !strstr(msg, "reduce -sph_cfl"),
                "%s", msg);
  free(sim);
}
END_TEST

int main(int argc, char **argv)
{
  Suite *s  = suite_create("input");
  TCase *tc = tcase_create("core");

  tcase_add_test(tc, closest_names);
  tcase_add_test(tc, leak_advice);
  suite_add_tcase(s, tc);
  return CheckRunWithPetsc(&argc, &argv, s);
}
