/* The straight-line trim (MODEL.md §10, §11): the steer input δ and body slip
 * β at which the vehicle runs straight, Ay = 0 and N = 0 together, and the
 * pull: N at δ = β = 0. A symmetric car trims at (0, 0) with no pull; a
 * sidecar needs some steer and slip to run straight. */
#pragma once

#include <stdbool.h>

#include "mmm-solver.h"

typedef struct
{
  bool available;
  const char *reason;  /* static English text when not available */
  double delta_deg;    /* steer input at the trim */
  double beta_deg;     /* body slip at the trim */
  double ay_mps2;      /* residual Ay (|.| small) */
  double n_nm;         /* residual N */
  int newton_steps;    /* 2-D Newton steps taken */
  MmmPoint point;      /* the solve at the trim */
  bool pull_available; /* the solve at δ = β = 0 converged */
  double pull_n_nm;    /* N at δ = β = 0: > 0 pulls left */
  double pull_ay_mps2; /* Ay there */
  MmmPoint pull_point;
} MmmSidecarTrim;

/* Finds the trim by a damped 2-D Newton iteration on (Ay, N) over (δ, β)
 * from (0, 0), with Jacobians from central differences of fresh solves.
 * Always fills *trim (available false and a reason when it fails). Works for
 * any vehicle model. */
void mmm_sidecar_trim_solve (const MmmSolver *solver, MmmSidecarTrim *trim);
