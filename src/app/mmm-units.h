/* Conversions between the SI values of MmmSetup and the units the panels show
 * (MODEL.md §1: degrees, km/h, kPa, N·m/deg, g, percent; lengths in mm,
 * as chassis drawings give them). */
#pragma once

typedef enum
{
  MMM_UNIT_SI = 0, /* shown as stored */
  MMM_UNIT_DEG_FROM_RAD,
  MMM_UNIT_KMH_FROM_MPS,
  MMM_UNIT_KPA_FROM_PA,
  MMM_UNIT_NM_PER_DEG_FROM_NM_PER_RAD,
  MMM_UNIT_PERCENT_FROM_FRACTION,
  MMM_UNIT_G_FROM_MPS2,
  MMM_UNIT_MM_FROM_M,
} MmmUnit;

/* Standard gravity, m/s², for g on screen. */
#define MMM_UNITS_G 9.80665

double mmm_unit_to_display (MmmUnit unit, double value_si);
double mmm_unit_from_display (MmmUnit unit, double shown_value);
