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
        <location filename="../../app/desktop/MainWindow.cpp" line="42"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="266"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="287"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="391"/>
        <source>Apsida</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="68"/>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="98"/>
        <source>Trajectory 3D</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="98"/>
        <source>Plan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="98"/>
        <source>Vertical section</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="99"/>
        <source>Azimuth error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="99"/>
        <source>Whipstock</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="99"/>
        <source>Raw log</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="121"/>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="122"/>
        <source>&amp;Open log or project…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="124"/>
        <source>Open &amp;recent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="126"/>
        <source>&amp;Save project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="132"/>
        <source>Save project &amp;as…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="135"/>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="137"/>
        <source>&amp;Edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="138"/>
        <source>&amp;Undo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="140"/>
        <source>&amp;Redo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="145"/>
        <source>&amp;Station</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="148"/>
        <source>S&amp;ettings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="149"/>
        <source>&amp;Processing…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="151"/>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="152"/>
        <source>&amp;About Apsida</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="153"/>
        <source>About Apsida</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="154"/>
        <source>Apsida: post-processing of one-axis gyroscopic inclinometer logs.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="169"/>
        <source>&amp;Formula</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="181"/>
        <source>As the run (no override)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="182"/>
        <source>auto: smaller σ of sin and tg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="183"/>
        <source>rule: the paper&apos;s rule</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="186"/>
        <source>ml: maximum likelihood</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="187"/>
        <source>&amp;Exclude station</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="194"/>
        <source>Exclude &amp;position</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="203"/>
        <source>Position %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="218"/>
        <source>Opening %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="260"/>
        <source>%1: %2 stations, %3 solved, %4 continuous spans</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="276"/>
        <source>Cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="280"/>
        <source>The file was refused:

%1

Check it against the raw-log profile (sections ~V ~W ~C ~A; curves TIME, DEPT, GYRO, ACCX, ACCY, ACCZ, FRAM with their units; LATI and LONG in ~W). A log without LATI opens once a latitude is set in Settings ▸ Processing.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="285"/>
        <source>Processing failed:

%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="308"/>
        <source>Apsida — %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="323"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="337"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="342"/>
        <source>Processing…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="351"/>
        <source>Formula of station %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="360"/>
        <source>Exclude station %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="361"/>
        <source>Include station %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="374"/>
        <source>Position %1 of station %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="380"/>
        <source>Processing settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="387"/>
        <source>Saved %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="391"/>
        <source>Could not save: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="398"/>
        <source>Open a raw log or a project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="399"/>
        <source>Raw logs and projects (*.las *.LAS *.apsida);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="410"/>
        <source>Save the project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="411"/>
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
        <location filename="../../app/desktop/SettingsDialog.cpp" line="46"/>
        <source>Azimuth formula</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="49"/>
        <source>°/10 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="50"/>
        <source>°/30 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="52"/>
        <source>Dogleg severity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="56"/>
        <source> m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="58"/>
        <source>Output step of continuous spans</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="61"/>
        <source>utm, utm:43N, gk-sk42, gk-sk42:13, gk-gsk2011, EPSG:28413 or none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="62"/>
        <source>Map grid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="64"/>
        <source>do not close continuous spans on the next station</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="66"/>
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
