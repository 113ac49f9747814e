/* Reading a study file (mmm-study.h, docs/study-format.md) with libyaml's
 * document loader: a study is small, so the whole tree is loaded and walked,
 * each node's mark giving the line of any error. */
#include "mmm-study.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

#include "mmm-edit-distance.h"
#include "mmm-file.h"
#include "mmm-grid.h"
#include "mmm-setup-path.h"
#include "mmm-setup-schema.h"
#include "mmm-setup-yaml.h"

#define MMM_STUDY_MAX_FILE_BYTES (1024L * 1024)

typedef struct
{
  yaml_document_t doc;
  const char *name; /* file name for messages */
  const char *base_dir;
  MmmStudy *study;
  MmmError *error;
} MmmStudyReader;

static MmmStatus mmm_study_fail (MmmStudyReader *r, MmmStatus status, const yaml_node_t *node,
                                 const char *field, const char *format, ...)
    __attribute__ ((format (printf, 5, 6)));

static MmmStatus
mmm_study_fail (MmmStudyReader *r, MmmStatus status, const yaml_node_t *node, const char *field,
                const char *format, ...)
{
  char message[MMM_ERROR_MESSAGE_MAX];
  va_list args;
  va_start (args, format);
  vsnprintf (message, sizeof message, format, args);
  va_end (args);
  int line = node != NULL ? (int)node->start_mark.line + 1 : 0;
  int column = node != NULL ? (int)node->start_mark.column + 1 : 0;
  return mmm_error_set (r->error, status, r->name, line, column, field, "%s", message);
}

static const char *
mmm_study_scalar (const yaml_node_t *node)
{
  return node != NULL && node->type == YAML_SCALAR_NODE ? (const char *)node->data.scalar.value
                                                        : NULL;
}

static bool
mmm_study_plain (const yaml_node_t *node)
{
  return node != NULL && node->type == YAML_SCALAR_NODE
         && node->data.scalar.style == YAML_PLAIN_SCALAR_STYLE;
}

static MmmStatus
mmm_study_number (MmmStudyReader *r, const yaml_node_t *node, const char *field, double *value)
{
  const char *text = mmm_study_scalar (node);
  if (text == NULL || !mmm_study_plain (node) || !mmm_setup_parse_number (text, value)
      || !isfinite (*value))
    return mmm_study_fail (r, MMM_ERROR_TYPE, node, field, "expected a number, found %s",
                           text != NULL ? text : "a list or mapping");
  return MMM_OK;
}

/* The key names a mapping may hold; anything else is an error with the
   closest name suggested. */
static MmmStatus
mmm_study_check_keys (MmmStudyReader *r, const yaml_node_t *map, const char *where,
                      const char *const *names)
{
  for (yaml_node_pair_t *p = map->data.mapping.pairs.start; p < map->data.mapping.pairs.top; p++)
    {
      yaml_node_t *key = yaml_document_get_node (&r->doc, p->key);
      const char *name = mmm_study_scalar (key);
      if (name == NULL)
        return mmm_study_fail (r, MMM_ERROR_TYPE, key, where, "expected a key name");
      const char *best = NULL;
      size_t best_distance = (size_t)-1;
      bool known = false;
      for (const char *const *n = names; *n != NULL; n++)
        {
          known = known || strcmp (*n, name) == 0;
          size_t d = mmm_edit_distance (name, *n);
          if (d < best_distance)
            best_distance = d, best = *n;
        }
      for (yaml_node_pair_t *q = map->data.mapping.pairs.start; q < p && known; q++)
        if (strcmp (mmm_study_scalar (yaml_document_get_node (&r->doc, q->key)), name) == 0)
          return mmm_study_fail (r, MMM_ERROR_DUPLICATE, key, where, "duplicate key '%s'", name);
      if (known)
        continue;
      if (best != NULL && best_distance <= 3)
        return mmm_study_fail (r, MMM_ERROR_UNKNOWN_KEY, key, where,
                               "unknown key '%s': did you mean '%s'?", name, best);
      return mmm_study_fail (r, MMM_ERROR_UNKNOWN_KEY, key, where, "unknown key '%s'", name);
    }
  return MMM_OK;
}

static yaml_node_t *
mmm_study_get (MmmStudyReader *r, const yaml_node_t *map, const char *name)
{
  for (yaml_node_pair_t *p = map->data.mapping.pairs.start; p < map->data.mapping.pairs.top; p++)
    {
      const char *key = mmm_study_scalar (yaml_document_get_node (&r->doc, p->key));
      if (key != NULL && strcmp (key, name) == 0)
        return yaml_document_get_node (&r->doc, p->value);
    }
  return NULL;
}

static MmmStatus
mmm_study_values (MmmStudyReader *r, const yaml_node_t *node, const char *field,
                  MmmStudyParameter *param)
{
  if (node->type != YAML_SEQUENCE_NODE)
    return mmm_study_fail (r, MMM_ERROR_TYPE, node, field,
                           "expected a list of numbers [a, b, ...]");
  int n = (int)(node->data.sequence.items.top - node->data.sequence.items.start);
  if (n == 0)
    return mmm_study_fail (r, MMM_ERROR_RANGE, node, field, "the list of values is empty");
  if (n > MMM_STUDY_MAX_VARIANTS)
    return mmm_study_fail (r, MMM_ERROR_RANGE, node, field, "more than %d values",
                           MMM_STUDY_MAX_VARIANTS);
  param->values = calloc ((size_t)n, sizeof *param->values);
  if (param->values == NULL)
    return mmm_study_fail (r, MMM_ERROR_NOMEM, node, field, "out of memory");
  for (int i = 0; i < n; i++)
    {
      MmmStatus status = mmm_study_number (
          r, yaml_document_get_node (&r->doc, node->data.sequence.items.start[i]), field,
          &param->values[i]);
      if (status != MMM_OK)
        return status;
      param->n_values = i + 1;
    }
  return MMM_OK;
}

static MmmStatus
mmm_study_range (MmmStudyReader *r, const yaml_node_t *node, const char *field,
                 MmmStudyParameter *param)
{
  static const char *const keys[] = { "min", "step", "max", NULL };
  if (node->type != YAML_MAPPING_NODE)
    return mmm_study_fail (r, MMM_ERROR_TYPE, node, field, "expected {min: A, step: S, max: B}");
  MmmStatus status = mmm_study_check_keys (r, node, field, keys);
  double v[3];
  for (int i = 0; i < 3 && status == MMM_OK; i++)
    {
      yaml_node_t *x = mmm_study_get (r, node, keys[i]);
      if (x == NULL)
        return mmm_study_fail (r, MMM_ERROR_MISSING, node, field, "the range needs '%s'", keys[i]);
      status = mmm_study_number (r, x, field, &v[i]);
    }
  if (status != MMM_OK)
    return status;
  if (!(v[1] > 0))
    return mmm_study_fail (r, MMM_ERROR_RANGE, node, field,
                           "empty range: step must be greater than 0 (is %g)", v[1]);
  if (!(v[2] >= v[0]))
    return mmm_study_fail (r, MMM_ERROR_RANGE, node, field,
                           "empty range: max (%g) is below min (%g)", v[2], v[0]);
  int n = mmm_grid_axis_count (v[0], v[1], v[2]);
  if (n < 1 || n > MMM_STUDY_MAX_VARIANTS)
    return mmm_study_fail (r, MMM_ERROR_RANGE, node, field,
                           "the range has more than %d values: check the step",
                           MMM_STUDY_MAX_VARIANTS);
  param->values = calloc ((size_t)n, sizeof *param->values);
  if (param->values == NULL)
    return mmm_study_fail (r, MMM_ERROR_NOMEM, node, field, "out of memory");
  /* min + i step, not a running sum: 40:2.5:55 hits 45 exactly. */
  for (int i = 0; i < n; i++)
    param->values[i] = v[0] + i * v[1];
  param->n_values = n;
  return MMM_OK;
}

static MmmStatus
mmm_study_parameter (MmmStudyReader *r, const yaml_node_t *node, const char *field,
                     MmmStudyParameter *param)
{
  static const char *const keys[] = { "path", "label", "values", "range", "offset", NULL };
  if (node->type != YAML_MAPPING_NODE)
    return mmm_study_fail (r, MMM_ERROR_TYPE, node, field,
                           "expected a mapping {path: ..., values: [...] or range: {...}}");
  MmmStatus status = mmm_study_check_keys (r, node, field, keys);
  if (status != MMM_OK)
    return status;
  param->line = (int)node->start_mark.line + 1;
  yaml_node_t *path = mmm_study_get (r, node, "path");
  const char *text = mmm_study_scalar (path);
  if (text == NULL)
    return mmm_study_fail (r, MMM_ERROR_MISSING, path != NULL ? path : node, field,
                           "a parameter needs its 'path' (a setup key path or derived.*)");
  if (strlen (text) >= sizeof param->path)
    return mmm_study_fail (r, MMM_ERROR_RANGE, path, field, "path too long");
  snprintf (param->path, sizeof param->path, "%s", text);
  /* Checked against the base setup now, so the error names this line. */
  MmmError path_error;
  mmm_error_clear (&path_error);
  if (mmm_setup_get_by_path (&r->study->base, param->path, &param->base, &path_error) != MMM_OK)
    return mmm_study_fail (r, path_error.status, path, field, "%s", path_error.message);

  yaml_node_t *label = mmm_study_get (r, node, "label");
  const char *unit = mmm_setup_path_unit (param->path);
  if (label != NULL && mmm_study_scalar (label) != NULL)
    snprintf (param->label, sizeof param->label, "%s", mmm_study_scalar (label));
  else
    snprintf (param->label, sizeof param->label, "%.100s%s%.20s%s", param->path,
              unit[0] ? " (" : "", unit[0] == ' ' ? unit + 1 : unit, unit[0] ? ")" : "");
  yaml_node_t *offset = mmm_study_get (r, node, "offset");
  if (offset != NULL)
    {
      const char *o = mmm_study_scalar (offset);
      if (o == NULL || (strcmp (o, "true") != 0 && strcmp (o, "false") != 0))
        return mmm_study_fail (r, MMM_ERROR_TYPE, offset, field, "expected true or false");
      param->offset = strcmp (o, "true") == 0;
    }
  yaml_node_t *values = mmm_study_get (r, node, "values");
  yaml_node_t *range = mmm_study_get (r, node, "range");
  if ((values == NULL) == (range == NULL))
    return mmm_study_fail (r, MMM_ERROR_MISSING, node, field,
                           "give the parameter either 'values: [...]' or 'range: {min, step, "
                           "max}'");
  return values != NULL ? mmm_study_values (r, values, field, param)
                        : mmm_study_range (r, range, field, param);
}

static MmmStatus
mmm_study_parameters (MmmStudyReader *r, const yaml_node_t *node, const char *prefix,
                      MmmStudySweep *sweep)
{
  char field[MMM_ERROR_FIELD_MAX];
  snprintf (field, sizeof field, "%sparameters", prefix);
  if (node->type != YAML_SEQUENCE_NODE)
    return mmm_study_fail (r, MMM_ERROR_TYPE, node, field, "expected a list of parameters");
  int n = (int)(node->data.sequence.items.top - node->data.sequence.items.start);
  if (n < 1 || n > MMM_STUDY_MAX_PARAMETERS)
    return mmm_study_fail (r, MMM_ERROR_RANGE, node, field,
                           "a sweep has 1 or 2 parameters (this one has %d): for more, list "
                           "one-at-a-time sweeps under 'sweeps:'",
                           n);
  sweep->line = (int)node->start_mark.line + 1;
  for (int i = 0; i < n; i++)
    {
      snprintf (field, sizeof field, "%sparameters[%d]", prefix, i);
      MmmStatus status = mmm_study_parameter (
          r, yaml_document_get_node (&r->doc, node->data.sequence.items.start[i]), field,
          &sweep->parameters[i]);
      sweep->n_parameters = i + 1;
      if (status != MMM_OK)
        return status;
    }
  if (mmm_study_sweep_variants (sweep) > MMM_STUDY_MAX_VARIANTS)
    return mmm_study_fail (r, MMM_ERROR_RANGE, node, field, "more than %d variants",
                           MMM_STUDY_MAX_VARIANTS);
  return MMM_OK;
}

static MmmStatus
mmm_study_sweeps (MmmStudyReader *r, const yaml_node_t *node)
{
  static const char *const keys[] = { "name", "parameters", NULL };
  if (node->type != YAML_SEQUENCE_NODE)
    return mmm_study_fail (r, MMM_ERROR_TYPE, node, "sweeps", "expected a list of sweeps");
  int n = (int)(node->data.sequence.items.top - node->data.sequence.items.start);
  if (n < 1 || n > MMM_STUDY_MAX_SWEEPS)
    return mmm_study_fail (r, MMM_ERROR_RANGE, node, "sweeps", "1 to %d sweeps (found %d)",
                           MMM_STUDY_MAX_SWEEPS, n);
  for (int i = 0; i < n; i++)
    {
      yaml_node_t *s = yaml_document_get_node (&r->doc, node->data.sequence.items.start[i]);
      char field[MMM_ERROR_FIELD_MAX];
      snprintf (field, sizeof field, "sweeps[%d]", i);
      if (s->type != YAML_MAPPING_NODE)
        return mmm_study_fail (r, MMM_ERROR_TYPE, s, field,
                               "expected {name: ..., parameters: [...]}");
      MmmStatus status = mmm_study_check_keys (r, s, field, keys);
      if (status != MMM_OK)
        return status;
      MmmStudySweep *sweep = &r->study->sweeps[i];
      r->study->n_sweeps = i + 1;
      const char *name = mmm_study_scalar (mmm_study_get (r, s, "name"));
      if (name == NULL || name[0] == '\0' || strlen (name) >= sizeof sweep->name
          || strspn (name, "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.")
                 != strlen (name)
          || name[0] == '.')
        return mmm_study_fail (r, MMM_ERROR_RANGE, s, field,
                               "each sweep needs a 'name' of letters, digits, '_', '-' or '.' "
                               "(it names the sweep's output folder)");
      for (int j = 0; j < i; j++)
        if (strcmp (r->study->sweeps[j].name, name) == 0)
          return mmm_study_fail (r, MMM_ERROR_DUPLICATE, s, field, "duplicate sweep name '%s'",
                                 name);
      snprintf (sweep->name, sizeof sweep->name, "%s", name);
      yaml_node_t *params = mmm_study_get (r, s, "parameters");
      if (params == NULL)
        return mmm_study_fail (r, MMM_ERROR_MISSING, s, field, "the sweep needs 'parameters'");
      char prefix[MMM_ERROR_FIELD_MAX];
      snprintf (prefix, sizeof prefix, "sweeps[%d].", i);
      status = mmm_study_parameters (r, params, prefix, sweep);
      if (status != MMM_OK)
        return status;
    }
  return MMM_OK;
}

static MmmStatus
mmm_study_kpis (MmmStudyReader *r, const yaml_node_t *node)
{
  if (node->type != YAML_SEQUENCE_NODE)
    return mmm_study_fail (r, MMM_ERROR_TYPE, node, "kpis", "expected a list of KPI names");
  int n = (int)(node->data.sequence.items.top - node->data.sequence.items.start);
  if (n > MMM_STUDY_MAX_KPIS)
    return mmm_study_fail (r, MMM_ERROR_RANGE, node, "kpis", "at most %d KPIs", MMM_STUDY_MAX_KPIS);
  for (int i = 0; i < n; i++)
    {
      yaml_node_t *k = yaml_document_get_node (&r->doc, node->data.sequence.items.start[i]);
      const char *name = mmm_study_scalar (k);
      if (name == NULL || strlen (name) >= sizeof r->study->kpis[0])
        return mmm_study_fail (r, MMM_ERROR_TYPE, k, "kpis", "expected a KPI name");
      snprintf (r->study->kpis[i], sizeof r->study->kpis[i], "%s", name);
      r->study->kpi_lines[i] = (int)k->start_mark.line + 1;
      r->study->n_kpis = i + 1;
    }
  return MMM_OK;
}

/* "set:" overrides, nested mappings flattened into key paths. */
static MmmStatus
mmm_study_overrides (MmmStudyReader *r, const yaml_node_t *node, const char *prefix)
{
  if (node->type != YAML_MAPPING_NODE)
    return mmm_study_fail (r, MMM_ERROR_TYPE, node, prefix[0] ? prefix : "set",
                           "expected a mapping of setup keys and values");
  for (yaml_node_pair_t *p = node->data.mapping.pairs.start; p < node->data.mapping.pairs.top; p++)
    {
      yaml_node_t *key = yaml_document_get_node (&r->doc, p->key);
      yaml_node_t *value = yaml_document_get_node (&r->doc, p->value);
      char path[128];
      const char *name = mmm_study_scalar (key);
      if (name == NULL)
        return mmm_study_fail (r, MMM_ERROR_TYPE, key, "set", "expected a key name");
      snprintf (path, sizeof path, "%s%s%s", prefix, prefix[0] ? "." : "", name);
      if (value->type == YAML_MAPPING_NODE)
        {
          MmmStatus status = mmm_study_overrides (r, value, path);
          if (status != MMM_OK)
            return status;
          continue;
        }
      if (r->study->n_overrides >= MMM_STUDY_MAX_OVERRIDES)
        return mmm_study_fail (r, MMM_ERROR_RANGE, key, "set", "at most %d overrides",
                               MMM_STUDY_MAX_OVERRIDES);
      MmmStudyOverride *o = &r->study->overrides[r->study->n_overrides++];
      snprintf (o->path, sizeof o->path, "%s", path);
      o->line = (int)key->start_mark.line + 1;
      const char *text = mmm_study_scalar (value);
      MmmSimulation *sim = &r->study->base.simulation;
      if (text != NULL && strcmp (text, "auto") == 0)
        {
          o->is_auto = true;
          if (strcmp (path, "simulation.delta_deg") == 0)
            sim->delta_auto = true;
          else if (strcmp (path, "simulation.beta_deg") == 0)
            sim->beta_auto = true;
          else if (strcmp (path, "simulation.relaxation") == 0)
            sim->relaxation_auto = true;
          else
            return mmm_study_fail (r, MMM_ERROR_RANGE, value, path,
                                   "'auto' is for simulation.delta_deg, simulation.beta_deg and "
                                   "simulation.relaxation only");
          continue;
        }
      MmmStatus status = mmm_study_number (r, value, path, &o->value);
      MmmError set_error;
      mmm_error_clear (&set_error);
      if (status == MMM_OK
          && mmm_setup_set_by_path (&r->study->base, path, o->value, &set_error) != MMM_OK)
        return mmm_study_fail (r, set_error.status, key, path, "%s", set_error.message);
      /* A range given explicitly is no longer automatic. */
      if (strncmp (path, "simulation.delta_deg.", 21) == 0)
        sim->delta_auto = false;
      if (strncmp (path, "simulation.beta_deg.", 20) == 0)
        sim->beta_auto = false;
      if (strcmp (path, "simulation.relaxation") == 0)
        sim->relaxation_auto = false;
      if (status != MMM_OK)
        return status;
    }
  return MMM_OK;
}

static MmmStatus
mmm_study_setup (MmmStudyReader *r, const yaml_node_t *node)
{
  const char *file = mmm_study_scalar (node);
  if (file == NULL || file[0] == '\0' || strlen (file) >= sizeof r->study->setup_file)
    return mmm_study_fail (r, MMM_ERROR_TYPE, node, "setup",
                           "expected the base setup's file name (relative to the study)");
  snprintf (r->study->setup_file, sizeof r->study->setup_file, "%s", file);
  char resolved[2200];
  if (file[0] == '/' || r->base_dir == NULL || r->base_dir[0] == '\0')
    snprintf (resolved, sizeof resolved, "%s", file);
  else
    snprintf (resolved, sizeof resolved, "%s/%s", r->base_dir, file);
  MmmError setup_error;
  mmm_error_clear (&setup_error);
  if (mmm_setup_load_file (resolved, &r->study->base, &setup_error) != MMM_OK)
    {
      char detail[MMM_ERROR_MESSAGE_MAX + MMM_ERROR_PATH_MAX];
      mmm_error_format (&setup_error, detail, sizeof detail);
      return mmm_study_fail (r, setup_error.status, node, "setup", "cannot use the base setup: %s",
                             detail);
    }
  return MMM_OK;
}

static MmmStatus
mmm_study_document (MmmStudyReader *r)
{
  static const char *const keys[]
      = { "mmm_study", "name", "setup", "parameters", "sweeps", "kpis", "set", NULL };
  yaml_node_t *root = yaml_document_get_root_node (&r->doc);
  if (root == NULL || root->type != YAML_MAPPING_NODE)
    return mmm_study_fail (r, MMM_ERROR_SYNTAX, root, NULL,
                           "a study is a mapping starting with 'mmm_study: %d'",
                           MMM_STUDY_FORMAT_VERSION);
  MmmStatus status = mmm_study_check_keys (r, root, "", keys);
  if (status != MMM_OK)
    return status;
  yaml_node_t *version = mmm_study_get (r, root, "mmm_study");
  double v;
  if (version == NULL)
    return mmm_study_fail (r, MMM_ERROR_MISSING, root, "mmm_study",
                           "a study starts with 'mmm_study: %d'", MMM_STUDY_FORMAT_VERSION);
  if (mmm_study_number (r, version, "mmm_study", &v) != MMM_OK || v != MMM_STUDY_FORMAT_VERSION)
    return mmm_study_fail (r, MMM_ERROR_UNSUPPORTED, version, "mmm_study",
                           "this mmm reads study format %d", MMM_STUDY_FORMAT_VERSION);
  yaml_node_t *setup = mmm_study_get (r, root, "setup");
  if (setup == NULL)
    return mmm_study_fail (r, MMM_ERROR_MISSING, root, "setup",
                           "required key 'setup' (the base setup file) is missing");
  status = mmm_study_setup (r, setup);
  if (status != MMM_OK)
    return status;
  yaml_node_t *name = mmm_study_get (r, root, "name");
  if (mmm_study_scalar (name) != NULL)
    snprintf (r->study->name, sizeof r->study->name, "%s", mmm_study_scalar (name));
  yaml_node_t *set = mmm_study_get (r, root, "set");
  if (set != NULL && (status = mmm_study_overrides (r, set, "")) != MMM_OK)
    return status;
  /* The base with its overrides must itself be a valid setup. */
  MmmError base_error;
  mmm_error_clear (&base_error);
  if (mmm_setup_validate (&r->study->base, &base_error) != MMM_OK)
    return mmm_study_fail (r, base_error.status, set != NULL ? set : setup, base_error.field,
                           "the base setup with the study's overrides: %s", base_error.message);

  yaml_node_t *params = mmm_study_get (r, root, "parameters");
  yaml_node_t *sweeps = mmm_study_get (r, root, "sweeps");
  if ((params == NULL) == (sweeps == NULL))
    return mmm_study_fail (r, MMM_ERROR_MISSING, root, "parameters",
                           "give either 'parameters:' (one sweep of 1 or 2 parameters) or "
                           "'sweeps:' (one-at-a-time sweeps)");
  if (params != NULL)
    {
      r->study->n_sweeps = 1;
      status = mmm_study_parameters (r, params, "", &r->study->sweeps[0]);
    }
  else
    {
      r->study->one_at_a_time = true;
      status = mmm_study_sweeps (r, sweeps);
    }
  if (status != MMM_OK)
    return status;
  yaml_node_t *kpis = mmm_study_get (r, root, "kpis");
  return kpis != NULL ? mmm_study_kpis (r, kpis) : MMM_OK;
}

static MmmStatus
mmm_study_load_run (void *data)
{
  MmmStudyReader *r = data;
  return mmm_study_document (r);
}

MmmStatus
mmm_study_load_string (const char *text, unsigned long length, const char *name,
                       const char *base_dir, MmmStudy *study, MmmError *error)
{
  memset (study, 0, sizeof *study);
  if (name != NULL)
    {
      snprintf (study->file, sizeof study->file, "%s", name);
      const char *base = strrchr (name, '/');
      base = base != NULL ? base + 1 : name;
      const char *dot = strrchr (base, '.');
      int n = dot != NULL && dot != base ? (int)(dot - base) : (int)strlen (base);
      snprintf (study->name, sizeof study->name, "%.*s", n, base);
    }
  MmmStudyReader r = { .name = name, .base_dir = base_dir, .study = study, .error = error };
  yaml_parser_t parser;
  if (!yaml_parser_initialize (&parser))
    return mmm_error_set (error, MMM_ERROR_NOMEM, name, 0, 0, NULL, "out of memory");
  yaml_parser_set_input_string (&parser, (const unsigned char *)text, length);
  MmmStatus status = MMM_OK;
  if (!yaml_parser_load (&parser, &r.doc))
    {
      status = mmm_error_set (error, MMM_ERROR_SYNTAX, name, (int)parser.problem_mark.line + 1,
                              (int)parser.problem_mark.column + 1, NULL, "%s",
                              parser.problem != NULL ? parser.problem : "invalid YAML");
      yaml_parser_delete (&parser);
      return status;
    }
  yaml_parser_delete (&parser);
  status = mmm_setup_with_c_locale (mmm_study_load_run, &r, error);
  yaml_document_delete (&r.doc);
  if (status != MMM_OK)
    mmm_study_clear (study);
  return status;
}

MmmStatus
mmm_study_load_file (const char *path, MmmStudy *study, MmmError *error)
{
  memset (study, 0, sizeof *study);
  char *text;
  unsigned long n;
  MmmStatus status
      = mmm_file_read_all (path, MMM_STUDY_MAX_FILE_BYTES, "a study file", &text, &n, error);
  if (status != MMM_OK)
    return status;
  char dir[1024];
  const char *slash = strrchr (path, '/');
  snprintf (dir, sizeof dir, "%.*s", slash != NULL ? (int)(slash - path) : 1,
            slash != NULL ? path : ".");
  if (slash == path)
    snprintf (dir, sizeof dir, "/");
  status = mmm_study_load_string (text, n, path, dir, study, error);
  free (text);
  return status;
}
