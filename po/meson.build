# Translations of the GTK application (Dutch, Thai). The .mo files are built
# into po/<lang>/LC_MESSAGES/ of the build folder, where an uninstalled `mmm`
# finds them (src/app/mmm-i18n.c), and installed under share/locale.
if not mmm_gui_enabled
  subdir_done()
endif

# MMM_N_ marks the core's English reasons (core/mmm-i18n.h): no gettext there.
i18n.gettext('mmm', preset: 'glib', args: ['--keyword=MMM_N_'])
