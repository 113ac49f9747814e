/* Placeholder until the MF6.1 evaluation lands (issue 2). */
#include "mmm-mf61.h"

#include <string.h>

void
mmm_mf61_prepare (MmmMf61Tyre *tyre, const MmmTirParams *params)
{
  memset (tyre, 0, sizeof *tyre);
  tyre->params = *params;
}

void
mmm_mf61_eval (const MmmMf61Tyre *tyre, const MmmMf61Input *input, const MmmMf61Options *options,
               MmmMf61Output *output)
{
  memset (output, 0, sizeof *output);
}

void
mmm_mf61_eval_forces (const MmmMf61Tyre *tyre, const MmmMf61Input *input,
                      const MmmMf61Options *options, MmmMf61Forces *forces)
{
  memset (forces, 0, sizeof *forces);
}
