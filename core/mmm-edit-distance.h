/* Levenshtein distance between two short names, for "did you mean" messages (setup keys,
 * derived parameters, study fields, KPI names). */
#pragma once

#include <stddef.h>

/* The case-insensitive (ASCII) edit distance between a and b (NUL-terminated, borrowed);
 * (size_t)-1 when either is longer than 63 bytes. */
size_t mmm_edit_distance (const char *a, const char *b);
