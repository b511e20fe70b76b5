<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ru_RU">
<context>
    <name>apsida::text</name>
    <message>
        <source>inclination %1° below %2°: housing-mark heading only</source>
        <translation>зенитный угол %1° меньше %2°: только азимут метки корпуса</translation>
    </message>
    <message>
        <source>auto: σ sin %1° &lt; σ tg %2°</source>
        <translation>авто: σ по sin %1° &lt; σ по tg %2°</translation>
    </message>
    <message>
        <source>auto: σ tg %1° ≤ σ sin %2°</source>
        <translation>авто: σ по tg %1° ≤ σ по sin %2°</translation>
    </message>
    <message>
        <source>rule: |tan A| %1 &lt; sec θ %2</source>
        <translation>правило: |tg азимута| %1 меньше секанса зенитного угла %2</translation>
    </message>
    <message>
        <source>rule: |tan A| %1 ≥ sec θ %2</source>
        <translation>правило: |tg азимута| %1 не меньше секанса зенитного угла %2</translation>
    </message>
    <message>
        <source>set: sin</source>
        <translation>задана: sin</translation>
    </message>
    <message>
        <source>set: tg</source>
        <translation>задана: tg</translation>
    </message>
    <message>
        <source>set: ML</source>
        <translation>задана: ML</translation>
    </message>
    <message>
        <source>position %1 steady for only %2 s (at least %3 s)</source>
        <translation>положение %1 неподвижно только %2 с (нужно не менее %3 с)</translation>
    </message>
    <message>
        <source>only %1 frame positions (at least %2)</source>
        <translation>только %1 положений рамки (нужно не менее %2)</translation>
    </message>
    <message>
        <source>positions %1 and %2 only %3° apart (at least %4°)</source>
        <translation>положения %1 и %2 разнесены только на %3° (нужно не менее %4°)</translation>
    </message>
    <message>
        <source>position %1: only %2 of %3 samples usable</source>
        <translation>положение %1: пригодны только %2 из %3 отсчётов</translation>
    </message>
    <message>
        <source>no usable accelerometer samples</source>
        <translation>нет пригодных отсчётов акселерометров</translation>
    </message>
    <message>
        <source>the housing turned during the station: transverse gravity moved %1 g (limit %2 g), up to %3°</source>
        <translation>корпус повернулся во время замера: поперечная составляющая силы тяжести сместилась на %1 g (допуск %2 g), до %3°</translation>
    </message>
    <message>
        <source>excluded by the user</source>
        <translation>исключена пользователем</translation>
    </message>
    <message>
        <source>positions %1 excluded by the user</source>
        <translation>положения %1 исключены пользователем</translation>
    </message>
    <message>
        <source>formula set by the user</source>
        <translation>формула задана пользователем</translation>
    </message>
    <message>
        <source>quadrant set by the user</source>
        <translation>квадрант задан пользователем</translation>
    </message>
    <message>
        <source>the closed form needs exactly five positions, got %1</source>
        <translation>замкнутой формуле нужны ровно пять положений, получено %1</translation>
    </message>
    <message>
        <source>the closed form needs positions 90° apart; position %1 is at %2°</source>
        <translation>замкнутой формуле нужны положения через 90°; положение %1 на %2°</translation>
    </message>
    <message>
        <source>least squares needs at least four positions, got %1</source>
        <translation>методу наименьших квадратов нужно не менее четырёх положений, получено %1</translation>
    </message>
    <message>
        <source>position %1 has no usable rate or no positive variance</source>
        <translation>в положении %1 нет пригодной угловой скорости или положительной дисперсии</translation>
    </message>
    <message>
        <source>the positions' angles and times do not determine the rate model</source>
        <translation>углы и времена положений не определяют модель угловой скорости</translation>
    </message>
    <message>
        <source>the accelerometer fit needs at least three positions, got %1</source>
        <translation>подгонке акселерометров нужно не менее трёх положений, получено %1</translation>
    </message>
    <message>
        <source>position %1 has no usable accelerometer means or no positive variance</source>
        <translation>в положении %1 нет пригодных средних акселерометров или положительной дисперсии</translation>
    </message>
    <message>
        <source>the frame positions are not spread enough in angle to fit the accelerometers</source>
        <translation>положения рамки слишком мало разнесены по углу для подгонки акселерометров</translation>
    </message>
    <message>
        <source>quadrant: R cos A cos θ is %1 σ from zero; the azimuth may be %2° (180° − A)</source>
        <translation>квадрант: сигнал азимута отстоит от нуля на %1 σ; азимут может быть %2° (180° минус азимут)</translation>
    </message>
    <message>
        <source>quadrant: R cos A cos θ is %1 σ from zero; the formulas gave %2° (180° − A)</source>
        <translation>квадрант: сигнал азимута отстоит от нуля на %1 σ; формулы дали %2° (180° минус азимут)</translation>
    </message>
    <message>
        <source>quadrant: %1° taken for %2°, nearer the neighbouring stations' %3°</source>
        <translation>квадрант: принят %1° вместо %2°, ближе к %3° соседних точек</translation>
    </message>
    <message>
        <source>quadrant: %1° kept; the neighbouring stations give %2° (the mirror %3° would have to lie %4° nearer)</source>
        <translation>квадрант: оставлен %1°; соседние точки дают %2° (зеркальный %3° должен был бы лежать на %4° ближе)</translation>
    </message>
    <message>
        <source>quadrant: %1° set by the user (180° − A of the formulas' %2°)</source>
        <translation>квадрант: %1° задан пользователем (180° минус азимут формул %2°)</translation>
    </message>
    <message>
        <source>quadrant: %1°, the formulas' branch, set by the user (not %2°)</source>
        <translation>квадрант: %1°, ветвь формул, задан пользователем (не %2°)</translation>
    </message>
    <message>
        <source>angles: a position %1° off the nominal 90° steps (limit %2°); the closed form takes the nominal ones, the error that costs is in σ</source>
        <translation>углы: положение на %1° от номинальных шагов 90° (предел %2°); замкнутая формула берёт номинальные, вносимая погрешность учтена в σ</translation>
    </message>
    <message>
        <source>Earth rate: %1 °/h off (%2 σ)</source>
        <translation>скорость вращения Земли: отклонение %1 °/ч (%2 σ)</translation>
    </message>
    <message>
        <source>residual: position %1 off by %2 °/h</source>
        <translation>невязка: положение %1 отклоняется на %2 °/ч</translation>
    </message>
    <message>
        <source>gravity: %1 mg off the normal gravity (limit %2 mg)</source>
        <translation>сила тяжести: отклонение от нормальной %1 mg (допуск %2 mg)</translation>
    </message>
    <message>
        <source>no solved, inclined station before the span: not integrated</source>
        <translation>перед интервалом нет решённой наклонной точки: не проинтегрирован</translation>
    </message>
    <message>
        <source>closed on the station after the span</source>
        <translation>замкнут на точку после интервала</translation>
    </message>
    <message>
        <source>open-ended (closure switched off)</source>
        <translation>без замыкания (замыкание отключено)</translation>
    </message>
    <message>
        <source>open-ended: no solved station after the span</source>
        <translation>без замыкания: после интервала нет решённой точки</translation>
    </message>
    <message>
        <source>continuous survey settings out of range</source>
        <translation>параметры непрерывной съёмки вне допустимых пределов</translation>
    </message>
    <message>
        <source>the span in motion is too short to integrate</source>
        <translation>интервал движения слишком короток для интегрирования</translation>
    </message>
    <message>
        <source>no time step in the span</source>
        <translation>в интервале нет шага по времени</translation>
    </message>
    <message>
        <source>no usable gyro, accelerometer or depth sample in the span</source>
        <translation>в интервале нет пригодных отсчётов ДУС, акселерометров или глубины</translation>
    </message>
    <message>
        <source>singular (inclination or frame toolface) from %1 m to %2 m: azimuth held, not integrated</source>
        <translation>особая точка (зенитный угол или угол поворота рамки) от %1 м до %2 м: азимут сохранён, не проинтегрирован</translation>
    </message>
    <message>
        <source>singular from %1 m to the end of the span at %2 m: azimuth held, not integrated</source>
        <translation>особая точка от %1 м до конца интервала на %2 м: азимут сохранён, не проинтегрирован</translation>
    </message>
    <message>
        <source>closure misfit %1° is beyond 3σ (%2°)</source>
        <translation>невязка замыкания %1° больше 3σ (%2°)</translation>
    </message>
    <message>
        <source>depth: jumps by %1 m at %2 m (pass from %3 m)</source>
        <translation>глубина: скачок на %1 м на %2 м (проход от %3 м)</translation>
    </message>
    <message>
        <source>depth: the pass from %1 m goes back by %2 m at %3 m</source>
        <translation>глубина: проход от %1 м идёт назад на %2 м на %3 м</translation>
    </message>
    <message>
        <source>temperature: not monotonic on the pass %1 to %2 m (back by %3 °C)</source>
        <translation>температура: немонотонна на проходе от %1 до %2 м (назад на %3 °C)</translation>
    </message>
    <message>
        <source>depth: %1 spikes (single samples off their neighbours) skipped</source>
        <translation>глубина: пропущено выбросов (одиночных отсчётов вне соседних): %1</translation>
    </message>
    <message>
        <source>no survey: no position uncertainty</source>
        <translation>нет съёмки: погрешность положения не оценена</translation>
    </message>
    <message>
        <source>position uncertainty not computed</source>
        <translation>погрешность положения не рассчитана</translation>
    </message>
    <message>
        <source>the run has no survey points</source>
        <translation>в рейсе нет точек съёмки</translation>
    </message>
    <message>
        <source>survey point at %1 m: no solved station</source>
        <translation>точка съёмки на %1 м: нет решённой точки замера</translation>
    </message>
    <message>
        <source>a plan needs at least two rows (MD, inclination, azimuth)</source>
        <translation>в плане нужно не меньше двух строк (глубина, зенитный угол, азимут)</translation>
    </message>
    <message>
        <source>a point survey needs at least two stations</source>
        <translation>для точечной съёмки нужно не меньше двух точек замера</translation>
    </message>
    <message>
        <source>the stations&apos; depths must increase</source>
        <translation>глубины точек замера должны возрастать</translation>
    </message>
    <message>
        <source>a continuous survey needs an initial and a closing station</source>
        <translation>для непрерывной съёмки нужны начальная и замыкающая точки замера</translation>
    </message>
    <message>
        <source>a well profile needs at least two points</source>
        <translation>профилю скважины нужно не меньше двух точек</translation>
    </message>
    <message>
        <source>profile point %1: a value is not a finite number</source>
        <translation>точка профиля %1: значение не является конечным числом</translation>
    </message>
    <message>
        <source>profile point %1 has a negative MD</source>
        <translation>у точки профиля %1 отрицательная глубина по стволу</translation>
    </message>
    <message>
        <source>profile MDs must increase (point %1)</source>
        <translation>глубины профиля по стволу должны возрастать (точка %1)</translation>
    </message>
    <message>
        <source>profile point %1 has θ outside 0…180°</source>
        <translation>у точки профиля %1 зенитный угол вне 0…180°</translation>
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
        <translation>вертикаль</translation>
    </message>
    <message>
        <source>and %1 more</source>
        <translation>и ещё %1</translation>
    </message>
    <message>
        <source>rejected: %1</source>
        <translation>отбракована: %1</translation>
    </message>
    <message>
        <source>not solved: %1</source>
        <translation>не решён: %1</translation>
    </message>
    <message>
        <source>position uncertainty not stated: %1</source>
        <translation>погрешность положения не указана: %1</translation>
    </message>
    <message>
        <source>line %1</source>
        <translation>строка %1</translation>
    </message>
    <message>
        <source>warnings</source>
        <translation>предупреждения</translation>
    </message>
    <message>
        <source>no ~VERSION (~V) section; read as LAS 2.0</source>
        <translation>нет раздела ~VERSION (~V); прочитан как LAS 2.0</translation>
    </message>
    <message>
        <source>no VERS item; read as LAS 2.0</source>
        <translation>нет параметра VERS; прочитан как LAS 2.0</translation>
    </message>
    <message>
        <source>VERS '%1' is not 1.2, 2.0 or 3.0</source>
        <translation>VERS «%1» — не 1.2, 2.0 и не 3.0</translation>
    </message>
    <message>
        <source>no WRAP item; read as WRAP NO</source>
        <translation>нет параметра WRAP; прочитан как WRAP NO</translation>
    </message>
    <message>
        <source>WRAP '%1' is neither YES nor NO; read as NO</source>
        <translation>WRAP «%1» — не YES и не NO; прочитан как NO</translation>
    </message>
    <message>
        <source>DLM '%1' unknown; read as SPACE</source>
        <translation>DLM «%1» неизвестен; прочитан как SPACE</translation>
    </message>
    <message>
        <source>a section after ~A, kept as text</source>
        <translation>раздел после ~A сохранён как текст</translation>
    </message>
    <message>
        <source>a second ~A section, kept as text</source>
        <translation>второй раздел ~A сохранён как текст</translation>
    </message>
    <message>
        <source>a second ~%1 section, its lines added to the first</source>
        <translation>второй раздел ~%1; его строки добавлены к первому</translation>
    </message>
    <message>
        <source>header line without '.' or ':', ignored: '%1'</source>
        <translation>строка заголовка без «.» или «:» пропущена: «%1»</translation>
    </message>
    <message>
        <source>mnemonic '%1' repeated; read as '%2'</source>
        <translation>мнемоника «%1» повторяется; прочитана как «%2»</translation>
    </message>
    <message>
        <source>the data are comma-delimited</source>
        <translation>данные разделены запятыми</translation>
    </message>
    <message>
        <source>run-on numbers '%1' split at the minus sign</source>
        <translation>слитные числа «%1» разделены по знаку минус</translation>
    </message>
    <message>
        <source>run-on numbers '%1' cannot be split; read as two missing values</source>
        <translation>слитные числа «%1» не разделить; прочитаны как два пропуска</translation>
    </message>
    <message>
        <source>run-on numbers on %1 values in all</source>
        <translation>всего слитных чисел: %1</translation>
    </message>
    <message>
        <source>NULL '%1' is not a number; ignored</source>
        <translation>NULL «%1» — не число; пропущен</translation>
    </message>
    <message>
        <source>no NULL item: no value stands for missing data</source>
        <translation>нет параметра NULL: пропуски данных не обозначены</translation>
    </message>
    <message>
        <source>the ~A section holds no data</source>
        <translation>в разделе ~A нет данных</translation>
    </message>
    <message>
        <source>STRT %1 differs from the first index value %2</source>
        <translation>STRT %1 отличается от первого значения индекса %2</translation>
    </message>
    <message>
        <source>STOP %1 differs from the last index value %2</source>
        <translation>STOP %1 отличается от последнего значения индекса %2</translation>
    </message>
    <message>
        <source>curve '%1': '%2' is beyond the range of a double; read as missing</source>
        <translation>кривая %1: «%2» вне диапазона чисел с плавающей точкой; прочитано как пропуск</translation>
    </message>
    <message>
        <source>%1 numbers beyond the range of a double in all, read as missing</source>
        <translation>всего чисел вне диапазона, прочитанных как пропуск: %1</translation>
    </message>
    <message>
        <source>the last row has %1 of %2 values (the file ends inside it); dropped</source>
        <translation>в последней строке %1 из %2 значений (файл обрывается на ней); строка отброшена</translation>
    </message>
    <message>
        <source>TIME is not the first curve (the index)</source>
        <translation>TIME — не первая кривая (не индекс)</translation>
    </message>
    <message>
        <source>curve TEMP has no usable sample</source>
        <translation>в кривой TEMP нет пригодных отсчётов</translation>
    </message>
    <message>
        <source>a gap in time of %1 s before this row (median step %2 s)</source>
        <translation>разрыв по времени %1 с перед этой строкой (медианный шаг %2 с)</translation>
    </message>
    <message>
        <source>%1 gaps in time in all (the first %2 reported)</source>
        <translation>всего разрывов по времени: %1 (перечислены первые %2)</translation>
    </message>
    <message>
        <source>TIME %1 s repeats the previous row (line %2); this row is dropped</source>
        <translation>TIME %1 с повторяет предыдущую строку (строка %2); эта строка отброшена</translation>
    </message>
    <message>
        <source>%1 rows repeating the previous time dropped in all (the first %2 reported)</source>
        <translation>всего отброшено строк с повторённым временем: %1 (перечислены первые %2)</translation>
    </message>
    <message>
        <source>an override for station %1, which the log does not have (%2 stations); ignored</source>
        <translation>правка для точки %1, которой нет в записи (точек: %2); не применена</translation>
    </message>
    <message>
        <source>the truth file beside the log is not read: %1</source>
        <translation>файл истинных значений рядом с записью не прочитан: %1</translation>
    </message>
    <message>
        <source>tie-on given by the user</source>
        <translation>привязка задана пользователем</translation>
    </message>
    <message>
        <source>tie-on from the log's TIE*</source>
        <translation>привязка из параметров TIE* записи</translation>
    </message>
    <message>
        <source>no tie-on: the path is taken as vertical from MD 0 to the first station</source>
        <translation>привязки нет: ствол принят вертикальным от глубины 0 до первой станции</translation>
    </message>
</context>
<context>
    <name>apsida::cli</name>
    <message>
        <source>lsq</source>
        <translation>LSQ</translation>
    </message>
    <message>
        <source>corrected</source>
        <translation>исправленная</translation>
    </message>
    <message>
        <source>paper</source>
        <translation>по статье</translation>
    </message>
    <message>
        <source>auto</source>
        <translation>авто</translation>
    </message>
    <message>
        <source>rule</source>
        <translation>правило</translation>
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
        <translation>ML</translation>
    </message>
    <message>
        <source>vertical</source>
        <translation>вертикаль</translation>
    </message>
    <message>
        <source>%1: %2 samples, %3 to %4 s; latitude %5 deg (%6</source>
        <translation>%1: отсчётов %2, время от %3 до %4 с; широта %5° (%6</translation>
    </message>
    <message>
        <source>--latitude</source>
        <translation>из командной строки</translation>
    </message>
    <message>
        <source>LATI</source>
        <translation>LATI</translation>
    </message>
    <message>
        <source>; the log's LATI %1 deg</source>
        <translation>; в записи LATI %1°</translation>
    </message>
    <message>
        <source>); estimator %1, formula %2</source>
        <translation>); оценка %1, формула %2</translation>
    </message>
    <message>
        <source>  gap in time at line %1: %2 s</source>
        <translation>  разрыв во времени в строке %1: %2 с</translation>
    </message>
    <message>
        <source>stations: %1 found, %2 solved, %3 rejected</source>
        <translation>станции: найдено %1, решено %2, отбраковано %3</translation>
    </message>
    <message>
        <source>stops without frame turns: %1; spans in motion: %2</source>
        <translation>остановок без поворотов рамки: %1; участков движения: %2</translation>
    </message>
    <message>
        <source>  %1  md %2 m  </source>
        <translation>  %1  глубина %2 м  </translation>
    </message>
    <message>
        <source>REJECTED: %1</source>
        <translation>ОТБРАКОВАНА: %1</translation>
    </message>
    <message>
        <source>inc %1  </source>
        <translation>зенит %1°  </translation>
    </message>
    <message>
        <source>az %1 +- %2 (%3)  TF %4  </source>
        <translation>азимут %1° ± %2° (%3)  отклонитель %4°  </translation>
    </message>
    <message>
        <source>vertical  </source>
        <translation>вертикаль  </translation>
    </message>
    <message>
        <source>heading %1 +- %2</source>
        <translation>азимут метки %1° ± %2°</translation>
    </message>
    <message>
        <source>     QC %1</source>
        <translation>     контроль: %1</translation>
    </message>
    <message>
        <source>QC: no flags</source>
        <translation>контроль: замечаний нет</translation>
    </message>
    <message>
        <source>QC: %1 station(s) flagged</source>
        <translation>контроль: станций с замечаниями %1</translation>
    </message>
    <message>
        <source>continuous %1 to %2 m: </source>
        <translation>непрерывный замер от %1 до %2 м: </translation>
    </message>
    <message>
        <source>NOT SOLVED: %1</source>
        <translation>НЕ РЕШЁН: %1</translation>
    </message>
    <message>
        <source>%1 points, %2</source>
        <translation>точек %1, %2</translation>
    </message>
    <message>
        <source>; misfit %1 +- %2 deg, initial azimuth corrected by %3 deg</source>
        <translation>; невязка %1° ± %2°, начальный азимут исправлен на %3°</translation>
    </message>
    <message>
        <source>; sigma A at the end %1 deg</source>
        <translation>; σ азимута в конце %1°</translation>
    </message>
    <message>
        <source>in-run / out-run: %1 depths compared, %2 within the acceptance (dInc &lt;= 0.23, dAz &lt;= 1.0 deg above 10 deg, 5.0 below); largest dInc %3, dAz %4 deg</source>
        <translation>спуск / подъём: сравнено глубин %1, в пределах допуска %2 (Δ зенитного угла ≤ 0.23°, Δ азимута ≤ 1.0° при зенитном угле больше 10°, 5.0° при меньшем); наибольшие Δ зенитного угла %3°, Δ азимута %4°</translation>
    </message>
    <message>
        <source>in-run / out-run: %1 of %2 depths within the expected +-2 sigma of both runs (the tool's constants counted once)</source>
        <translation>спуск / подъём: %1 из %2 глубин в пределах ожидаемых ±2σ обоих рейсов (постоянные прибора учтены один раз)</translation>
    </message>
    <message>
        <source>uncertainty: %1</source>
        <translation>погрешность: %1</translation>
    </message>
    <message>
        <source>uncertainty %1 at MD %2 m: 95 % horizontal ellipse %3 x %4 m</source>
        <translation>погрешность %1 на глубине %2 м: горизонтальный эллипс 95 % %3 × %4 м</translation>
    </message>
    <message>
        <source>, major axis at %1 deg</source>
        <translation>, большая ось по азимуту %1°</translation>
    </message>
    <message>
        <source>; TVD +/- %1 m (95 %), relative to MD %2 m</source>
        <translation>; вертикальная глубина ± %1 м (95 %), относительно глубины %2 м</translation>
    </message>
    <message>
        <source>QC run: %1</source>
        <translation>контроль рейса: %1</translation>
    </message>
    <message>
        <source>trajectory: %1 points; %2</source>
        <translation>траектория: точек %1; %2</translation>
    </message>
    <message>
        <source>grid %1: wellhead E %2 N %3, convergence %4 deg, scale %5</source>
        <translation>сетка %1: устье Y %2 X %3, сближение меридианов %4°, масштаб %5</translation>
    </message>
    <message>
        <source> (wellhead outside its area of use)</source>
        <translation> (устье вне области применения сетки)</translation>
    </message>
    <message>
        <source>wrote %1</source>
        <translation>записан %1</translation>
    </message>
</context>
</TS>
