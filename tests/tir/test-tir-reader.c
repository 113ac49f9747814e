/* The .tir reader against good files, every error class, and corrupted input. */
#include <locale.h>
#include <stdint.h>
#include <string.h>

#include "mmm-test.h"
#include "mmm-tir.h"

/* A minimal valid MF6.1 file: the required keys and little else. */
static const char mmm_minimal_tir[] = "[MDI_HEADER]\n"
                                      "FILE_TYPE = 'tir'\n"
                                      "[UNITS]\n"
                                      "LENGTH = 'meter'\n"
                                      "FORCE = 'newton'\n"
                                      "ANGLE = 'radians'\n"
                                      "MASS = 'kg'\n"
                                      "TIME = 'second'\n"
                                      "[MODEL]\n"
                                      "FITTYP = 61 $Magic Formula 6.1\n"
                                      "[DIMENSION]\n"
                                      "UNLOADED_RADIUS = 0.2\n"
                                      "[OPERATING_CONDITIONS]\n"
                                      "NOMPRES = 83000\n"
                                      "[INERTIA]\n"
                                      "MASS = 4.5\n"
                                      "[VERTICAL]\n"
                                      "FNOMIN = 700\n"
                                      "[LONGITUDINAL_COEFFICIENTS]\n"
                                      "PCX1 = 1.6\n"
                                      "PDX1 = 1.7\n"
                                      "PKX1 = 40\n"
                                      "[LATERAL_COEFFICIENTS]\n"
                                      "PCY1 = 1.4\n"
                                      "PDY1 = 1.6\n"
                                      "PKY1 = -30\n"
                                      "PKY2 = 1.5\n"
                                      "[ALIGNING_COEFFICIENTS]\n"
                                      "QBZ1 = 8\n"
                                      "QCZ1 = 1.2\n"
                                      "QDZ1 = 0.08\n";

static MmmStatus
mmm_test_parse (const char *text, MmmTirParams *params, MmmError *error)
{
  return mmm_tir_parse (text, strlen (text), "test.tir", params, error);
}

/* Replaces the first occurrence of `from` in the minimal file by `to`. */
static MmmStatus
mmm_test_parse_edited (const char *from, const char *to, MmmTirParams *params, MmmError *error)
{
  static char buf[8192];
  const char *at = strstr (mmm_minimal_tir, from);
  if (at == NULL)
    {
      fprintf (stderr, "test bug: '%s' not in the minimal file\n", from);
      exit (1);
    }
  size_t head = (size_t)(at - mmm_minimal_tir);
  snprintf (buf, sizeof buf, "%.*s%s%s", (int)head, mmm_minimal_tir, to, at + strlen (from));
  return mmm_test_parse (buf, params, error);
}

static int
mmm_test_line_of (const char *text, const char *needle)
{
  const char *at = strstr (text, needle);
  int line = 1;
  for (const char *c = text; c < at; c++)
    line += *c == '\n';
  return line;
}

static void
mmm_test_minimal (void)
{
  MmmTirParams p;
  MmmError e;
  MMM_CHECK (mmm_test_parse (mmm_minimal_tir, &p, &e) == MMM_OK);
  MMM_CHECK (p.fittyp == 61);
  MMM_CHECK (p.tyre_side == MMM_TYRE_SIDE_LEFT);
  MMM_CHECK (p.UNLOADED_RADIUS == 0.2);
  MMM_CHECK (p.MASS == 4.5); /* [INERTIA] MASS, not the [UNITS] one */
  MMM_CHECK (p.PKY1 == -30);
  /* Scaling factors default to 1, coefficients to 0, INFLPRES to NOMPRES. */
  MMM_CHECK (p.LMUY == 1.0 && p.defaulted[MMM_TIR_KEY_LMUY]);
  MMM_CHECK (p.LMUV == 0.0);
  MMM_CHECK (p.PDY2 == 0.0 && p.defaulted[MMM_TIR_KEY_PDY2]);
  MMM_CHECK (p.INFLPRES == 83000 && p.defaulted[MMM_TIR_KEY_INFLPRES]);
  MMM_CHECK (!p.defaulted[MMM_TIR_KEY_PDY1]);
  int expected_defaults = 0;
  for (int i = 0; i < MMM_TIR_KEY_COUNT; i++)
    expected_defaults += p.defaulted[i];
  MMM_CHECK (p.n_defaulted == expected_defaults && p.n_defaulted > 200);
  MMM_CHECK (strcmp (mmm_tir_key_info (MMM_TIR_KEY_PDY1)->name, "PDY1") == 0);
  MMM_CHECK (mmm_tir_key_info (MMM_TIR_KEY_COUNT) == NULL);
}

static void
mmm_test_syntax_variants (void)
{
  MmmTirParams p;
  MmmError e;
  /* CRLF, tabs, lone CR, comments with '!', trailing comments, quoted values with '$',
   * a [SHAPE] table, a {} block, an unknown key, LFZ0 spelt with a zero, a blank value. */
  const char *text = "! a comment line\r\n"
                     "$ another\r\n"
                     "[MODEL]\r\n"
                     "FITTYP\t=\t61\t$ version\r\n"
                     "TYRESIDE = 'Right'\r\n"
                     "PROPERTY_FILE_FORMAT = 'USER $not a comment'\r"
                     "[DIMENSION]\n"
                     "UNLOADED_RADIUS = 2.0D-1\n"
                     "[SHAPE]\n"
                     "{radial width}\n"
                     " 1.0    0.0\n"
                     " 1.0    0.4\n"
                     "[OPERATING_CONDITIONS]\n"
                     "NOMPRES = 83000\n"
                     "INFLPRES =\n"
                     "{ a block\n"
                     "  that spans lines }\n"
                     "[VERTICAL]\n"
                     "FNOMIN = 700\n"
                     "SOME_VENDOR_KEY = 12\n"
                     "[SCALING_COEFFICIENTS]\n"
                     "LFZ0 = 0.9\n"
                     "[LONGITUDINAL_COEFFICIENTS]\n"
                     "PCX1 = 1.6\nPDX1 = 1.7\nPKX1 = 40\n"
                     "[LATERAL_COEFFICIENTS]\n"
                     "pcy1 = 1.4\nPDY1 = +1.6e0\nPKY1 = -30\nPKY2 = 1.5\n"
                     "[ALIGNING_COEFFICIENTS]\n"
                     "QBZ1 = 8\nQCZ1 = 1.2\nQDZ1 = .08\n";
  MmmStatus s = mmm_test_parse (text, &p, &e);
  char msg[2048];
  MMM_CHECK_MSG (s == MMM_OK, "%s", mmm_error_format (&e, msg, sizeof msg));
  MMM_CHECK (p.tyre_side == MMM_TYRE_SIDE_RIGHT);
  MMM_CHECK (p.UNLOADED_RADIUS == 0.2);
  MMM_CHECK (p.LFZO == 0.9 && !p.defaulted[MMM_TIR_KEY_LFZO]);
  MMM_CHECK (p.PCY1 == 1.4);
  MMM_CHECK (p.QDZ1 == 0.08);
  MMM_CHECK (p.INFLPRES == 83000); /* blank means absent */
  MMM_CHECK (p.n_unknown_keys == 1);
  MMM_CHECK (strcmp (p.unknown_keys, "SOME_VENDOR_KEY") == 0);
}

typedef struct
{
  const char *from, *to;
  MmmStatus status;
  const char *field;
  const char *line_of; /* text on the expected line, NULL for line 0 */
  const char *message_part;
} MmmReaderErrorCase;

static void
mmm_test_errors (void)
{
  static const MmmReaderErrorCase cases[] = {
    { "FITTYP = 61 $Magic Formula 6.1\n", "", MMM_ERROR_MISSING, "FITTYP", NULL, "FITTYP = 61" },
    { "FITTYP = 61", "FITTYP = 52", MMM_ERROR_UNSUPPORTED, "FITTYP", "FITTYP", "FITTYP 52" },
    { "FITTYP = 61", "FITTYP = 6.1", MMM_ERROR_TYPE, "FITTYP", "FITTYP", "integer" },
    { "PDY1 = 1.6", "PDY1 = 1.6x", MMM_ERROR_TYPE, "PDY1", "PDY1", "not a number" },
    { "PDY1 = 1.6", "PDY1 = nan", MMM_ERROR_TYPE, "PDY1", "PDY1", "not a number" },
    { "PDY1 = 1.6", "PDY1 = 'x'", MMM_ERROR_TYPE, "PDY1", "PDY1", "not a number" },
    { "PDY1 = 1.6", "PDY1 = 1.6\nPDY1 = 1.7", MMM_ERROR_DUPLICATE, "PDY1", "PDY1 = 1.7", "line" },
    { "PDY1 = 1.6\n", "", MMM_ERROR_MISSING, "PDY1", NULL, "LATERAL_COEFFICIENTS" },
    { "PDY1 = 1.6", "PDY1 =", MMM_ERROR_MISSING, "PDY1", "PDY1 =", "no value" },
    { "PDY1 = 1.6\nPKY1 = -30\n", "", MMM_ERROR_MISSING, "PDY1", NULL,
      "2 required keys missing: PDY1, PKY1" },
    { "PCX1 = 1.6", "PCX1 = 1.6\n[SCALING_COEFFICIENTS]\nLMUY = 0", MMM_ERROR_RANGE, "LMUY",
      "LMUY = 0", "greater than zero" },
    { "LENGTH = 'meter'", "LENGTH = 'mm'", MMM_ERROR_UNSUPPORTED, "LENGTH", "LENGTH", "'mm'" },
    { "ANGLE = 'radians'", "ANGLE = 'deg'", MMM_ERROR_UNSUPPORTED, "ANGLE", "ANGLE", "SI" },
    { "FNOMIN = 700", "FNOMIN = -700", MMM_ERROR_RANGE, "FNOMIN", "FNOMIN", "greater than zero" },
    { "[VERTICAL]", "[VERTICAL", MMM_ERROR_SYNTAX, "", "[VERTICAL", "']'" },
    { "QBZ1 = 8", "QBZ1 8", MMM_ERROR_SYNTAX, "", "QBZ1 8", "KEY = VALUE" },
    { "FILE_TYPE = 'tir'", "FILE_TYPE = 'tir", MMM_ERROR_SYNTAX, "FILE_TYPE", "FILE_TYPE",
      "quote" },
    { "QBZ1 = 8", "QB-Z1 = 8", MMM_ERROR_SYNTAX, "", "QB-Z1", "character" },
    { "[ALIGNING_COEFFICIENTS]", "[ALIGNING_COEFFICIENTS]\n{ never closed", MMM_ERROR_SYNTAX, "",
      NULL, "block" },
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
    {
      const MmmReaderErrorCase *c = &cases[i];
      MmmTirParams p;
      MmmError e;
      memset (&p, 0xab, sizeof p);
      MmmStatus s = mmm_test_parse_edited (c->from, c->to, &p, &e);
      char msg[2048];
      mmm_error_format (&e, msg, sizeof msg);
      MMM_CHECK_MSG (s == c->status, "case %zu: status %d (%s)", i, s, msg);
      MMM_CHECK_MSG (e.status == s, "case %zu", i);
      MMM_CHECK_MSG (strcmp (e.file, "test.tir") == 0, "case %zu: file '%s'", i, e.file);
      MMM_CHECK_MSG (strcmp (e.field, c->field) == 0, "case %zu: field '%s' in %s", i, e.field,
                     msg);
      MMM_CHECK_MSG (strstr (e.message, c->message_part) != NULL, "case %zu: %s", i, msg);
      if (c->line_of != NULL && strcmp (c->from, "[ALIGNING_COEFFICIENTS]") != 0)
        {
          char edited[8192];
          const char *at = strstr (mmm_minimal_tir, c->from);
          snprintf (edited, sizeof edited, "%.*s%s%s", (int)(at - mmm_minimal_tir), mmm_minimal_tir,
                    c->to, at + strlen (c->from));
          int line = mmm_test_line_of (edited, c->line_of);
          MMM_CHECK_MSG (e.line == line, "case %zu: line %d, expected %d (%s)", i, e.line, line,
                         msg);
        }
      /* Nothing half-loaded. */
      static const MmmTirParams zero;
      MMM_CHECK_MSG (memcmp (&p, &zero, sizeof p) == 0, "case %zu: params not zeroed", i);
    }
}

static void
mmm_test_missing_file (void)
{
  MmmTirParams p;
  MmmError e;
  MMM_CHECK (mmm_tir_load_file ("/nonexistent/x.tir", &p, &e) == MMM_ERROR_IO);
  MMM_CHECK (strcmp (e.file, "/nonexistent/x.tir") == 0);
  MMM_CHECK (strstr (e.message, "No such file") != NULL);
}

static void
mmm_test_nul_byte (void)
{
  char text[sizeof mmm_minimal_tir];
  memcpy (text, mmm_minimal_tir, sizeof text);
  text[40] = '\0';
  MmmTirParams p;
  MmmError e;
  MMM_CHECK (mmm_tir_parse (text, sizeof text - 1, "bin.tir", &p, &e) == MMM_ERROR_SYNTAX);
  MMM_CHECK (strstr (e.message, "NUL") != NULL);
}

static int
mmm_test_params_finite (const MmmTirParams *p)
{
  for (int i = 0; i < MMM_TIR_KEY_COUNT; i++)
    if (!isfinite (mmm_tir_params_get (p, i)))
      return 0;
  return 1;
}

/* A deterministic generator so failures reproduce. */
static uint32_t
mmm_test_random (uint32_t *state)
{
  *state = *state * 1664525u + 1013904223u;
  return *state >> 8;
}

/* Truncations at many points and random corruption of a real file: every
 * outcome is OK with finite values or an error with a message and a mark. */
static void
mmm_test_fuzz (const char *text, size_t length, const char *label)
{
  char *buf = malloc (length + 1);
  int ok = 0, failed = 0;
  size_t step = length / 400 + 1;
  for (size_t cut = 0; cut <= length; cut += step)
    {
      MmmTirParams p;
      MmmError e;
      MmmStatus s = mmm_tir_parse (text, cut, label, &p, &e);
      if (s == MMM_OK)
        {
          ok++;
          MMM_CHECK (mmm_test_params_finite (&p));
        }
      else
        {
          failed++;
          MMM_CHECK (e.message[0] != '\0');
        }
    }
  uint32_t state = 12345;
  static const char junk[] = { '\0', '\n', '\r', '=', '$', '!', '[', ']', '{',
                               '}',  '\'', 'x',  '9', '.', '-', 'e', ' ', (char)0xff };
  for (int round = 0; round < 3000; round++)
    {
      memcpy (buf, text, length);
      int edits = 1 + (int)(mmm_test_random (&state) % 4);
      for (int k = 0; k < edits; k++)
        buf[mmm_test_random (&state) % length] = junk[mmm_test_random (&state) % sizeof junk];
      MmmTirParams p;
      MmmError e;
      MmmStatus s = mmm_tir_parse (buf, length, label, &p, &e);
      if (s == MMM_OK)
        {
          ok++;
          MMM_CHECK (mmm_test_params_finite (&p));
        }
      else
        {
          failed++;
          MMM_CHECK (e.message[0] != '\0');
          MMM_CHECK (e.line >= 0);
        }
    }
  MMM_CHECK (ok > 0 && failed > 0);
  free (buf);
}

static char *
mmm_test_read_file (const char *path, size_t *length)
{
  FILE *f = fopen (path, "rb");
  if (f == NULL)
    return NULL;
  fseek (f, 0, SEEK_END);
  long n = ftell (f);
  fseek (f, 0, SEEK_SET);
  char *text = malloc ((size_t)n + 1);
  *length = fread (text, 1, (size_t)n, f);
  text[*length] = '\0';
  fclose (f);
  return text;
}

/* The shared MFeval example files: a few values as printed in them. */
static void
mmm_test_reference_files (void)
{
  const char *dir = getenv ("MMM_TIR_REFERENCE_DIR");
  char path[2048];
  MmmTirParams p;
  MmmError e;
  char msg[2048];
  if (dir == NULL)
    {
      printf ("reference folder not set (MMM_TIR_REFERENCE_DIR): skipping the shared files\n");
      return;
    }
  snprintf (path, sizeof path, "%s/MagicFormula61_Parameters.tir", dir);
  MmmStatus s = mmm_tir_load_file (path, &p, &e);
  if (s == MMM_ERROR_IO)
    {
      printf ("%s absent: skipping the shared files\n", path);
      return;
    }
  MMM_CHECK_MSG (s == MMM_OK, "%s", mmm_error_format (&e, msg, sizeof msg));
  MMM_CHECK (p.fittyp == 61 && p.tyre_side == MMM_TYRE_SIDE_RIGHT);
  MMM_CHECK (p.FNOMIN == 6752 && p.NOMPRES == 260000 && p.UNLOADED_RADIUS == 0.3943);
  MMM_CHECK (p.MASS == 17.451 && p.PKY1 == -28.3155 && p.QSY4 == 4e-05 && p.PHYP4 == -4);
  MMM_CHECK (p.CAMMIN == -0.0873 && p.FZMAX == 18000);
  MMM_CHECK (!p.defaulted[MMM_TIR_KEY_RVY6] && p.n_unknown_keys == 0);

  size_t length = 0;
  char *text = mmm_test_read_file (path, &length);
  MMM_CHECK (text != NULL && length > 0);
  if (text != NULL && length > 0)
    mmm_test_fuzz (text, length, "MagicFormula61_Parameters.tir");
  free (text);

  snprintf (path, sizeof path, "%s/FSAE_Defaults.tir", dir);
  s = mmm_tir_load_file (path, &p, &e);
  MMM_CHECK_MSG (s == MMM_OK, "%s", mmm_error_format (&e, msg, sizeof msg));
  MMM_CHECK (p.tyre_side == MMM_TYRE_SIDE_LEFT && p.FNOMIN == 1000 && p.NOMPRES == 85000);
  MMM_CHECK (p.UNLOADED_RADIUS == 0.26 && p.PDY1 == 3);
}

/* The GUI runs with the user's LC_NUMERIC; a decimal comma locale must not
 * change how "0.2" in a .tir file reads. */
static void
mmm_test_locale_independent (void)
{
  static const char *comma_locales[]
      = { "nl_NL.UTF-8", "de_DE.UTF-8", "fr_FR.UTF-8", "th_TH.UTF-8" };
  const char *found = NULL;
  for (size_t i = 0; i < sizeof comma_locales / sizeof comma_locales[0] && !found; i++)
    if (setlocale (LC_NUMERIC, comma_locales[i]) != NULL)
      found = comma_locales[i];
  if (found == NULL)
    {
      printf ("no nl/de/fr locale installed: locale independence checked only in C\n");
      return;
    }
  MmmTirParams p;
  MmmError e;
  MMM_CHECK (mmm_test_parse (mmm_minimal_tir, &p, &e) == MMM_OK);
  MMM_CHECK_MSG (p.UNLOADED_RADIUS == 0.2 && p.QDZ1 == 0.08, "under %s", found);
  setlocale (LC_NUMERIC, "C");
}

int
main (void)
{
  mmm_test_locale_independent ();
  mmm_test_minimal ();
  mmm_test_syntax_variants ();
  mmm_test_errors ();
  mmm_test_missing_file ();
  mmm_test_nul_byte ();
  mmm_test_fuzz (mmm_minimal_tir, strlen (mmm_minimal_tir), "minimal.tir");
  mmm_test_reference_files ();
  return mmm_test_finish ();
}
