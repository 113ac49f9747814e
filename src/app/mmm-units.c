#include "mmm-units.h"

#include <math.h>

static double
mmm_unit_factor (MmmUnit unit)
{
  switch (unit)
    {
    case MMM_UNIT_DEG_FROM_RAD: return 180.0 / M_PI;
    case MMM_UNIT_KMH_FROM_MPS: return 3.6;
    case MMM_UNIT_KPA_FROM_PA: return 1e-3;
    case MMM_UNIT_NM_PER_DEG_FROM_NM_PER_RAD: return M_PI / 180.0;
    case MMM_UNIT_PERCENT_FROM_FRACTION: return 100.0;
    case MMM_UNIT_G_FROM_MPS2: return 1.0 / MMM_UNITS_G;
    case MMM_UNIT_MM_FROM_M: return 1e3;
    case MMM_UNIT_SI:
    default: return 1.0;
    }
}

double
mmm_unit_to_display (MmmUnit unit, double value_si)
{
  return value_si * mmm_unit_factor (unit);
}

double
mmm_unit_from_display (MmmUnit unit, double shown_value)
{
  return shown_value / mmm_unit_factor (unit);
}
