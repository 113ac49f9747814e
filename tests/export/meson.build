# Exports from real runs of the bundled car: plot files, compare, report, tyre plots, the
# adapter's markers through the view transform, and the CLI's answers to bad input.
export_pdfinfo = find_program('pdfinfo', required: false)
export_xmllint = find_program('xmllint', required: false)
export_fontconfig_dep = dependency('fontconfig')

# Reads a PNG back with cairo and prints its width and height (for the shell tests).
export_png_size = executable('export-png-size', 'export-png-size.c',
  dependencies: [cairo_dep],
)

export_env = mmm_test_env
export_env.set('MMM_EXPORT_PNG_SIZE', export_png_size.full_path())
export_env.set('MMM_PDFINFO', export_pdfinfo.found() ? export_pdfinfo.full_path() : '')
export_env.set('MMM_XMLLINT', export_xmllint.found() ? export_xmllint.full_path() : '')
export_env.set('MMM_EXPORT_OUT_DIR', meson.current_build_dir())
export_env.set('LANG', 'C.UTF-8')

test('export-adapt', executable('test-export-adapt', 'test-export-adapt.c',
    dependencies: [mmm_adapt_dep, export_fontconfig_dep], include_directories: mmm_test_inc),
  env: export_env, suite: 'unit', timeout: 120)

test('results-csv', executable('test-results-csv', 'test-results-csv.c',
    dependencies: [mmm_adapt_dep], include_directories: mmm_test_inc),
  suite: 'unit')

foreach t : ['export-run', 'export-compare', 'export-report', 'export-tyre', 'export-errors']
  test(t, find_program('bash'), args: [files('test-' + t + '.sh')], env: export_env,
    depends: [mmm_cli, export_png_size], suite: 'golden', timeout: 180)
endforeach
