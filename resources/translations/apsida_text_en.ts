<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_GB">
<context>
    <name>apsida::text</name>
    <message>
        <source>inclination %1° below %2°: housing-mark heading only</source>
        <translation>inclination %1° below %2°: housing-mark heading only</translation>
    </message>
    <message>
        <source>auto: σ sin %1° &lt; σ tg %2°</source>
        <translation>auto: σ sin %1° &lt; σ tg %2°</translation>
    </message>
    <message>
        <source>auto: σ tg %1° ≤ σ sin %2°</source>
        <translation>auto: σ tg %1° ≤ σ sin %2°</translation>
    </message>
    <message>
        <source>rule: |tan A| %1 &lt; sec θ %2</source>
        <translation>rule: |tan A| %1 &lt; sec θ %2</translation>
    </message>
    <message>
        <source>rule: |tan A| %1 ≥ sec θ %2</source>
        <translation>rule: |tan A| %1 ≥ sec θ %2</translation>
    </message>
    <message>
        <source>set: sin</source>
        <translation>set: sin</translation>
    </message>
    <message>
        <source>set: tg</source>
        <translation>set: tg</translation>
    </message>
    <message>
        <source>set: ML</source>
        <translation>set: ML</translation>
    </message>
    <message>
        <source>position %1 steady for only %2 s (at least %3 s)</source>
        <translation>position %1 steady for only %2 s (at least %3 s)</translation>
    </message>
    <message>
        <source>only %1 frame positions (at least %2)</source>
        <translation>only %1 frame positions (at least %2)</translation>
    </message>
    <message>
        <source>positions %1 and %2 only %3° apart (at least %4°)</source>
        <translation>positions %1 and %2 only %3° apart (at least %4°)</translation>
    </message>
    <message>
        <source>position %1: only %2 of %3 samples usable</source>
        <translation>position %1: only %2 of %3 samples usable</translation>
    </message>
    <message>
        <source>no usable accelerometer samples</source>
        <translation>no usable accelerometer samples</translation>
    </message>
    <message>
        <source>the housing turned during the station: transverse gravity moved %1 g (limit %2 g), up to %3°</source>
        <translation>the housing turned during the station: transverse gravity moved %1 g (limit %2 g), up to %3°</translation>
    </message>
    <message>
        <source>excluded by the user</source>
        <translation>excluded by the user</translation>
    </message>
    <message>
        <source>positions %1 excluded by the user</source>
        <translation>positions %1 excluded by the user</translation>
    </message>
    <message>
        <source>formula set by the user</source>
        <translation>formula set by the user</translation>
    </message>
    <message>
        <source>quadrant set by the user</source>
        <translation>quadrant set by the user</translation>
    </message>
    <message>
        <source>the closed form needs exactly five positions, got %1</source>
        <translation>the closed form needs exactly five positions, got %1</translation>
    </message>
    <message>
        <source>the closed form needs positions 90° apart; position %1 is at %2°</source>
        <translation>the closed form needs positions 90° apart; position %1 is at %2°</translation>
    </message>
    <message>
        <source>least squares needs at least four positions, got %1</source>
        <translation>least squares needs at least four positions, got %1</translation>
    </message>
    <message>
        <source>position %1 has no usable rate or no positive variance</source>
        <translation>position %1 has no usable rate or no positive variance</translation>
    </message>
    <message>
        <source>the positions' angles and times do not determine the rate model</source>
        <translation>the positions' angles and times do not determine the rate model</translation>
    </message>
    <message>
        <source>the accelerometer fit needs at least three positions, got %1</source>
        <translation>the accelerometer fit needs at least three positions, got %1</translation>
    </message>
    <message>
        <source>position %1 has no usable accelerometer means or no positive variance</source>
        <translation>position %1 has no usable accelerometer means or no positive variance</translation>
    </message>
    <message>
        <source>the frame positions are not spread enough in angle to fit the accelerometers</source>
        <translation>the frame positions are not spread enough in angle to fit the accelerometers</translation>
    </message>
    <message>
        <source>quadrant: R cos A cos θ is %1 σ from zero; the azimuth may be %2° (180° − A)</source>
        <translation>quadrant: R cos A cos θ is %1 σ from zero; the azimuth may be %2° (180° − A)</translation>
    </message>
    <message>
        <source>quadrant: R cos A cos θ is %1 σ from zero; the formulas gave %2° (180° − A)</source>
        <translation>quadrant: R cos A cos θ is %1 σ from zero; the formulas gave %2° (180° − A)</translation>
    </message>
    <message>
        <source>quadrant: %1° taken for %2°, nearer the neighbouring stations' %3°</source>
        <translation>quadrant: %1° taken for %2°, nearer the neighbouring stations' %3°</translation>
    </message>
    <message>
        <source>quadrant: %1° kept; the neighbouring stations give %2° (the mirror %3° would have to lie %4° nearer)</source>
        <translation>quadrant: %1° kept; the neighbouring stations give %2° (the mirror %3° would have to lie %4° nearer)</translation>
    </message>
    <message>
        <source>quadrant: %1° set by the user (180° − A of the formulas' %2°)</source>
        <translation>quadrant: %1° set by the user (180° − A of the formulas' %2°)</translation>
    </message>
    <message>
        <source>quadrant: %1°, the formulas' branch, set by the user (not %2°)</source>
        <translation>quadrant: %1°, the formulas' branch, set by the user (not %2°)</translation>
    </message>
    <message>
        <source>angles: a position %1° off the nominal 90° steps (limit %2°); the closed form takes the nominal ones, the error that costs is in σ</source>
        <translation>angles: a position %1° off the nominal 90° steps (limit %2°); the closed form takes the nominal ones, the error that costs is in σ</translation>
    </message>
    <message>
        <source>Earth rate: %1 °/h off (%2 σ)</source>
        <translation>Earth rate: %1 °/h off (%2 σ)</translation>
    </message>
    <message>
        <source>residual: position %1 off by %2 °/h</source>
        <translation>residual: position %1 off by %2 °/h</translation>
    </message>
    <message>
        <source>gravity: %1 mg off the normal gravity (limit %2 mg)</source>
        <translation>gravity: %1 mg off the normal gravity (limit %2 mg)</translation>
    </message>
    <message>
        <source>no solved, inclined station before the span: not integrated</source>
        <translation>no solved, inclined station before the span: not integrated</translation>
    </message>
    <message>
        <source>closed on the station after the span</source>
        <translation>closed on the station after the span</translation>
    </message>
    <message>
        <source>open-ended (closure switched off)</source>
        <translation>open-ended (closure switched off)</translation>
    </message>
    <message>
        <source>open-ended: no solved station after the span</source>
        <translation>open-ended: no solved station after the span</translation>
    </message>
    <message>
        <source>continuous survey settings out of range</source>
        <translation>continuous survey settings out of range</translation>
    </message>
    <message>
        <source>the span in motion is too short to integrate</source>
        <translation>the span in motion is too short to integrate</translation>
    </message>
    <message>
        <source>no time step in the span</source>
        <translation>no time step in the span</translation>
    </message>
    <message>
        <source>no usable gyro, accelerometer or depth sample in the span</source>
        <translation>no usable gyro, accelerometer or depth sample in the span</translation>
    </message>
    <message>
        <source>singular (inclination or frame toolface) from %1 m to %2 m: azimuth held, not integrated</source>
        <translation>singular (inclination or frame toolface) from %1 m to %2 m: azimuth held, not integrated</translation>
    </message>
    <message>
        <source>singular from %1 m to the end of the span at %2 m: azimuth held, not integrated</source>
        <translation>singular from %1 m to the end of the span at %2 m: azimuth held, not integrated</translation>
    </message>
    <message>
        <source>closure misfit %1° is beyond 3σ (%2°)</source>
        <translation>closure misfit %1° is beyond 3σ (%2°)</translation>
    </message>
    <message>
        <source>depth: jumps by %1 m at %2 m (pass from %3 m)</source>
        <translation>depth: jumps by %1 m at %2 m (pass from %3 m)</translation>
    </message>
    <message>
        <source>depth: the pass from %1 m goes back by %2 m at %3 m</source>
        <translation>depth: the pass from %1 m goes back by %2 m at %3 m</translation>
    </message>
    <message>
        <source>temperature: not monotonic on the pass %1 to %2 m (back by %3 °C)</source>
        <translation>temperature: not monotonic on the pass %1 to %2 m (back by %3 °C)</translation>
    </message>
    <message>
        <source>depth: %1 spikes (single samples off their neighbours) skipped</source>
        <translation>depth: %1 spikes (single samples off their neighbours) skipped</translation>
    </message>
    <message>
        <source>no survey: no position uncertainty</source>
        <translation>no survey: no position uncertainty</translation>
    </message>
    <message>
        <source>position uncertainty not computed</source>
        <translation>position uncertainty not computed</translation>
    </message>
    <message>
        <source>the run has no survey points</source>
        <translation>the run has no survey points</translation>
    </message>
    <message>
        <source>survey point at %1 m: no solved station</source>
        <translation>survey point at %1 m: no solved station</translation>
    </message>
    <message>
        <source>a plan needs at least two rows (MD, inclination, azimuth)</source>
        <translation>a plan needs at least two rows (MD, inclination, azimuth)</translation>
    </message>
    <message>
        <source>a point survey needs at least two stations</source>
        <translation>a point survey needs at least two stations</translation>
    </message>
    <message>
        <source>the stations&apos; depths must increase</source>
        <translation>the stations&apos; depths must increase</translation>
    </message>
    <message>
        <source>a continuous survey needs an initial and a closing station</source>
        <translation>a continuous survey needs an initial and a closing station</translation>
    </message>
    <message>
        <source>a well profile needs at least two points</source>
        <translation>a well profile needs at least two points</translation>
    </message>
    <message>
        <source>profile point %1: a value is not a finite number</source>
        <translation>profile point %1: a value is not a finite number</translation>
    </message>
    <message>
        <source>profile point %1 has a negative MD</source>
        <translation>profile point %1 has a negative MD</translation>
    </message>
    <message>
        <source>profile MDs must increase (point %1)</source>
        <translation>profile MDs must increase (point %1)</translation>
    </message>
    <message>
        <source>profile point %1 has θ outside 0…180°</source>
        <translation>profile point %1 has θ outside 0…180°</translation>
    </message>
    <message>
        <source>; </source>
        <translation>; </translation>
    </message>
    <message>
        <source>: </source>
        <translation>: </translation>
    </message>
    <message>
        <source>vertical</source>
        <translation>vertical</translation>
    </message>
    <message>
        <source>and %1 more</source>
        <translation>and %1 more</translation>
    </message>
    <message>
        <source>rejected: %1</source>
        <translation>rejected: %1</translation>
    </message>
    <message>
        <source>not solved: %1</source>
        <translation>not solved: %1</translation>
    </message>
    <message>
        <source>position uncertainty not stated: %1</source>
        <translation>position uncertainty not stated: %1</translation>
    </message>
    <message>
        <source>line %1</source>
        <translation>line %1</translation>
    </message>
    <message>
        <source>warnings</source>
        <translation>warnings</translation>
    </message>
    <message>
        <source>no ~VERSION (~V) section; read as LAS 2.0</source>
        <translation>no ~VERSION (~V) section; read as LAS 2.0</translation>
    </message>
    <message>
        <source>no VERS item; read as LAS 2.0</source>
        <translation>no VERS item; read as LAS 2.0</translation>
    </message>
    <message>
        <source>VERS '%1' is not 1.2, 2.0 or 3.0</source>
        <translation>VERS '%1' is not 1.2, 2.0 or 3.0</translation>
    </message>
    <message>
        <source>no WRAP item; read as WRAP NO</source>
        <translation>no WRAP item; read as WRAP NO</translation>
    </message>
    <message>
        <source>WRAP '%1' is neither YES nor NO; read as NO</source>
        <translation>WRAP '%1' is neither YES nor NO; read as NO</translation>
    </message>
    <message>
        <source>DLM '%1' unknown; read as SPACE</source>
        <translation>DLM '%1' unknown; read as SPACE</translation>
    </message>
    <message>
        <source>a section after ~A, kept as text</source>
        <translation>a section after ~A, kept as text</translation>
    </message>
    <message>
        <source>a second ~A section, kept as text</source>
        <translation>a second ~A section, kept as text</translation>
    </message>
    <message>
        <source>a second ~%1 section, its lines added to the first</source>
        <translation>a second ~%1 section, its lines added to the first</translation>
    </message>
    <message>
        <source>header line without '.' or ':', ignored: '%1'</source>
        <translation>header line without '.' or ':', ignored: '%1'</translation>
    </message>
    <message>
        <source>mnemonic '%1' repeated; read as '%2'</source>
        <translation>mnemonic '%1' repeated; read as '%2'</translation>
    </message>
    <message>
        <source>the data are comma-delimited</source>
        <translation>the data are comma-delimited</translation>
    </message>
    <message>
        <source>run-on numbers '%1' split at the minus sign</source>
        <translation>run-on numbers '%1' split at the minus sign</translation>
    </message>
    <message>
        <source>run-on numbers '%1' cannot be split; read as two missing values</source>
        <translation>run-on numbers '%1' cannot be split; read as two missing values</translation>
    </message>
    <message>
        <source>run-on numbers on %1 values in all</source>
        <translation>run-on numbers on %1 values in all</translation>
    </message>
    <message>
        <source>NULL '%1' is not a number; ignored</source>
        <translation>NULL '%1' is not a number; ignored</translation>
    </message>
    <message>
        <source>no NULL item: no value stands for missing data</source>
        <translation>no NULL item: no value stands for missing data</translation>
    </message>
    <message>
        <source>the ~A section holds no data</source>
        <translation>the ~A section holds no data</translation>
    </message>
    <message>
        <source>STRT %1 differs from the first index value %2</source>
        <translation>STRT %1 differs from the first index value %2</translation>
    </message>
    <message>
        <source>STOP %1 differs from the last index value %2</source>
        <translation>STOP %1 differs from the last index value %2</translation>
    </message>
    <message>
        <source>curve '%1': '%2' is beyond the range of a double; read as missing</source>
        <translation>curve '%1': '%2' is beyond the range of a double; read as missing</translation>
    </message>
    <message>
        <source>%1 numbers beyond the range of a double in all, read as missing</source>
        <translation>%1 numbers beyond the range of a double in all, read as missing</translation>
    </message>
    <message>
        <source>the last row has %1 of %2 values (the file ends inside it); dropped</source>
        <translation>the last row has %1 of %2 values (the file ends inside it); dropped</translation>
    </message>
    <message>
        <source>TIME is not the first curve (the index)</source>
        <translation>TIME is not the first curve (the index)</translation>
    </message>
    <message>
        <source>curve TEMP has no usable sample</source>
        <translation>curve TEMP has no usable sample</translation>
    </message>
    <message>
        <source>a gap in time of %1 s before this row (median step %2 s)</source>
        <translation>a gap in time of %1 s before this row (median step %2 s)</translation>
    </message>
    <message>
        <source>%1 gaps in time in all (the first %2 reported)</source>
        <translation>%1 gaps in time in all (the first %2 reported)</translation>
    </message>
    <message>
        <source>TIME %1 s repeats the previous row (line %2); this row is dropped</source>
        <translation>TIME %1 s repeats the previous row (line %2); this row is dropped</translation>
    </message>
    <message>
        <source>%1 rows repeating the previous time dropped in all (the first %2 reported)</source>
        <translation>%1 rows repeating the previous time dropped in all (the first %2 reported)</translation>
    </message>
    <message>
        <source>an override for station %1, which the log does not have (%2 stations); ignored</source>
        <translation>an override for station %1, which the log does not have (%2 stations); ignored</translation>
    </message>
    <message>
        <source>the truth file beside the log is not read: %1</source>
        <translation>the truth file beside the log is not read: %1</translation>
    </message>
    <message>
        <source>tie-on given by the user</source>
        <translation>tie-on given by the user</translation>
    </message>
    <message>
        <source>tie-on from the log's TIE*</source>
        <translation>tie-on from the log's TIE*</translation>
    </message>
    <message>
        <source>no tie-on: the path is taken as vertical from MD 0 to the first station</source>
        <translation>no tie-on: the path is taken as vertical from MD 0 to the first station</translation>
    </message>
</context>
<context>
    <name>apsida::cli</name>
    <message>
        <source>lsq</source>
        <translation>lsq</translation>
    </message>
    <message>
        <source>corrected</source>
        <translation>corrected</translation>
    </message>
    <message>
        <source>paper</source>
        <translation>paper</translation>
    </message>
    <message>
        <source>auto</source>
        <translation>auto</translation>
    </message>
    <message>
        <source>rule</source>
        <translation>rule</translation>
    </message>
    <message>
        <source>sin</source>
        <translation>sin</translation>
    </message>
    <message>
        <source>tg</source>
        <translation>tg</translation>
    </message>
    <message>
        <source>ml</source>
        <translation>ml</translation>
    </message>
    <message>
        <source>vertical</source>
        <translation>vertical</translation>
    </message>
    <message>
        <source>%1: %2 samples, %3 to %4 s; latitude %5 deg (%6</source>
        <translation>%1: %2 samples, %3 to %4 s; latitude %5 deg (%6</translation>
    </message>
    <message>
        <source>--latitude</source>
        <translation>--latitude</translation>
    </message>
    <message>
        <source>LATI</source>
        <translation>LATI</translation>
    </message>
    <message>
        <source>; the log's LATI %1 deg</source>
        <translation>; the log's LATI %1 deg</translation>
    </message>
    <message>
        <source>); estimator %1, formula %2</source>
        <translation>); estimator %1, formula %2</translation>
    </message>
    <message>
        <source>  gap in time at line %1: %2 s</source>
        <translation>  gap in time at line %1: %2 s</translation>
    </message>
    <message>
        <source>stations: %1 found, %2 solved, %3 rejected</source>
        <translation>stations: %1 found, %2 solved, %3 rejected</translation>
    </message>
    <message>
        <source>stops without frame turns: %1; spans in motion: %2</source>
        <translation>stops without frame turns: %1; spans in motion: %2</translation>
    </message>
    <message>
        <source>  %1  md %2 m  </source>
        <translation>  %1  md %2 m  </translation>
    </message>
    <message>
        <source>REJECTED: %1</source>
        <translation>REJECTED: %1</translation>
    </message>
    <message>
        <source>inc %1  </source>
        <translation>inc %1  </translation>
    </message>
    <message>
        <source>az %1 +- %2 (%3)  TF %4  </source>
        <translation>az %1 +- %2 (%3)  TF %4  </translation>
    </message>
    <message>
        <source>vertical  </source>
        <translation>vertical  </translation>
    </message>
    <message>
        <source>heading %1 +- %2</source>
        <translation>heading %1 +- %2</translation>
    </message>
    <message>
        <source>     QC %1</source>
        <translation>     QC %1</translation>
    </message>
    <message>
        <source>QC: no flags</source>
        <translation>QC: no flags</translation>
    </message>
    <message>
        <source>QC: %1 station(s) flagged</source>
        <translation>QC: %1 station(s) flagged</translation>
    </message>
    <message>
        <source>continuous %1 to %2 m: </source>
        <translation>continuous %1 to %2 m: </translation>
    </message>
    <message>
        <source>NOT SOLVED: %1</source>
        <translation>NOT SOLVED: %1</translation>
    </message>
    <message>
        <source>%1 points, %2</source>
        <translation>%1 points, %2</translation>
    </message>
    <message>
        <source>; misfit %1 +- %2 deg, initial azimuth corrected by %3 deg</source>
        <translation>; misfit %1 +- %2 deg, initial azimuth corrected by %3 deg</translation>
    </message>
    <message>
        <source>; sigma A at the end %1 deg</source>
        <translation>; sigma A at the end %1 deg</translation>
    </message>
    <message>
        <source>in-run / out-run: %1 depths compared, %2 within the acceptance (dInc &lt;= 0.23, dAz &lt;= 1.0 deg above 10 deg, 5.0 below); largest dInc %3, dAz %4 deg</source>
        <translation>in-run / out-run: %1 depths compared, %2 within the acceptance (dInc &lt;= 0.23, dAz &lt;= 1.0 deg above 10 deg, 5.0 below); largest dInc %3, dAz %4 deg</translation>
    </message>
    <message>
        <source>in-run / out-run: %1 of %2 depths within the expected +-2 sigma of both runs (the tool's constants counted once)</source>
        <translation>in-run / out-run: %1 of %2 depths within the expected +-2 sigma of both runs (the tool's constants counted once)</translation>
    </message>
    <message>
        <source>uncertainty: %1</source>
        <translation>uncertainty: %1</translation>
    </message>
    <message>
        <source>uncertainty %1 at MD %2 m: 95 % horizontal ellipse %3 x %4 m</source>
        <translation>uncertainty %1 at MD %2 m: 95 % horizontal ellipse %3 x %4 m</translation>
    </message>
    <message>
        <source>, major axis at %1 deg</source>
        <translation>, major axis at %1 deg</translation>
    </message>
    <message>
        <source>; TVD +/- %1 m (95 %), relative to MD %2 m</source>
        <translation>; TVD +/- %1 m (95 %), relative to MD %2 m</translation>
    </message>
    <message>
        <source>QC run: %1</source>
        <translation>QC run: %1</translation>
    </message>
    <message>
        <source>trajectory: %1 points; %2</source>
        <translation>trajectory: %1 points; %2</translation>
    </message>
    <message>
        <source>grid %1: wellhead E %2 N %3, convergence %4 deg, scale %5</source>
        <translation>grid %1: wellhead E %2 N %3, convergence %4 deg, scale %5</translation>
    </message>
    <message>
        <source> (wellhead outside its area of use)</source>
        <translation> (wellhead outside its area of use)</translation>
    </message>
    <message>
        <source>wrote %1</source>
        <translation>wrote %1</translation>
    </message>
</context>
</TS>
