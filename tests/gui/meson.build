# GUI tests (suite 'gui'): the .ui files validate, the desktop files
# validate, and the real window runs under Xvfb (test-gui.c).
if not mmm_gui_enabled
  subdir_done()
endif

xvfb_run = find_program('xvfb-run', required: false)
builder_tool = find_program('gtk-builder-tool', required: false)
desktop_validate = find_program('desktop-file-validate', required: false)
appstreamcli = find_program('appstreamcli', required: false)

# One fixed, reproducible environment (STYLE.md, tests).
mmm_gui_env = environment()
mmm_gui_env.set('LANG', 'C')
mmm_gui_env.set('LC_ALL', '')
mmm_gui_env.set('LANGUAGE', '')
mmm_gui_env.set('G_DEBUG', 'fatal-warnings')
mmm_gui_env.set('GSETTINGS_BACKEND', 'memory')
mmm_gui_env.set('NO_AT_BRIDGE', '1')
mmm_gui_env.set('GTK_THEME', 'Adwaita')
mmm_gui_env.set('GDK_SCALE', '1')
mmm_gui_env.set('GDK_BACKEND', 'x11')
mmm_gui_env.set('MMM_DATADIR', meson.project_source_root() / 'data')
mmm_gui_env.set('MMM_LOCALEDIR', meson.project_build_root() / 'po')
mmm_gui_env.set('MMM_TEST_OUTPUT_DIR', meson.current_build_dir())
mmm_gui_env.set('MMM_CLI', mmm_cli.full_path())
# Recent files and caches go to the build folder, not the user's home.
mmm_gui_env.set('XDG_DATA_HOME', meson.current_build_dir() / 'xdg-data')
mmm_gui_env.set('XDG_CACHE_HOME', meson.current_build_dir() / 'xdg-cache')
mmm_gui_env.set('XDG_CONFIG_HOME', meson.current_build_dir() / 'xdg-config')
# Under the sanitizer build, GTK, fontconfig and the X libraries keep caches
# until exit that LeakSanitizer reports as leaks; memory errors still abort.
mmm_gui_env.set('ASAN_OPTIONS', 'detect_leaks=0:abort_on_error=1')

mmm_xvfb_args = ['-a', '-s', '-screen 0 1600x1000x24']

if builder_tool.found() and xvfb_run.found()
  foreach ui : ['window', 'vehicle-panel', 'sidecar-panel', 'tyre-editor', 'simulation-panel', 'status-panel',
                'kpi-panel', 'plot-panel', 'shortcuts', 'study-window', 'study-param']
    test('ui-' + ui, xvfb_run,
      args: mmm_xvfb_args + [builder_tool.full_path(), 'validate',
                             meson.project_source_root() / 'ui' / ui + '.ui'],
      env: mmm_gui_env, suite: 'gui')
  endforeach
endif

if desktop_validate.found()
  test('desktop-file', desktop_validate, args: [mmm_desktop_file], suite: 'gui')
endif
if appstreamcli.found()
  test('metainfo', appstreamcli, args: ['validate', '--no-net', '--explain', mmm_metainfo_file],
    suite: 'gui')
endif

if xvfb_run.found()
  test_gui = executable('test-gui', 'test-gui.c', 'test-gui-sidecar.c',
    dependencies: mmm_app_dep,
  )
  test('gui-window', xvfb_run,
    args: mmm_xvfb_args + [test_gui.full_path()],
    depends: [test_gui, mmm_cli],
    env: mmm_gui_env, suite: 'gui', timeout: 300)

  # The command-line screenshot mode: a PNG and status 0 for the bundled car,
  # status 1 for a setup that cannot be read.
  test('gui-screenshot-cli', xvfb_run,
    args: mmm_xvfb_args + [mmm_gui.full_path(), '--setup', 'data/setups/fsae.yaml',
                           '--screenshot', meson.current_build_dir() / 'cli-screenshot.png',
                           '--size', '1366x768'],
    workdir: meson.project_source_root(),
    env: mmm_gui_env, suite: 'gui', timeout: 120)
  test('gui-screenshot-bad-setup', xvfb_run,
    args: mmm_xvfb_args + [mmm_gui.full_path(), '--setup', 'no-such-setup.yaml',
                           '--screenshot', meson.current_build_dir() / 'never.png'],
    env: mmm_gui_env, suite: 'gui', timeout: 60, should_fail: true)

  # The Study window: a sweep equal to mmm-cli study, cancel, load a variant.
  test_study = executable('test-study', 'test-study.c',
    dependencies: mmm_app_dep,
  )
  test('gui-study', xvfb_run,
    args: mmm_xvfb_args + [test_study.full_path()],
    depends: [test_study, mmm_cli],
    env: mmm_gui_env, suite: 'gui', timeout: 300)

  test_plot_area = executable('test-plot-area', 'test-plot-area.c',
    dependencies: mmm_app_dep,
  )
  test('gui-plot-area', xvfb_run,
    args: mmm_xvfb_args + [test_plot_area.full_path()],
    depends: test_plot_area,
    env: mmm_gui_env, suite: 'gui', timeout: 120)

  foreach loc : [['th_TH.UTF-8', 'th'], ['nl_NL.UTF-8', 'nl']]
    test('gui-locale-' + loc[1], find_program('run-in-locale.sh'),
      args: [loc[0], loc[1], test_gui.full_path(), '--locale'],
      depends: test_gui,
      env: mmm_gui_env, suite: 'gui', timeout: 300)
  endforeach
endif

# The translations compile with format strings that match their msgids.
msgfmt = find_program('msgfmt', required: false)
if msgfmt.found()
  foreach lang : ['nl', 'th']
    test('po-' + lang, msgfmt,
      args: ['--check', '--output-file=/dev/null', meson.project_source_root() / 'po' / lang + '.po'],
      suite: 'gui')
  endforeach
endif
