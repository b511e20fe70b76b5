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
    <name>apsida::app::AllanDialog</name>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="43"/>
        <location filename="../../app/desktop/AllanDialog.cpp" line="169"/>
        <source>Allan deviation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="47"/>
        <source>a raw log (LAS) of the probe standing still</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="48"/>
        <source>Browse…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="55"/>
        <source>GYRO (°/h)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="56"/>
        <source>ACCX (mg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="57"/>
        <source>ACCY (mg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="58"/>
        <source>ACCZ (mg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="65"/>
        <location filename="../../app/desktop/AllanDialog.cpp" line="183"/>
        <source> s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="71"/>
        <source>Static record</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="72"/>
        <source>Curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="73"/>
        <source>Shortest dwell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="74"/>
        <source>Longest dwell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="75"/>
        <source>&amp;Compute</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="80"/>
        <location filename="../../app/desktop/AllanDialog.cpp" line="179"/>
        <source>Angle random walk</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="88"/>
        <source>Read off the curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="91"/>
        <source>Bias instability</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="92"/>
        <source>Advised dwell per position</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="93"/>
        <source>σ of one position mean</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="94"/>
        <source>Station time, %1 positions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="130"/>
        <source>Open a static record</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="131"/>
        <source>Raw logs (*.las *.LAS);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="153"/>
        <source>The Allan deviation failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="170"/>
        <source>The record was refused:

%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="177"/>
        <source>°/h</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="177"/>
        <source>mg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="179"/>
        <source>Velocity random walk</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="181"/>
        <source>°/√h</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="181"/>
        <source>mg·√h</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="185"/>
        <source>%1 s plus the turns</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="190"/>
        <source>%1 missing %2 samples interpolated linearly.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="194"/>
        <source>No −1/2 slope region: the random walk is read at the first point.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="196"/>
        <source>The deviation still falls at the longest trusted τ (%1 s): the bias instability is an upper bound; record longer.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="200"/>
        <source>The minimum lies at %1 s; the dwell is held to %2…%3 s.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="202"/>
        <source>%1 samples at %2 Hz.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>apsida::app::MainWindow</name>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="54"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="307"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="328"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="499"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="527"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="542"/>
        <source>Apsida</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="80"/>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="110"/>
        <source>Trajectory 3D</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="110"/>
        <source>Plan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="110"/>
        <source>Vertical section</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="111"/>
        <source>Azimuth error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="111"/>
        <source>Whipstock</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="111"/>
        <source>Raw log</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="133"/>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="134"/>
        <source>&amp;Open log or project…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="135"/>
        <source>Open &amp;recent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="137"/>
        <source>&amp;Save project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="143"/>
        <source>Save project &amp;as…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="145"/>
        <source>Export the well &amp;passport (PDF)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="148"/>
        <source>Export the well passport</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="149"/>
        <source>passport.pdf</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="149"/>
        <source>PDF (*.pdf)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="154"/>
        <source>E&amp;xport</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="156"/>
        <source>Survey table (CSV)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="157"/>
        <source>Processed LAS 2.0…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="158"/>
        <source>WITSML 1.4.1.1 trajectory…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="159"/>
        <source>The whole result (JSON)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="167"/>
        <source>Export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="174"/>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="176"/>
        <source>&amp;Edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="177"/>
        <source>&amp;Undo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="179"/>
        <source>&amp;Redo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="184"/>
        <source>&amp;Station</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="187"/>
        <source>S&amp;ettings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="188"/>
        <source>&amp;Processing…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="190"/>
        <source>&amp;Tools</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="191"/>
        <source>&amp;Allan deviation…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="194"/>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="195"/>
        <source>&amp;About Apsida</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="196"/>
        <source>About Apsida</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="197"/>
        <source>Apsida: post-processing of one-axis gyroscopic inclinometer logs.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="212"/>
        <source>&amp;Formula</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="224"/>
        <source>As the run (no override)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="225"/>
        <source>auto: smaller σ of sin and tg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="226"/>
        <source>rule: the paper&apos;s rule</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="229"/>
        <source>ml: maximum likelihood</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="230"/>
        <source>&amp;Exclude station</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="237"/>
        <source>Exclude &amp;position</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="246"/>
        <source>Position %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="259"/>
        <source>Opening %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="301"/>
        <source>%1: %2 stations, %3 solved, %4 continuous spans</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="317"/>
        <source>Cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="321"/>
        <source>The file was refused:

%1

Check it against the raw-log profile (sections ~V ~W ~C ~A; curves TIME, DEPT, GYRO, ACCX, ACCY, ACCZ, FRAM with their units; LATI and LONG in ~W). A log without LATI opens once a latitude is set in Settings ▸ Processing.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="326"/>
        <source>Processing failed:

%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="353"/>
        <source>Apsida — %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="369"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="385"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="392"/>
        <source>Processing…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="401"/>
        <source>Formula of station %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="410"/>
        <source>Exclude station %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="411"/>
        <source>Include station %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="424"/>
        <source>Position %1 of station %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="430"/>
        <source>Processing settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="499"/>
        <source>Could not export: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="502"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="530"/>
        <source>Wrote %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="514"/>
        <source>estimator %1
formula %2
step %3 m
grid %4
%5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="538"/>
        <source>Saved %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="542"/>
        <source>Could not save: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="549"/>
        <source>Open a raw log or a project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="550"/>
        <source>Raw logs and projects (*.las *.LAS *.apsida);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="561"/>
        <source>Save the project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="562"/>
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
