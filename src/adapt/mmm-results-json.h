/* kpi.json (docs/output-format.md): every KPI zone, units in the key names; a KPI that is not
 * available is {"available": false, "reason": "..."}, a non-finite number is null. Strings are
 * UTF-8 as they are (JSON allows it), with '"', '\\' and control characters escaped. Written
 * by `mmm-cli run` and by the GUI's export. */
#pragma once

#include <stdio.h>

#include "mmm-results.h"

/* result and everything it points to are borrowed. 0 on success, -1 on a write error
 * (ferror on out; errno set). */
int mmm_results_write_kpi_json (FILE *out, const MmmResultsView *result);
