# Bundled tyres, setups and studies, installed under share/mmm and found from
# the source tree when running out of the build folder (src/mmm-data-path.c).
install_subdir('tyres', install_dir: mmm_datadir)
install_subdir('setups', install_dir: mmm_datadir)
install_subdir('studies', install_dir: mmm_datadir)
subdir('app')
