/* mmm: the GTK 3 desktop application. Everything is in src/app. */
#include "mmm-application.h"
#include "mmm-i18n.h"

int
main (int argc, char **argv)
{
  mmm_i18n_init ();

  g_autoptr (MmmApplication) app = mmm_application_new ();
  int status = g_application_run (G_APPLICATION (app), argc, argv);

  return status != 0 ? status : mmm_application_get_exit_status (app);
}
