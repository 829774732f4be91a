<?xml version="1.0" encoding="UTF-8"?>
<!-- The .ibproj project file (JSON), so that file managers show it as an
     Inbetween Studio project and open it with the app. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-inbetween-project">
    <comment>Inbetween Studio project</comment>
    <comment xml:lang="ja">中割りスタジオのプロジェクト</comment>
    <sub-class-of type="application/json"/>
    <icon name="inbetween-studio"/>
    <glob pattern="*.ibproj"/>
  </mime-type>
</mime-info>
