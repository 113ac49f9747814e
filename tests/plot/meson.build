# Renderers into image surfaces, view transforms and exports: no display needed.
pdfinfo_prog = find_program('pdfinfo', required: false)
xmllint_prog = find_program('xmllint', required: false)
# Only to free fontconfig's caches at exit, so LeakSanitizer sees the plot code's own leaks.
fontconfig_dep = dependency('fontconfig')
# The rendered PNGs stay in the build folder, for people to look at.
mmm_plot_test_env = environment({
  'MMM_PLOT_OUT_DIR': meson.current_build_dir(),
  'MMM_PDFINFO': pdfinfo_prog.found() ? pdfinfo_prog.full_path() : '',
  'MMM_XMLLINT': xmllint_prog.found() ? xmllint_prog.full_path() : '',
  'LANG': 'C.UTF-8',
})

foreach t : ['plot-view', 'plot-mmd', 'plot-steady', 'plot-export']
  test(t, executable('test-' + t, 'test-' + t + '.c',
      dependencies: [mmm_plot_dep, fontconfig_dep], include_directories: mmm_test_inc),
    env: mmm_plot_test_env, suite: 'unit')
endforeach
