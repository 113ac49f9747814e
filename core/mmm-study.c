/* A study's variants (mmm-study.h): values per parameter, and the setup of
 * each variant made from the base through the key paths. */
#include "mmm-study.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mmm-setup-path.h"
#include "mmm-setup-yaml.h"

void
mmm_study_clear (MmmStudy *study)
{
  for (int s = 0; s < MMM_STUDY_MAX_SWEEPS; s++)
    for (int p = 0; p < MMM_STUDY_MAX_PARAMETERS; p++)
      free (study->sweeps[s].parameters[p].values);
  mmm_setup_clear (&study->base);
  memset (study, 0, sizeof *study);
}

int
mmm_study_sweep_variants (const MmmStudySweep *sweep)
{
  long n = sweep->n_parameters > 0 ? 1 : 0;
  for (int p = 0; p < sweep->n_parameters; p++)
    n *= sweep->parameters[p].n_values;
  return n > MMM_STUDY_MAX_VARIANTS + 1 ? MMM_STUDY_MAX_VARIANTS + 1 : (int)n;
}

void
mmm_study_variant_indices (const MmmStudySweep *sweep, int v, int indices[])
{
  for (int p = sweep->n_parameters - 1; p >= 0; p--)
    {
      int n = sweep->parameters[p].n_values;
      indices[p] = v % n;
      v /= n;
    }
}

double
mmm_study_variant_value (const MmmStudySweep *sweep, int v, int p)
{
  int indices[MMM_STUDY_MAX_PARAMETERS];
  mmm_study_variant_indices (sweep, v, indices);
  const MmmStudyParameter *param = &sweep->parameters[p];
  double x = param->values[indices[p]];
  return param->offset ? param->base + x : x;
}

MmmStatus
mmm_study_variant_setup (const MmmStudy *study, const MmmStudySweep *sweep, int v, MmmSetup *setup,
                         MmmError *error)
{
  MmmStatus status = mmm_setup_copy (setup, &study->base);
  if (status != MMM_OK)
    return mmm_error_set (error, status, NULL, 0, 0, NULL, "out of memory");
  for (int p = 0; p < sweep->n_parameters && status == MMM_OK; p++)
    {
      const MmmStudyParameter *param = &sweep->parameters[p];
      double x = mmm_study_variant_value (sweep, v, p);
      status = mmm_setup_set_by_path (setup, param->path, x, error);
      if (status == MMM_OK)
        status = mmm_setup_validate (setup, error);
      if (status != MMM_OK && error != NULL)
        {
          /* Name the study's parameter and value, not only the setup key. */
          char message[MMM_ERROR_MESSAGE_MAX], field[MMM_ERROR_FIELD_MAX];
          snprintf (message, sizeof message, "%.200s = %g: %.280s", param->path, x, error->message);
          snprintf (field, sizeof field, "%s", error->field);
          mmm_error_set (error, status, study->file, param->line, 0, field, "%s", message);
        }
    }
  if (status != MMM_OK)
    mmm_setup_clear (setup);
  return status;
}
