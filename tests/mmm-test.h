/* A minimal test harness: checks count failures and report where they are,
 * a test program exits 0 when all passed, 1 on any failure, 77 to skip
 * (meson's convention). */
#pragma once

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static int mmm_test_failures;
static int mmm_test_checks;

#define MMM_CHECK(cond)                                                                            \
  do                                                                                               \
    {                                                                                              \
      mmm_test_checks++;                                                                           \
      if (!(cond))                                                                                 \
        {                                                                                          \
          mmm_test_failures++;                                                                     \
          fprintf (stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond);                \
        }                                                                                          \
    }                                                                                              \
  while (0)

#define MMM_CHECK_MSG(cond, ...)                                                                   \
  do                                                                                               \
    {                                                                                              \
      mmm_test_checks++;                                                                           \
      if (!(cond))                                                                                 \
        {                                                                                          \
          mmm_test_failures++;                                                                     \
          fprintf (stderr, "%s:%d: check failed: %s: ", __FILE__, __LINE__, #cond);                \
          fprintf (stderr, __VA_ARGS__);                                                           \
          fputc ('\n', stderr);                                                                    \
        }                                                                                          \
    }                                                                                              \
  while (0)

/* |actual - expected| <= max(abs_tol, rel_tol * |expected|) */
#define MMM_CHECK_CLOSE(actual, expected, rel_tol, abs_tol)                                        \
  do                                                                                               \
    {                                                                                              \
      double mmm_a_ = (actual), mmm_e_ = (expected);                                               \
      double mmm_tol_ = fmax ((abs_tol), (rel_tol)*fabs (mmm_e_));                                 \
      mmm_test_checks++;                                                                           \
      if (!(fabs (mmm_a_ - mmm_e_) <= mmm_tol_))                                                   \
        {                                                                                          \
          mmm_test_failures++;                                                                     \
          fprintf (stderr, "%s:%d: %s = %.17g, expected %.17g (tol %.3g)\n", __FILE__, __LINE__,   \
                   #actual, mmm_a_, mmm_e_, mmm_tol_);                                             \
        }                                                                                          \
    }                                                                                              \
  while (0)

#define MMM_TEST_SKIP(...)                                                                         \
  do                                                                                               \
    {                                                                                              \
      printf ("SKIP: ");                                                                           \
      printf (__VA_ARGS__);                                                                        \
      printf ("\n");                                                                               \
      exit (77);                                                                                   \
    }                                                                                              \
  while (0)

static inline int
mmm_test_finish (void)
{
  printf ("%d checks, %d failed\n", mmm_test_checks, mmm_test_failures);
  return mmm_test_failures == 0 ? 0 : 1;
}
