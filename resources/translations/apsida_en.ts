<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>QObject</name>
    <message>
        <location filename="../../app/desktop/RunDocument.cpp" line="36"/>
        <source>The raw log changed since the project was saved; the station overrides may no longer fit it.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>apsida::app::AllanDialog</name>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="49"/>
        <location filename="../../app/desktop/AllanDialog.cpp" line="275"/>
        <source>Allan deviation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="53"/>
        <source>a raw log (LAS) of the probe standing still</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="54"/>
        <source>Browse…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="61"/>
        <source>GYRO (°/h)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="62"/>
        <source>ACCX (mg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="63"/>
        <source>ACCY (mg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="64"/>
        <source>ACCZ (mg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="71"/>
        <location filename="../../app/desktop/AllanDialog.cpp" line="289"/>
        <source> s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="77"/>
        <source>Static record</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="78"/>
        <source>Curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="79"/>
        <source>Shortest dwell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="80"/>
        <source>Longest dwell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="81"/>
        <source>&amp;Compute</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="86"/>
        <location filename="../../app/desktop/AllanDialog.cpp" line="285"/>
        <source>Angle random walk</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="94"/>
        <source>Read off the curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="97"/>
        <source>Bias instability</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="98"/>
        <source>Advised dwell per position</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="99"/>
        <source>σ of one position mean</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="100"/>
        <source>Station time, %1 positions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="107"/>
        <source>Use the longest static stretch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="147"/>
        <source>Open a static record</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="148"/>
        <source>Raw logs (*.las *.LAS);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="219"/>
        <source>Computed on the longest static stretch, %1–%2 s (%3 s).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="238"/>
        <source>This record is not static: the frame turned %1 time(s) and the depth moved by %2 m. A bias instability read from it means nothing; the longest static stretch is %3–%4 s (%5 s).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="259"/>
        <source>The Allan deviation failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="276"/>
        <source>The record was refused:

%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="283"/>
        <source>°/h</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="283"/>
        <source>mg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="285"/>
        <source>Velocity random walk</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="287"/>
        <source>°/√h</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="287"/>
        <source>mg·√h</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="291"/>
        <source>%1 s plus the turns</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="296"/>
        <source>%1 missing %2 samples interpolated linearly.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="300"/>
        <source>No −1/2 slope region: the random walk is read at the first point.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="302"/>
        <source>The deviation still falls at the longest trusted τ (%1 s): the bias instability is an upper bound; record longer.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="306"/>
        <source>The minimum lies at %1 s; the dwell is held to %2…%3 s.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="308"/>
        <source>%1 samples at %2 Hz.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>apsida::app::CompanyDefaultsDialog</name>
    <message>
        <location filename="../../app/desktop/CompanyDefaults.cpp" line="51"/>
        <source>Company defaults</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/CompanyDefaults.cpp" line="54"/>
        <source>Every log opened without a project starts with these; a project keeps its own settings.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/CompanyDefaults.cpp" line="60"/>
        <source>°/10 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/CompanyDefaults.cpp" line="61"/>
        <source>°/30 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/CompanyDefaults.cpp" line="63"/>
        <source>Dogleg severity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/CompanyDefaults.cpp" line="67"/>
        <source>Map grid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/CompanyDefaults.cpp" line="70"/>
        <source>as the system</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/CompanyDefaults.cpp" line="74"/>
        <source>Language (from the next start)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>apsida::app::GridChooser</name>
    <message>
        <location filename="../../app/desktop/GridChooser.cpp" line="28"/>
        <source>none (no grid coordinates)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/GridChooser.cpp" line="29"/>
        <source>UTM, the wellhead&apos;s zone</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/GridChooser.cpp" line="30"/>
        <source>UTM, zone…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/GridChooser.cpp" line="31"/>
        <source>Gauss–Krüger SK-42, the wellhead&apos;s zone</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/GridChooser.cpp" line="32"/>
        <source>Gauss–Krüger SK-42, zone…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/GridChooser.cpp" line="33"/>
        <source>Gauss–Krüger GSK-2011, the wellhead&apos;s zone</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/GridChooser.cpp" line="34"/>
        <source>Gauss–Krüger GSK-2011, zone…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/GridChooser.cpp" line="35"/>
        <source>EPSG code…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/GridChooser.cpp" line="41"/>
        <source>north</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/GridChooser.cpp" line="42"/>
        <source>south</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/GridChooser.cpp" line="135"/>
        <source>Enter an EPSG code.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/GridChooser.cpp" line="162"/>
        <source>Not usable here: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>apsida::app::MainWindow</name>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="55"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="410"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="433"/>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="89"/>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="136"/>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="178"/>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="206"/>
        <source>Apsida</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="67"/>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="116"/>
        <source>Stations</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="117"/>
        <source>Continuous points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="118"/>
        <source>Messages</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="143"/>
        <source>Run summary</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="198"/>
        <source>Trajectory 3D</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="198"/>
        <source>Plan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="198"/>
        <source>Vertical section</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="199"/>
        <source>Azimuth error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="199"/>
        <source>Whipstock</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="199"/>
        <source>Raw log</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="324"/>
        <source>%1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="326"/>
        <source>Apsida[*]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="326"/>
        <source>Apsida — %1[*]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="427"/>
        <source>The file was refused:

%1

Check it against the raw-log profile (sections ~V ~W ~C ~A; curves TIME, DEPT, GYRO, ACCX, ACCY, ACCZ, FRAM with their units; LATI and LONG in ~W).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="463"/>
        <source>Messages (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="464"/>
        <source>Continuous points (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="34"/>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="35"/>
        <source>&amp;Open log or project…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="38"/>
        <source>Open &amp;recent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="41"/>
        <source>&amp;Save project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="44"/>
        <source>Save project &amp;as…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="47"/>
        <source>Re&amp;process (read the log again)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="52"/>
        <source>Export the well &amp;passport (PDF)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="52"/>
        <source>Ctrl+Shift+P</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="56"/>
        <source>Export the well passport</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="56"/>
        <source>passport.pdf</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="56"/>
        <source>PDF (*.pdf)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="61"/>
        <source>Pr&amp;int the passport…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="64"/>
        <source>E&amp;xport</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="65"/>
        <source>&amp;Everything to a folder…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="69"/>
        <source>Export the run&apos;s tables, exports and passport into</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="75"/>
        <source>Ctrl+E</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="78"/>
        <source>Survey table (CSV)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="79"/>
        <source>Processed LAS 2.0…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="80"/>
        <source>WITSML 1.4.1.1 trajectory…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="81"/>
        <source>The whole result (JSON)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="89"/>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="223"/>
        <source>Export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="96"/>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="99"/>
        <source>&amp;Edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="100"/>
        <source>&amp;Undo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="102"/>
        <source>&amp;Redo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="108"/>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="338"/>
        <source>&amp;Copy the selected rows</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="119"/>
        <source>&amp;Well</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="120"/>
        <source>&amp;Well and run data…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="120"/>
        <source>Ctrl+D</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="123"/>
        <source>&amp;Station</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="126"/>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="127"/>
        <source>&amp;Trajectory 3D</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="127"/>
        <source>&amp;Plan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="127"/>
        <source>Vertical &amp;section</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="128"/>
        <source>&amp;Azimuth error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="128"/>
        <source>&amp;Whipstock</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="128"/>
        <source>&amp;Raw log</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="132"/>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="355"/>
        <source>Reset the &amp;zoom</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="143"/>
        <source>Error &amp;ellipses (95 %)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="160"/>
        <source>Colour the path by &amp;dogleg severity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="161"/>
        <source>Colour the path by azimuth &amp;σ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="175"/>
        <source>S&amp;ettings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="176"/>
        <source>&amp;Processing…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="178"/>
        <source>&amp;Company defaults…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="181"/>
        <source>&amp;Tools</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="182"/>
        <source>&amp;Allan deviation…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="184"/>
        <source>&amp;Plan a survey…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="193"/>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="194"/>
        <source>&amp;About Apsida</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="197"/>
        <source>About Apsida</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="198"/>
        <source>Apsida %1: post-processing of one-axis gyroscopic inclinometer logs.

Qt %2, VTK %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="206"/>
        <source>Main</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="222"/>
        <source>Open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="222"/>
        <source>Save</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="222"/>
        <source>Reprocess</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="223"/>
        <source>Passport</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="223"/>
        <source>Print</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="224"/>
        <source>Well data</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <location filename="../../app/desktop/MainWindowActions.cpp" line="329"/>
        <source>Copied %n row(s).</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="342"/>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="371"/>
        <source>Station %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="346"/>
        <source>Show in the raw log</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="360"/>
        <source>&amp;Copy the image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="362"/>
        <source>&amp;Save the image…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="364"/>
        <source>Save the image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="365"/>
        <source>PNG (*.png)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="259"/>
        <source>&amp;Formula</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="264"/>
        <source>As the run (no override)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="265"/>
        <source>auto: smaller σ of sin and tg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="266"/>
        <source>rule: the paper&apos;s rule</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="269"/>
        <source>ml: maximum likelihood</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="270"/>
        <source>&amp;Quadrant</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="275"/>
        <source>As the run (the neighbouring stations decide)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="276"/>
        <source>The formulas&apos; branch A</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="277"/>
        <source>The mirror 180° − A</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="278"/>
        <source>&amp;Exclude station</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="285"/>
        <source>Exclude &amp;position</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="294"/>
        <source>Position %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="48"/>
        <source>Opening %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="396"/>
        <source>%1: %2 stations, %3 solved, %4 continuous spans</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="423"/>
        <source>Cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="431"/>
        <source>Processing failed:

%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="43"/>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="57"/>
        <source>Processing…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="78"/>
        <source>solved again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="78"/>
        <source>now rejected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="85"/>
        <source>azimuth %1 → %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="87"/>
        <source>inclination %1 → %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="90"/>
        <source>formula changed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="96"/>
        <source>station %1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="102"/>
        <source>%1 also changed %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="104"/>
        <source> and %n more station(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="112"/>
        <source>Formula of station %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="122"/>
        <source>Exclude station %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="123"/>
        <source>Include station %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="134"/>
        <source>Quadrant of station %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="148"/>
        <source>Position %1 of station %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="157"/>
        <source>Processing settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="174"/>
        <source>Well and run data</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="182"/>
        <source>Company defaults saved: they apply to the next log opened.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="190"/>
        <source>Latitude of the wellhead</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="191"/>
        <source>%1 gives no latitude (~W LATI). The wellhead&apos;s latitude, which the Earth&apos;s rate needs, in degrees (north positive):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="199"/>
        <source>%1 not opened: it needs a latitude.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="217"/>
        <source>Processing %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="89"/>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="90"/>
        <source>Could not export: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="84"/>
        <source>Wrote %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="72"/>
        <source>Reading %1 again…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="130"/>
        <source>The passport went to %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="136"/>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="137"/>
        <source>Could not print: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="146"/>
        <source>Well passport</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="173"/>
        <source>Saved %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="178"/>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="179"/>
        <source>Could not save: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="207"/>
        <source>The run has changes that are not saved in a project.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="210"/>
        <source>Save them before going on?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="224"/>
        <source>Open a raw log or a project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="225"/>
        <source>Raw logs and projects (*.las *.LAS *.apsida);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="237"/>
        <source>Save the project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="238"/>
        <source>Apsida projects (*.apsida)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="152"/>
        <source>P&amp;lanned survey</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="186"/>
        <source>&amp;Close the plan</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>apsida::app::PlanDialog</name>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="35"/>
        <location filename="../../app/desktop/PlanDialog.cpp" line="179"/>
        <source>Plan a survey</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="38"/>
        <source>Browse…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="53"/>
        <location filename="../../app/desktop/PlanDialog.cpp" line="58"/>
        <source>not bounded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="60"/>
        <source>Point survey</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="61"/>
        <source>Continuous survey</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="64"/>
        <source>Planned path (CSV):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="65"/>
        <source>Latitude:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="66"/>
        <source>Tolerance, 95 % horizontal at TD:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="67"/>
        <source>Tolerance, 95 % TVD at TD:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="68"/>
        <source>Mode:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="70"/>
        <source>Plan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="75"/>
        <source>Kind</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="75"/>
        <location filename="../../app/desktop/PlanDialog.cpp" line="90"/>
        <source>MD, m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="75"/>
        <source>Positions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="75"/>
        <source>Dwell, s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="76"/>
        <source>Formula</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="76"/>
        <source>σ azimuth, °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="76"/>
        <source>Note</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="136"/>
        <source>Open a planned path</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="137"/>
        <source>Survey CSV (*.csv);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="292"/>
        <source>initial station</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="295"/>
        <source>closing station at TD</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="298"/>
        <source>quadrant-weak: add one more position</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="301"/>
        <source>quadrant-weak: survey a firm station nearer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="304"/>
        <source>intermediate station: bounds the drift</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="307"/>
        <source>after the near-vertical stretch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="312"/>
        <source>station</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="319"/>
        <source>span</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="321"/>
        <source>continuous to %1 m at %2 m/s at most</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="327"/>
        <source>Predicted at TD %1 m (relative to the first station): 95 % ellipse %2 × %3 m, TVD ± %4 m; minimum curvature&apos;s error %5 m. Rig time %6 h %7 min.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="335"/>
        <source>The programme meets the tolerance.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="336"/>
        <source>No programme within the tool&apos;s limits meets the tolerance.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="339"/>
        <source>Binding: the TVD tolerance.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="340"/>
        <source>Binding: the horizontal tolerance.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="345"/>
        <source>Chance within the horizontal tolerance: %1 %.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="349"/>
        <source>Chance within the TVD tolerance: %1 %.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="86"/>
        <source>Predicted against achieved (the open run)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="90"/>
        <source>Semi-major
95 %, m
predicted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="90"/>
        <location filename="../../app/desktop/PlanDialog.cpp" line="91"/>
        <location filename="../../app/desktop/PlanDialog.cpp" line="92"/>
        <source>achieved</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="91"/>
        <source>Semi-minor
95 %, m
predicted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="91"/>
        <source>TVD
95 %, m
predicted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="92"/>
        <source>σ azimuth,
°
predicted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="106"/>
        <source>Close the plan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="213"/>
        <source>Open and process a run to see its achieved accuracy beside the plan&apos;s prediction.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="222"/>
        <source>The run states no accuracy over the plan&apos;s depths: nothing to compare.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="245"/>
        <source>TD %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="252"/>
        <source>The plan was made without a tolerance: no verdict.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="256"/>
        <source>At the run&apos;s TD the achieved accuracy is within the plan&apos;s tolerance: the run met the plan&apos;s tolerance.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="261"/>
        <source>At the run&apos;s TD the achieved TVD 95 % exceeds the plan&apos;s tolerance: the run did not meet the plan&apos;s tolerance.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="263"/>
        <source>At the run&apos;s TD the achieved 95 % semi-major axis exceeds the plan&apos;s tolerance: the run did not meet the plan&apos;s tolerance.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="269"/>
        <source>The run stops short of the plan&apos;s TD (%1 m).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="52"/>
        <location filename="../../app/desktop/PlanDialog.cpp" line="57"/>
        <source> m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The predicted 1σ azimuth of every station that has one (stations solved as vertical have none).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the project&apos;s tool model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tolerance, σ azimuth per station:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tool model (JSON):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save programme…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>programme.csv, predicted-accuracy.csv and programme.pdf into a folder, as apsida-cli plan writes them</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not read</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a tool model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tool models (*.json);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the programme into</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not save: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Largest station σ azimuth %1° (at %2 m) against %3°.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Binding: the azimuth tolerance.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>apsida::app::RunMessages</name>
    <message>
        <location filename="../../app/desktop/RunMessages.cpp" line="38"/>
        <source>line %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/RunMessages.cpp" line="38"/>
        <source>log</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/RunMessages.cpp" line="48"/>
        <location filename="../../app/desktop/RunMessages.cpp" line="70"/>
        <source>run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/RunMessages.cpp" line="52"/>
        <location filename="../../app/desktop/RunMessages.cpp" line="55"/>
        <source>station %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/RunMessages.cpp" line="56"/>
        <source>rejected: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/RunMessages.cpp" line="61"/>
        <location filename="../../app/desktop/RunMessages.cpp" line="66"/>
        <source>span %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/RunMessages.cpp" line="62"/>
        <source>not solved: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/RunMessages.cpp" line="71"/>
        <source>accuracy not stated: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>apsida::app::SettingsDialog</name>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="16"/>
        <source>Processing settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="19"/>
        <source>least squares (lsq)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="20"/>
        <source>corrected closed form</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="21"/>
        <source>the paper&apos;s closed form</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="24"/>
        <source>Estimator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="27"/>
        <source>auto: smaller σ of sin and tg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="28"/>
        <source>rule: the paper&apos;s rule</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="31"/>
        <source>ml: maximum likelihood</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="34"/>
        <source>Azimuth formula</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="37"/>
        <source>°/10 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="38"/>
        <source>°/30 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="40"/>
        <source>Dogleg severity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="44"/>
        <source> m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="46"/>
        <source>Output step of continuous spans</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="48"/>
        <source>do not close continuous spans on the next station</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="50"/>
        <source>Continuous spans</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>apsida::app::ToolModelEditor</name>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="35"/>
        <source>Gyro angle random walk, °/√h</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="37"/>
        <source>Gyro bias (run to run), °/h</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="39"/>
        <source>Gyro bias trend, °/h per hour</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="41"/>
        <source>Gyro bias instability (Gauss–Markov σ), °/h</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="43"/>
        <source>Its correlation time τ, s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="45"/>
        <source>Gyro bias temperature coefficient, °/h per °C</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="47"/>
        <source>About the temperature, °C</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="49"/>
        <source>Gyro g-sensitivity residual per axis, °/h per g</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="51"/>
        <source>Gyro scale factor, ppm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="53"/>
        <source>Gyro input axis misalignment towards y, °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="55"/>
        <source>Gyro input axis misalignment towards z, °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="57"/>
        <source>Accelerometer bias per axis, g</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="59"/>
        <source>Accelerometer noise per sample, g</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="61"/>
        <source>Accelerometer scale factor per axis, ppm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="63"/>
        <source>Frame indexing per position, °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="65"/>
        <source>Frame angle sensor step, °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="67"/>
        <source>Cable depth scale factor, ppm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="69"/>
        <source>Cable depth offset, m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="71"/>
        <source>Wellhead latitude, °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="73"/>
        <source>Frame turn of 90°, s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="75"/>
        <source>Settling after a turn, s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="77"/>
        <source>Shortest dwell per position, s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="79"/>
        <source>Longest dwell per position, s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="81"/>
        <source>Slowest logging speed, m/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="83"/>
        <source>Fastest logging speed, m/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="85"/>
        <source>Sampling rate, Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="90"/>
        <source>Tool model (1σ of the data sheet; the tool&apos;s limits)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="94"/>
        <source>Name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="120"/>
        <source>Load…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="121"/>
        <source>Save as…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="122"/>
        <source>Data sheet defaults</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="152"/>
        <source>Load a tool model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="153"/>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="165"/>
        <source>Tool models (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="159"/>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="171"/>
        <source>Apsida</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="159"/>
        <source>Could not load: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="164"/>
        <source>Save the tool model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="171"/>
        <source>Could not save: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>apsida::app::WellDataDialog</name>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="48"/>
        <source>Well and run data</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="49"/>
        <source> m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="55"/>
        <source>Wellhead and map grid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="58"/>
        <source>instead of the log&apos;s LATI (%1°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="59"/>
        <source>the log has no LATI: required</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="69"/>
        <source>Latitude</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="70"/>
        <source>Longitude</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="75"/>
        <source>Map grid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="78"/>
        <source>Tie-on (where the survey joins a known path)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="80"/>
        <source>tie the first station on to</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="86"/>
        <source>with its direction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="91"/>
        <source>MD</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="93"/>
        <source>TVD</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="95"/>
        <source>North</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="97"/>
        <source>East</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="100"/>
        <source>Inclination</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="102"/>
        <source>Azimuth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="115"/>
        <source>For the passport</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="118"/>
        <source>instead of the log&apos;s EKB (%1 m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="120"/>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="151"/>
        <source>the log has none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="129"/>
        <source>Rotary table / KB elevation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="130"/>
        <source>instead of the bottom&apos;s direction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="138"/>
        <source>Vertical section azimuth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="142"/>
        <source>Pad</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="146"/>
        <source>Crew</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="152"/>
        <source>instead of the log&apos;s CALD (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="169"/>
        <source>Calibration date</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="170"/>
        <source>Empty fields keep the log&apos;s values (shown greyed).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>apsida::views::AllanScene</name>
    <message>
        <location filename="../../views/AllanScene.cpp" line="102"/>
        <source>°/h</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/AllanScene.cpp" line="102"/>
        <source>mg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/AllanScene.cpp" line="127"/>
        <source>Allan deviation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/AllanScene.cpp" line="135"/>
        <source>white noise N/√τ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/AllanScene.cpp" line="141"/>
        <source>bias instability floor 0.664 B</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/AllanScene.cpp" line="148"/>
        <source>advised dwell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/AllanScene.cpp" line="151"/>
        <source>σ of a position mean</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/AllanScene.cpp" line="160"/>
        <source>Averaging time τ, s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/AllanScene.cpp" line="161"/>
        <source>Allan deviation, %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/AllanScene.cpp" line="173"/>
        <source>ARW %1 °/√h</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/AllanScene.cpp" line="174"/>
        <source>VRW %1 mg·√h</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/AllanScene.cpp" line="175"/>
        <source>%1: %2, B %3 %4, dwell %5 s</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>apsida::views::AzimuthErrorScene</name>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="233"/>
        <source>expected ±2σ (both runs, shared tool constants once)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="235"/>
        <source>acceptance of the trade (±1°, ±5° below 10°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="261"/>
        <source>out − in, inside ±2σ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="264"/>
        <source>out − in, outside ±2σ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="96"/>
        <source>MD, m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="165"/>
        <source>continuous σ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="183"/>
        <source>sin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="185"/>
        <source>tg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="187"/>
        <source>ml</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="189"/>
        <source>vertical (heading σ)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="196"/>
        <source>Azimuth σ, deg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="261"/>
        <source>out − in, accepted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="264"/>
        <source>out − in, outside</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="266"/>
        <source>Azimuth out − in, deg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="270"/>
        <source>No second pass to compare</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="257"/>
        <source>±σ predicted</source>
        <translation>±σ predicted</translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="258"/>
        <source>error against the truth file</source>
        <translation>error against the truth file</translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="267"/>
        <source>Azimuth error, deg</source>
        <translation>Azimuth error, deg</translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="268"/>
        <source>Azimuth error, out − in, deg</source>
        <translation>Azimuth error, out − in, deg</translation>
    </message>
</context>
<context>
    <name>apsida::views::AzimuthErrorView</name>
    <message>
        <location filename="../../views/AzimuthErrorView.cpp" line="170"/>
        <source>Continuous point
MD %1 m
azimuth σ %2°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorView.cpp" line="176"/>
        <source>Station %1
MD %2 m
vertical: heading σ %3°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorView.cpp" line="179"/>
        <source>Station %1
MD %2 m
azimuth σ %3°, formula %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorView.cpp" line="187"/>
        <source>MD %1 m
azimuth out − in %2°, expected ±%3°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorView.cpp" line="188"/>
        <source>MD %1 m
azimuth out − in %2°, tolerance ±%3°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorView.cpp" line="193"/>
        <source>MD %1 m
azimuth error against the truth %2°, σ %3°</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>apsida::views::ContinuousTableModel</name>
    <message>
        <location filename="../../views/ContinuousTableModel.cpp" line="85"/>
        <source>%1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/ContinuousTableModel.cpp" line="87"/>
        <source>in</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/ContinuousTableModel.cpp" line="87"/>
        <source>out</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/ContinuousTableModel.cpp" line="97"/>
        <source>bridged</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/ContinuousTableModel.cpp" line="117"/>
        <source>Span</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/ContinuousTableModel.cpp" line="119"/>
        <source>MD, m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/ContinuousTableModel.cpp" line="121"/>
        <source>Inclination, °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/ContinuousTableModel.cpp" line="123"/>
        <source>Azimuth, °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/ContinuousTableModel.cpp" line="125"/>
        <source>σ azimuth, °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/ContinuousTableModel.cpp" line="127"/>
        <source>Bridged</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/ContinuousTableModel.cpp" line="129"/>
        <source>QC</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>apsida::views::MessagesModel</name>
    <message>
        <location filename="../../views/MessagesModel.cpp" line="48"/>
        <source>Where</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/MessagesModel.cpp" line="50"/>
        <source>Time, s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/MessagesModel.cpp" line="52"/>
        <source>Message</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>apsida::views::RawLogScene</name>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="51"/>
        <source>gyro, deg/h</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="52"/>
        <source>frame angle, deg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="53"/>
        <source>depth, m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="54"/>
        <source>accel X, g</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="55"/>
        <source>accel Y, g</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="56"/>
        <source>accel Z, g</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="57"/>
        <source>temperature, C</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="135"/>
        <source>Gyro rate, deg/h</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="136"/>
        <source>Frame angle, deg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="137"/>
        <source>Depth, m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="138"/>
        <source>Accelerometers, g</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="140"/>
        <source>Temperature, °C</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="222"/>
        <source>Time, s</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>apsida::views::RawLogView</name>
    <message>
        <location filename="../../views/RawLogView.cpp" line="155"/>
        <source>t %1 s, MD %2 m
gyro %3 °/h, frame %4°
accel %5, %6, %7 g</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RawLogView.cpp" line="161"/>
        <source>
temperature %1 °C</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RawLogView.cpp" line="164"/>
        <source>
station %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>apsida::views::RunSummaryPanel</name>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="112"/>
        <source>%1 of %2 within the expected ±2σ of both runs (the tool&apos;s constants counted once)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="26"/>
        <source>Stations</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="26"/>
        <source>Continuous</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="27"/>
        <source>In / out</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="27"/>
        <source>QC</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="28"/>
        <source>Warnings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="28"/>
        <source>At TD, 95 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="29"/>
        <source>TVD at TD</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="63"/>
        <source>%1 solved, %2 rejected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="68"/>
        <source>%1: %2–%3 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="73"/>
        <source>, not solved: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="77"/>
        <source>, %1, %2 points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="78"/>
        <source>in-run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="78"/>
        <source>out-run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="81"/>
        <source>; misfit %1 ± %2°, initial azimuth corrected by %3°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="85"/>
        <source>; not closed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="87"/>
        <source>; σA at the end %1°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="90"/>
        <source>none (a point survey)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="93"/>
        <source>no second pass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="105"/>
        <source>%1: %2 of %3 depths within the acceptance; largest ΔInc %4°, ΔAz %5°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="106"/>
        <source>accepted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="106"/>
        <source>NOT accepted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="125"/>
        <source>%1 station(s) flagged, %2 span flag(s), %3 run flag(s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="134"/>
        <source>not stated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="135"/>
        <source>not stated: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="142"/>
        <source>MD %1 m: %2 × %3 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="147"/>
        <source>, major axis at %1°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="149"/>
        <source>%1 ± %2 m (95 %)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>apsida::views::StationTableModel</name>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="28"/>
        <source>vertical</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="95"/>
        <source>Changed by the last edit (%1), not by an override of its own</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="98"/>
        <source>Formula set by the user</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="101"/>
        <source>Quadrant set by the user: the mirror 180° − A</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="102"/>
        <source>Quadrant set by the user: the formulas&apos; branch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="104"/>
        <source>Excluded by the user</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="105"/>
        <source>Positions excluded by the user</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="124"/>
        <source>ok</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="124"/>
        <source>rejected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="170"/>
        <source>#</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="172"/>
        <source>Status</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="174"/>
        <source>MD, m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="176"/>
        <source>Inclination, °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="178"/>
        <source>Azimuth, °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="180"/>
        <source>σ azimuth, °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="182"/>
        <source>Formula</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="184"/>
        <source>Why</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="186"/>
        <source>Positions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="188"/>
        <source>Toolface, °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="190"/>
        <source>Heading, °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="192"/>
        <source>Earth-rate check, °/h</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="194"/>
        <source>QC</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>apsida::views::TrajectoryScene</name>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="417"/>
        <source>Azimuth σ, deg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="418"/>
        <source>DLS, deg/30 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="419"/>
        <source>DLS, deg/10 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="426"/>
        <source>colour scale</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="453"/>
        <source>95 % uncertainty x%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="454"/>
        <source>95 % uncertainty</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="501"/>
        <source>wellhead</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="516"/>
        <source>N</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="529"/>
        <source>%1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="567"/>
        <source>%1 m TVD</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="575"/>
        <source>East, m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="577"/>
        <source>North, m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="377"/>
        <source>planned path (dashed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="379"/>
        <source>planned (dashed), predicted 95 % x%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="380"/>
        <source>planned (dashed), predicted 95 %</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>apsida::views::TrajectoryView</name>
    <message>
        <location filename="../../views/TrajectoryView.cpp" line="162"/>
        <source>MD %1 m
inclination %2°, azimuth %3°
TVD %4 m, N %5 m, E %6 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryView.cpp" line="169"/>
        <source>Station %1
</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>apsida::views::WellPlotScene</name>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="92"/>
        <source>selected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="230"/>
        <source>95 % ellipse x%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="231"/>
        <source>95 % ellipse</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="234"/>
        <source>path</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="247"/>
        <source>station</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="247"/>
        <source>flagged</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="247"/>
        <source>rejected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="217"/>
        <location filename="../../views/WellPlotScene.cpp" line="259"/>
        <source>wellhead</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="266"/>
        <source>East, m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="267"/>
        <source>North, m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="270"/>
        <source>Displacement along %1 deg, m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="273"/>
        <source>TVD, m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="204"/>
        <source>planned, predicted 95 % x%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="205"/>
        <source>planned, predicted 95 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="211"/>
        <source>planned path</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>apsida::views::WellPlotView</name>
    <message>
        <location filename="../../views/WellPlotView.cpp" line="151"/>
        <source>MD %1 m
inclination %2°, azimuth %3°
TVD %4 m, N %5 m, E %6 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/WellPlotView.cpp" line="158"/>
        <source>Station %1
</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>apsida::views::WhipstockScene</name>
    <message>
        <location filename="../../views/WhipstockScene.cpp" line="96"/>
        <source>N</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/WhipstockScene.cpp" line="96"/>
        <source>E</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/WhipstockScene.cpp" line="96"/>
        <source>S</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/WhipstockScene.cpp" line="96"/>
        <source>W</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/WhipstockScene.cpp" line="97"/>
        <source>HS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/WhipstockScene.cpp" line="97"/>
        <source>90 R</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/WhipstockScene.cpp" line="97"/>
        <source>LS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/WhipstockScene.cpp" line="98"/>
        <source>270 L</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/WhipstockScene.cpp" line="140"/>
        <source>target %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/WhipstockScene.cpp" line="145"/>
        <source>Gravity toolface: high side up, clockwise looking down-hole</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/WhipstockScene.cpp" line="146"/>
        <source>Housing-mark heading: north up, clockwise</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>apsida::views::WhipstockView</name>
    <message>
        <location filename="../../views/WhipstockView.cpp" line="99"/>
        <source>Station %1
MD %2 m, inclination %3°
toolface %4° ± %5°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../views/WhipstockView.cpp" line="100"/>
        <source>Station %1
MD %2 m, inclination %3°
heading %4° ± %5°</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
