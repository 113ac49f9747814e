<?xml version="1.0" encoding="UTF-8"?>
<gresources>
  <gresource prefix="/org/mmm/Mmm">
    <file preprocess="xml-stripblanks" alias="ui/window.ui">window.ui</file>
    <file preprocess="xml-stripblanks" alias="ui/vehicle-panel.ui">vehicle-panel.ui</file>
    <file preprocess="xml-stripblanks" alias="ui/sidecar-panel.ui">sidecar-panel.ui</file>
    <file preprocess="xml-stripblanks" alias="ui/tyre-editor.ui">tyre-editor.ui</file>
    <file preprocess="xml-stripblanks" alias="ui/simulation-panel.ui">simulation-panel.ui</file>
    <file preprocess="xml-stripblanks" alias="ui/status-panel.ui">status-panel.ui</file>
    <file preprocess="xml-stripblanks" alias="ui/kpi-panel.ui">kpi-panel.ui</file>
    <file preprocess="xml-stripblanks" alias="ui/plot-panel.ui">plot-panel.ui</file>
    <file preprocess="xml-stripblanks" alias="ui/study-window.ui">study-window.ui</file>
    <file preprocess="xml-stripblanks" alias="ui/study-param.ui">study-param.ui</file>
    <file preprocess="xml-stripblanks" alias="gtk/help-overlay.ui">shortcuts.ui</file>
    <file alias="ui/style.css">style.css</file>
    <!-- The icon is looked up in the resource too, so an uninstalled build shows it. -->
    <file alias="icons/scalable/apps/org.mmm.Mmm.svg">org.mmm.Mmm.svg</file>
  </gresource>
</gresources>
