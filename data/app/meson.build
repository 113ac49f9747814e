# Desktop integration of the GTK application: .desktop file, AppStream
# metainfo and icons, translated from po/. The GUI feature is decided here
# because data/ is read before src/; src/app and po reuse mmm_gui_enabled.
mmm_gtk_dep = dependency('gtk+-3.0', version: '>= 3.24', required: get_option('gui'))
mmm_gui_enabled = mmm_gtk_dep.found()
mmm_app_id = 'org.mmm.Mmm'

if mmm_gui_enabled
  i18n = import('i18n')
  mmm_po_dir = meson.project_source_root() / 'po'

  mmm_desktop_file = i18n.merge_file(
    input: mmm_app_id + '.desktop.in',
    output: mmm_app_id + '.desktop',
    type: 'desktop',
    po_dir: mmm_po_dir,
    install: true,
    install_dir: get_option('datadir') / 'applications',
  )

  mmm_metainfo_file = i18n.merge_file(
    input: mmm_app_id + '.metainfo.xml.in',
    output: mmm_app_id + '.metainfo.xml',
    po_dir: mmm_po_dir,
    install: true,
    install_dir: get_option('datadir') / 'metainfo',
  )

  install_data('icons/' + mmm_app_id + '.svg',
    install_dir: get_option('datadir') / 'icons' / 'hicolor' / 'scalable' / 'apps')
  install_data('icons/' + mmm_app_id + '-symbolic.svg',
    install_dir: get_option('datadir') / 'icons' / 'hicolor' / 'symbolic' / 'apps')
endif
