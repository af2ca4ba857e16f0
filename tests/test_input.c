/* The closest-name suggestion of the unknown-option check, called directly. */
#include "check_petsc_main.h"
#include "sph_input.h"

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

int main(int argc, char **argv)
{
  Suite *s  = suite_create("input");
  TCase *tc = tcase_create("core");

  tcase_add_test(tc, closest_names);
  suite_add_tcase(s, tc);
  return CheckRunWithPetsc(&argc, &argv, s);
}
