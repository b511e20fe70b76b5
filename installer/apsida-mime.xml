<?xml version="1.0" encoding="UTF-8"?>
<!-- The project file of the desktop app (io/ProjectFile.h): JSON, extension .apsida. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-apsida-project">
    <comment>Apsida project</comment>
    <comment xml:lang="ru">Проект Apsida</comment>
    <sub-class-of type="application/json"/>
    <icon name="apsida"/>
    <glob pattern="*.apsida"/>
  </mime-type>
</mime-info>
