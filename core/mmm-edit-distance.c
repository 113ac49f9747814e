/* Levenshtein distance with one row of the table (names are short). */
#include "mmm-edit-distance.h"

#include <ctype.h>
#include <string.h>

size_t
mmm_edit_distance (const char *a, const char *b)
{
  enum
  {
    MAX = 64
  };
  size_t la = strlen (a), lb = strlen (b);
  if (la >= MAX || lb >= MAX)
    return (size_t)-1;
  size_t row[MAX + 1];
  for (size_t j = 0; j <= lb; j++)
    row[j] = j;
  for (size_t i = 1; i <= la; i++)
    {
      size_t diagonal = row[0];
      row[0] = i;
      for (size_t j = 1; j <= lb; j++)
        {
          size_t above = row[j];
          size_t cost
              = tolower ((unsigned char)a[i - 1]) == tolower ((unsigned char)b[j - 1]) ? 0 : 1;
          size_t best = diagonal + cost;
          if (row[j] + 1 < best)
            best = row[j] + 1;
          if (row[j - 1] + 1 < best)
            best = row[j - 1] + 1;
          row[j] = best;
          diagonal = above;
        }
    }
  return row[lb];
}
