#include "mmm-gerror.h"

G_DEFINE_QUARK (mmm - error - quark, mmm_gerror)

void
mmm_gerror_from_core (GError **error, const MmmError *core_error)
{
  char buf[MMM_ERROR_PATH_MAX + MMM_ERROR_FIELD_MAX + MMM_ERROR_MESSAGE_MAX + 64];

  mmm_error_format (core_error, buf, sizeof buf);
  g_set_error_literal (error, MMM_GERROR, (int)core_error->status, buf);
}
