/* mmm-cli study (cli-study.c): private to src/cli. The runner it drives
 * (variants on a thread pool, study.csv, plots) is src/adapt's mmm-study-runner.h. */
#pragma once

#include "mmm-study-runner.h"
