/* mmm's GTK-free plotting library: everything public in one include. */
#pragma once

#include "mmm-plot-data.h"
#include "mmm-plot-style.h"
#include "mmm-plot-view.h"
#include "mmm-plot-axes.h"
#include "mmm-plot-mmd.h"
#include "mmm-plot-steady.h"
#include "mmm-plot-curves.h"
#include "mmm-plot-crosshair.h"
#include "mmm-plot-export.h"
#include "mmm-plot-synth.h"
#include "mmm-plot-bench.h"
