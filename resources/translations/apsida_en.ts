<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>QObject</name>
    <message>
        <location filename="../../app/desktop/RunDocument.cpp" line="55"/>
        <source>The raw log changed since the project was saved; the station overrides may no longer fit it.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>apsida::app::MainWindow</name>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="53"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="302"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="323"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="491"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="519"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="534"/>
        <source>Apsida</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="79"/>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="109"/>
        <source>Trajectory 3D</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="109"/>
        <source>Plan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="109"/>
        <source>Vertical section</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="110"/>
        <source>Azimuth error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="110"/>
        <source>Whipstock</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="110"/>
        <source>Raw log</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="132"/>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="133"/>
        <source>&amp;Open log or project…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="134"/>
        <source>Open &amp;recent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="136"/>
        <source>&amp;Save project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="142"/>
        <source>Save project &amp;as…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="144"/>
        <source>Export the well &amp;passport (PDF)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="147"/>
        <source>Export the well passport</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="148"/>
        <source>passport.pdf</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="148"/>
        <source>PDF (*.pdf)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="153"/>
        <source>E&amp;xport</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="155"/>
        <source>Survey table (CSV)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="156"/>
        <source>Processed LAS 2.0…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="157"/>
        <source>WITSML 1.4.1.1 trajectory…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="158"/>
        <source>The whole result (JSON)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="166"/>
        <source>Export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="173"/>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="175"/>
        <source>&amp;Edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="176"/>
        <source>&amp;Undo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="178"/>
        <source>&amp;Redo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="183"/>
        <source>&amp;Station</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="186"/>
        <source>S&amp;ettings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="187"/>
        <source>&amp;Processing…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="189"/>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="190"/>
        <source>&amp;About Apsida</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="191"/>
        <source>About Apsida</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="192"/>
        <source>Apsida: post-processing of one-axis gyroscopic inclinometer logs.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="207"/>
        <source>&amp;Formula</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="219"/>
        <source>As the run (no override)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="220"/>
        <source>auto: smaller σ of sin and tg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="221"/>
        <source>rule: the paper&apos;s rule</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="224"/>
        <source>ml: maximum likelihood</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="225"/>
        <source>&amp;Exclude station</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="232"/>
        <source>Exclude &amp;position</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="241"/>
        <source>Position %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="254"/>
        <source>Opening %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="296"/>
        <source>%1: %2 stations, %3 solved, %4 continuous spans</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="312"/>
        <source>Cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="316"/>
        <source>The file was refused:

%1

Check it against the raw-log profile (sections ~V ~W ~C ~A; curves TIME, DEPT, GYRO, ACCX, ACCY, ACCZ, FRAM with their units; LATI and LONG in ~W). A log without LATI opens once a latitude is set in Settings ▸ Processing.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="321"/>
        <source>Processing failed:

%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="345"/>
        <source>Apsida — %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="361"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="377"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="384"/>
        <source>Processing…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="393"/>
        <source>Formula of station %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="402"/>
        <source>Exclude station %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="403"/>
        <source>Include station %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="416"/>
        <source>Position %1 of station %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="422"/>
        <source>Processing settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="491"/>
        <source>Could not export: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="494"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="522"/>
        <source>Wrote %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="506"/>
        <source>estimator %1
formula %2
step %3 m
grid %4
%5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="530"/>
        <source>Saved %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="534"/>
        <source>Could not save: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="541"/>
        <source>Open a raw log or a project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="542"/>
        <source>Raw logs and projects (*.las *.LAS *.apsida);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="553"/>
        <source>Save the project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="554"/>
        <source>Apsida projects (*.apsida)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>apsida::app::SettingsDialog</name>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="15"/>
        <source>Processing settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="17"/>
        <source>override the log&apos;s LATI</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="29"/>
        <source>Latitude</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="32"/>
        <source>least squares (lsq)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="33"/>
        <source>corrected closed form</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="34"/>
        <source>the paper&apos;s closed form</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="37"/>
        <source>Estimator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="40"/>
        <source>auto: smaller σ of sin and tg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="41"/>
        <source>rule: the paper&apos;s rule</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="44"/>
        <source>ml: maximum likelihood</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="47"/>
        <source>Azimuth formula</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="50"/>
        <source>°/10 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="51"/>
        <source>°/30 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="53"/>
        <source>Dogleg severity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="57"/>
        <source> m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="59"/>
        <source>Output step of continuous spans</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="62"/>
        <source>utm, utm:43N, gk-sk42, gk-sk42:13, gk-gsk2011, EPSG:28413 or none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="63"/>
        <source>Map grid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="65"/>
        <source>do not close continuous spans on the next station</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="67"/>
        <source>Continuous spans</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>apsida::views::StationTableModel</name>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="27"/>
        <source>vertical</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="91"/>
        <source>ok</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="91"/>
        <source>rejected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="130"/>
        <source>#</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="132"/>
        <source>Status</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="134"/>
        <source>MD, m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="136"/>
        <source>Inclination, °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="138"/>
        <source>Azimuth, °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="140"/>
        <source>σ azimuth, °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="142"/>
        <source>Formula</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="144"/>
        <source>Why</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="146"/>
        <source>Positions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="148"/>
        <source>Toolface, °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="150"/>
        <source>Heading, °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="152"/>
        <source>Earth-rate check, °/h</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="154"/>
        <source>QC</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
