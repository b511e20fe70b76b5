<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ru_RU">
<context>
    <name>QObject</name>
    <message>
        <location filename="../../app/desktop/RunDocument.cpp" line="36"/>
        <source>The raw log changed since the project was saved; the station overrides may no longer fit it.</source>
        <translation>Исходный файл замера изменился после сохранения проекта; правки по точкам могут ему уже не соответствовать.</translation>
    </message>
</context>
<context>
    <name>apsida::app::AllanDialog</name>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="49"/>
        <location filename="../../app/desktop/AllanDialog.cpp" line="275"/>
        <source>Allan deviation</source>
        <translation>Девиация Аллана</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="53"/>
        <source>a raw log (LAS) of the probe standing still</source>
        <translation>исходный файл (LAS) неподвижного прибора</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="54"/>
        <source>Browse…</source>
        <translation>Обзор…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="61"/>
        <source>GYRO (°/h)</source>
        <translation>GYRO, ДУС (°/ч)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="62"/>
        <source>ACCX (mg)</source>
        <translation>ACCX (мg)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="63"/>
        <source>ACCY (mg)</source>
        <translation>ACCY (мg)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="64"/>
        <source>ACCZ (mg)</source>
        <translation>ACCZ (мg)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="71"/>
        <location filename="../../app/desktop/AllanDialog.cpp" line="289"/>
        <source> s</source>
        <translation> с</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="77"/>
        <source>Static record</source>
        <translation>Статическая запись</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="78"/>
        <source>Curve</source>
        <translation>Кривая</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="79"/>
        <source>Shortest dwell</source>
        <translation>Наименьшая выдержка</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="80"/>
        <source>Longest dwell</source>
        <translation>Наибольшая выдержка</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="81"/>
        <source>&amp;Compute</source>
        <translation>&amp;Рассчитать</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="86"/>
        <location filename="../../app/desktop/AllanDialog.cpp" line="285"/>
        <source>Angle random walk</source>
        <translation>Случайное блуждание угла</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="94"/>
        <source>Read off the curve</source>
        <translation>По кривой</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="97"/>
        <source>Bias instability</source>
        <translation>Нестабильность смещения нуля</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="98"/>
        <source>Advised dwell per position</source>
        <translation>Рекомендуемая выдержка в положении</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="99"/>
        <source>σ of one position mean</source>
        <translation>σ среднего в одном положении</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="100"/>
        <source>Station time, %1 positions</source>
        <translation>Время на точке, положений: %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="107"/>
        <source>Use the longest static stretch</source>
        <translation>Взять самый длинный статический участок</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="147"/>
        <source>Open a static record</source>
        <translation>Открыть статическую запись</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="148"/>
        <source>Raw logs (*.las *.LAS);;All files (*)</source>
        <translation>Исходные файлы (*.las *.LAS);;Все файлы (*)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="219"/>
        <source>Computed on the longest static stretch, %1–%2 s (%3 s).</source>
        <translation>Рассчитано по самому длинному статическому участку, %1–%2 с (%3 с).</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="238"/>
        <source>This record is not static: the frame turned %1 time(s) and the depth moved by %2 m. A bias instability read from it means nothing; the longest static stretch is %3–%4 s (%5 s).</source>
        <translation>Запись не статическая: рамка поворачивалась %1 раз, глубина изменилась на %2 м. Нестабильность дрейфа по ней не имеет смысла; самый длинный статический участок — %3–%4 с (%5 с).</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="259"/>
        <source>The Allan deviation failed: %1</source>
        <translation>Расчёт девиации Аллана не удался: %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="276"/>
        <source>The record was refused:

%1</source>
        <translation>Запись не принята:

%1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="283"/>
        <source>°/h</source>
        <translation>°/ч</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="283"/>
        <source>mg</source>
        <translation>мg</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="285"/>
        <source>Velocity random walk</source>
        <translation>Случайное блуждание скорости</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="287"/>
        <source>°/√h</source>
        <translation>°/√ч</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="287"/>
        <source>mg·√h</source>
        <translation>мg·√ч</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="291"/>
        <source>%1 s plus the turns</source>
        <translation>%1 с плюс повороты рамки</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="296"/>
        <source>%1 missing %2 samples interpolated linearly.</source>
        <translation>Пропущенные отсчёты %2 (%1) заполнены линейной интерполяцией.</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="300"/>
        <source>No −1/2 slope region: the random walk is read at the first point.</source>
        <translation>Нет участка с наклоном −1/2: случайное блуждание взято по первой точке.</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="302"/>
        <source>The deviation still falls at the longest trusted τ (%1 s): the bias instability is an upper bound; record longer.</source>
        <translation>Девиация ещё убывает на наибольшем надёжном τ (%1 с): нестабильность смещения нуля — лишь оценка сверху; нужна более длинная запись.</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="306"/>
        <source>The minimum lies at %1 s; the dwell is held to %2…%3 s.</source>
        <translation>Минимум при %1 с; выдержка ограничена пределами %2…%3 с.</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="308"/>
        <source>%1 samples at %2 Hz.</source>
        <translation>%1 отсчётов с частотой %2 Гц.</translation>
    </message>
</context>
<context>
    <name>apsida::app::CompanyDefaultsDialog</name>
    <message>
        <location filename="../../app/desktop/CompanyDefaults.cpp" line="51"/>
        <source>Company defaults</source>
        <translation>Умолчания предприятия</translation>
    </message>
    <message>
        <location filename="../../app/desktop/CompanyDefaults.cpp" line="54"/>
        <source>Every log opened without a project starts with these; a project keeps its own settings.</source>
        <translation>С ними открывается каждый замер без проекта; проект хранит свои настройки.</translation>
    </message>
    <message>
        <location filename="../../app/desktop/CompanyDefaults.cpp" line="60"/>
        <source>°/10 m</source>
        <translation>°/10 м</translation>
    </message>
    <message>
        <location filename="../../app/desktop/CompanyDefaults.cpp" line="61"/>
        <source>°/30 m</source>
        <translation>°/30 м</translation>
    </message>
    <message>
        <location filename="../../app/desktop/CompanyDefaults.cpp" line="63"/>
        <source>Dogleg severity</source>
        <translation>Интенсивность искривления</translation>
    </message>
    <message>
        <location filename="../../app/desktop/CompanyDefaults.cpp" line="67"/>
        <source>Map grid</source>
        <translation>Картографическая проекция</translation>
    </message>
    <message>
        <location filename="../../app/desktop/CompanyDefaults.cpp" line="70"/>
        <source>as the system</source>
        <translation>как в системе</translation>
    </message>
    <message>
        <location filename="../../app/desktop/CompanyDefaults.cpp" line="74"/>
        <source>Language (from the next start)</source>
        <translation>Язык (со следующего запуска)</translation>
    </message>
</context>
<context>
    <name>apsida::app::GridChooser</name>
    <message>
        <location filename="../../app/desktop/GridChooser.cpp" line="28"/>
        <source>none (no grid coordinates)</source>
        <translation>нет (без плоских координат)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/GridChooser.cpp" line="29"/>
        <source>UTM, the wellhead&apos;s zone</source>
        <translation>UTM, зона устья</translation>
    </message>
    <message>
        <location filename="../../app/desktop/GridChooser.cpp" line="30"/>
        <source>UTM, zone…</source>
        <translation>UTM, зона…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/GridChooser.cpp" line="31"/>
        <source>Gauss–Krüger SK-42, the wellhead&apos;s zone</source>
        <translation>Гаусс–Крюгер СК-42, зона устья</translation>
    </message>
    <message>
        <location filename="../../app/desktop/GridChooser.cpp" line="32"/>
        <source>Gauss–Krüger SK-42, zone…</source>
        <translation>Гаусс–Крюгер СК-42, зона…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/GridChooser.cpp" line="33"/>
        <source>Gauss–Krüger GSK-2011, the wellhead&apos;s zone</source>
        <translation>Гаусс–Крюгер ГСК-2011, зона устья</translation>
    </message>
    <message>
        <location filename="../../app/desktop/GridChooser.cpp" line="34"/>
        <source>Gauss–Krüger GSK-2011, zone…</source>
        <translation>Гаусс–Крюгер ГСК-2011, зона…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/GridChooser.cpp" line="35"/>
        <source>EPSG code…</source>
        <translation>код EPSG…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/GridChooser.cpp" line="41"/>
        <source>north</source>
        <translation>северное</translation>
    </message>
    <message>
        <location filename="../../app/desktop/GridChooser.cpp" line="42"/>
        <source>south</source>
        <translation>южное</translation>
    </message>
    <message>
        <location filename="../../app/desktop/GridChooser.cpp" line="135"/>
        <source>Enter an EPSG code.</source>
        <translation>Введите код EPSG.</translation>
    </message>
    <message>
        <location filename="../../app/desktop/GridChooser.cpp" line="162"/>
        <source>Not usable here: %1</source>
        <translation>Здесь неприменима: %1</translation>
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
        <translation>Apsida</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="67"/>
        <source>Cancel</source>
        <translation>Отмена</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="116"/>
        <source>Stations</source>
        <translation>Точки</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="117"/>
        <source>Continuous points</source>
        <translation>Непрерывная съёмка</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="118"/>
        <source>Messages</source>
        <translation>Сообщения</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="143"/>
        <source>Run summary</source>
        <translation>Сводка по замеру</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="198"/>
        <source>Trajectory 3D</source>
        <translation>Траектория 3D</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="198"/>
        <source>Plan</source>
        <translation>План</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="198"/>
        <source>Vertical section</source>
        <translation>Вертикальный профиль</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="199"/>
        <source>Azimuth error</source>
        <translation>Погрешность азимута</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="199"/>
        <source>Whipstock</source>
        <translation>Отклонитель</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="199"/>
        <source>Raw log</source>
        <translation>Исходные данные</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="324"/>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="326"/>
        <source>Apsida[*]</source>
        <translation>Apsida[*]</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="326"/>
        <source>Apsida — %1[*]</source>
        <translation>Apsida — %1[*]</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="427"/>
        <source>The file was refused:

%1

Check it against the raw-log profile (sections ~V ~W ~C ~A; curves TIME, DEPT, GYRO, ACCX, ACCY, ACCZ, FRAM with their units; LATI and LONG in ~W).</source>
        <translation>Файл не принят:

%1

Проверьте его по профилю исходного файла (разделы ~V ~W ~C ~A; кривые TIME, DEPT, GYRO, ACCX, ACCY, ACCZ, FRAM с их единицами; LATI и LONG в ~W).</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="463"/>
        <source>Messages (%1)</source>
        <translation>Сообщения (%1)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="464"/>
        <source>Continuous points (%1)</source>
        <translation>Непрерывная съёмка (%1)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="34"/>
        <source>&amp;File</source>
        <translation>&amp;Файл</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="35"/>
        <source>&amp;Open log or project…</source>
        <translation>&amp;Открыть замер или проект…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="38"/>
        <source>Open &amp;recent</source>
        <translation>&amp;Недавние</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="41"/>
        <source>&amp;Save project</source>
        <translation>&amp;Сохранить проект</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="44"/>
        <source>Save project &amp;as…</source>
        <translation>Сохранить проект &amp;как…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="47"/>
        <source>Re&amp;process (read the log again)</source>
        <translation>Пере&amp;считать (прочитать замер заново)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="52"/>
        <source>Export the well &amp;passport (PDF)…</source>
        <translation>Экспорт &amp;паспорта скважины (PDF)…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="52"/>
        <source>Ctrl+Shift+P</source>
        <translation>Ctrl+Shift+P</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="56"/>
        <source>Export the well passport</source>
        <translation>Экспорт паспорта скважины</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="56"/>
        <source>passport.pdf</source>
        <translation>паспорт.pdf</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="56"/>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="61"/>
        <source>Pr&amp;int the passport…</source>
        <translation>Пе&amp;чать паспорта…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="64"/>
        <source>E&amp;xport</source>
        <translation>Э&amp;кспорт</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="65"/>
        <source>&amp;Everything to a folder…</source>
        <translation>&amp;Всё в папку…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="69"/>
        <source>Export the run&apos;s tables, exports and passport into</source>
        <translation>Таблицы, экспорт и паспорт замера — в папку</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="75"/>
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="78"/>
        <source>Survey table (CSV)…</source>
        <translation>Таблица инклинометрии (CSV)…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="79"/>
        <source>Processed LAS 2.0…</source>
        <translation>Обработанный LAS 2.0…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="80"/>
        <source>WITSML 1.4.1.1 trajectory…</source>
        <translation>Траектория WITSML 1.4.1.1…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="81"/>
        <source>The whole result (JSON)…</source>
        <translation>Весь результат (JSON)…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="89"/>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="223"/>
        <source>Export</source>
        <translation>Экспорт</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="96"/>
        <source>&amp;Quit</source>
        <translation>В&amp;ыход</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="99"/>
        <source>&amp;Edit</source>
        <translation>&amp;Правка</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="100"/>
        <source>&amp;Undo</source>
        <translation>&amp;Отменить</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="102"/>
        <source>&amp;Redo</source>
        <translation>&amp;Повторить</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="108"/>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="338"/>
        <source>&amp;Copy the selected rows</source>
        <translation>&amp;Копировать выбранные строки</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="119"/>
        <source>&amp;Well</source>
        <translation>&amp;Скважина</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="120"/>
        <source>&amp;Well and run data…</source>
        <translation>&amp;Данные скважины и замера…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="120"/>
        <source>Ctrl+D</source>
        <translation>Ctrl+D</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="123"/>
        <source>&amp;Station</source>
        <translation>&amp;Точка</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="126"/>
        <source>&amp;View</source>
        <translation>&amp;Вид</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="127"/>
        <source>&amp;Trajectory 3D</source>
        <translation>&amp;Траектория 3D</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="127"/>
        <source>&amp;Plan</source>
        <translation>&amp;План</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="127"/>
        <source>Vertical &amp;section</source>
        <translation>Вертикальный &amp;профиль</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="128"/>
        <source>&amp;Azimuth error</source>
        <translation>&amp;Погрешность азимута</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="128"/>
        <source>&amp;Whipstock</source>
        <translation>&amp;Отклонитель</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="128"/>
        <source>&amp;Raw log</source>
        <translation>&amp;Исходные данные</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="132"/>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="355"/>
        <source>Reset the &amp;zoom</source>
        <translation>Сбросить &amp;масштаб</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="143"/>
        <source>Error &amp;ellipses (95 %)</source>
        <translation>&amp;Эллипсы погрешностей (95 %)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="160"/>
        <source>Colour the path by &amp;dogleg severity</source>
        <translation>Цвет ствола по &amp;интенсивности искривления</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="161"/>
        <source>Colour the path by azimuth &amp;σ</source>
        <translation>Цвет ствола по σ &amp;азимута</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="175"/>
        <source>S&amp;ettings</source>
        <translation>&amp;Настройки</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="176"/>
        <source>&amp;Processing…</source>
        <translation>&amp;Обработка…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="178"/>
        <source>&amp;Company defaults…</source>
        <translation>Умолчания &amp;предприятия…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="181"/>
        <source>&amp;Tools</source>
        <translation>С&amp;ервис</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="182"/>
        <source>&amp;Allan deviation…</source>
        <translation>&amp;Девиация Аллана…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="184"/>
        <source>&amp;Plan a survey…</source>
        <translation>&amp;Программа инклинометрии…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="193"/>
        <source>&amp;Help</source>
        <translation>&amp;Справка</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="194"/>
        <source>&amp;About Apsida</source>
        <translation>&amp;О программе Apsida</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="197"/>
        <source>About Apsida</source>
        <translation>О программе Apsida</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="198"/>
        <source>Apsida %1: post-processing of one-axis gyroscopic inclinometer logs.

Qt %2, VTK %3.</source>
        <translation>Apsida %1: камеральная обработка данных гироинклинометра с одноосным ДУС.

Qt %2, VTK %3.</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="206"/>
        <source>Main</source>
        <translation>Основная</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="222"/>
        <source>Open</source>
        <translation>Открыть</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="222"/>
        <source>Save</source>
        <translation>Сохранить</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="222"/>
        <source>Reprocess</source>
        <translation>Пересчитать</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="223"/>
        <source>Passport</source>
        <translation>Паспорт</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="223"/>
        <source>Print</source>
        <translation>Печать</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="224"/>
        <source>Well data</source>
        <translation>Данные скважины</translation>
    </message>
    <message numerus="yes">
        <location filename="../../app/desktop/MainWindowActions.cpp" line="329"/>
        <source>Copied %n row(s).</source>
        <translation>
            <numerusform>Скопирована %n строка.</numerusform>
            <numerusform>Скопированы %n строки.</numerusform>
            <numerusform>Скопировано %n строк.</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="342"/>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="371"/>
        <source>Station %1</source>
        <translation>Точка %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="346"/>
        <source>Show in the raw log</source>
        <translation>Показать в исходных данных</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="360"/>
        <source>&amp;Copy the image</source>
        <translation>&amp;Копировать изображение</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="362"/>
        <source>&amp;Save the image…</source>
        <translation>&amp;Сохранить изображение…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="364"/>
        <source>Save the image</source>
        <translation>Сохранить изображение</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="365"/>
        <source>PNG (*.png)</source>
        <translation>PNG (*.png)</translation>
    </message>
    <message>
        <source>Apsida: post-processing of one-axis gyroscopic inclinometer logs.</source>
        <translation type="vanished">Apsida: камеральная обработка данных гироинклинометра с одноосным ДУС.</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="259"/>
        <source>&amp;Formula</source>
        <translation>&amp;Формула</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="264"/>
        <source>As the run (no override)</source>
        <translation>Как для всего замера (без правки)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="265"/>
        <source>auto: smaller σ of sin and tg</source>
        <translation>авто: меньшая σ из sin и tg</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="266"/>
        <source>rule: the paper&apos;s rule</source>
        <translation>правило: критерий статьи</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="269"/>
        <source>ml: maximum likelihood</source>
        <translation>ML: максимальное правдоподобие</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="270"/>
        <source>&amp;Quadrant</source>
        <translation>&amp;Четверть азимута</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="275"/>
        <source>As the run (the neighbouring stations decide)</source>
        <translation>Как в обработке (решают соседние точки)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="276"/>
        <source>The formulas&apos; branch A</source>
        <translation>Ветвь формул A</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="277"/>
        <source>The mirror 180° − A</source>
        <translation>Зеркальная 180° − A</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="278"/>
        <source>&amp;Exclude station</source>
        <translation>&amp;Исключить точку</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="285"/>
        <source>Exclude &amp;position</source>
        <translation>Исключить &amp;положение рамки</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="294"/>
        <source>Position %1</source>
        <translation>Положение %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="48"/>
        <source>Opening %1…</source>
        <translation>Открывается %1…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="396"/>
        <source>%1: %2 stations, %3 solved, %4 continuous spans</source>
        <translation>%1: точек %2, обработано %3, участков непрерывной съёмки %4</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="423"/>
        <source>Cancelled.</source>
        <translation>Отменено.</translation>
    </message>
    <message>
        <source>The file was refused:

%1

Check it against the raw-log profile (sections ~V ~W ~C ~A; curves TIME, DEPT, GYRO, ACCX, ACCY, ACCZ, FRAM with their units; LATI and LONG in ~W). A log without LATI opens once a latitude is set in Settings ▸ Processing.</source>
        <translation type="vanished">Файл не принят:

%1

Проверьте его по профилю исходного файла (разделы ~V ~W ~C ~A; кривые TIME, DEPT, GYRO, ACCX, ACCY, ACCZ, FRAM с их единицами; LATI и LONG в ~W). Файл без LATI откроется, если задать широту в «Настройки ▸ Обработка».</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="431"/>
        <source>Processing failed:

%1</source>
        <translation>Обработка не удалась:

%1</translation>
    </message>
    <message>
        <source>Apsida — %1</source>
        <translation type="vanished">Apsida — %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="43"/>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="57"/>
        <source>Processing…</source>
        <translation>Обработка…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="78"/>
        <source>solved again</source>
        <translation>снова обработана</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="78"/>
        <source>now rejected</source>
        <translation>теперь отбракована</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="85"/>
        <source>azimuth %1 → %2</source>
        <translation>азимут %1 → %2</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="87"/>
        <source>inclination %1 → %2</source>
        <translation>зенитный угол %1 → %2</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="90"/>
        <source>formula changed</source>
        <translation>сменилась формула</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="96"/>
        <source>station %1 (%2)</source>
        <translation>точку %1 (%2)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="102"/>
        <source>%1 also changed %2</source>
        <translation>%1 изменила также %2</translation>
    </message>
    <message numerus="yes">
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="104"/>
        <source> and %n more station(s)</source>
        <translation>
            <numerusform> и ещё %n точку</numerusform>
            <numerusform> и ещё %n точки</numerusform>
            <numerusform> и ещё %n точек</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="112"/>
        <source>Formula of station %1</source>
        <translation>Формула точки %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="122"/>
        <source>Exclude station %1</source>
        <translation>Исключить точку %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="123"/>
        <source>Include station %1</source>
        <translation>Вернуть точку %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="134"/>
        <source>Quadrant of station %1</source>
        <translation>Четверть азимута точки %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="148"/>
        <source>Position %1 of station %2</source>
        <translation>Положение %1 точки %2</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="157"/>
        <source>Processing settings</source>
        <translation>Параметры обработки</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="174"/>
        <source>Well and run data</source>
        <translation>Данные скважины и замера</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="182"/>
        <source>Company defaults saved: they apply to the next log opened.</source>
        <translation>Умолчания предприятия сохранены: они действуют для следующего открытого замера.</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="190"/>
        <source>Latitude of the wellhead</source>
        <translation>Широта устья</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="191"/>
        <source>%1 gives no latitude (~W LATI). The wellhead&apos;s latitude, which the Earth&apos;s rate needs, in degrees (north positive):</source>
        <translation>В %1 нет широты (~W LATI). Широта устья, нужная для угловой скорости Земли, в градусах (северная — положительная):</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="199"/>
        <source>%1 not opened: it needs a latitude.</source>
        <translation>%1 не открыт: нужна широта.</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowEdits.cpp" line="217"/>
        <source>Processing %1…</source>
        <translation>Обработка %1…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="89"/>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="90"/>
        <source>Could not export: %1</source>
        <translation>Не удалось экспортировать: %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="84"/>
        <source>Wrote %1</source>
        <translation>Записано: %1</translation>
    </message>
    <message>
        <source>estimator %1
formula %2
step %3 m
grid %4
%5</source>
        <translation type="vanished">оценка %1
формула %2
шаг %3 м
проекция %4
%5</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="72"/>
        <source>Reading %1 again…</source>
        <translation>Повторное чтение %1…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="130"/>
        <source>The passport went to %1.</source>
        <translation>Паспорт отправлен на %1.</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="136"/>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="137"/>
        <source>Could not print: %1</source>
        <translation>Не удалось напечатать: %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="146"/>
        <source>Well passport</source>
        <translation>Паспорт скважины</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="173"/>
        <source>Saved %1</source>
        <translation>Сохранено: %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="178"/>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="179"/>
        <source>Could not save: %1</source>
        <translation>Не удалось сохранить: %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="207"/>
        <source>The run has changes that are not saved in a project.</source>
        <translation>В замере есть изменения, не сохранённые в проекте.</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="210"/>
        <source>Save them before going on?</source>
        <translation>Сохранить их, прежде чем продолжить?</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="224"/>
        <source>Open a raw log or a project</source>
        <translation>Открыть замер или проект</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="225"/>
        <source>Raw logs and projects (*.las *.LAS *.apsida);;All files (*)</source>
        <translation>Замеры и проекты (*.las *.LAS *.apsida);;Все файлы (*)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="237"/>
        <source>Save the project</source>
        <translation>Сохранить проект</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowFiles.cpp" line="238"/>
        <source>Apsida projects (*.apsida)</source>
        <translation>Проекты Apsida (*.apsida)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="152"/>
        <source>P&amp;lanned survey</source>
        <translation>&amp;Программа инклинометрии</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindowActions.cpp" line="186"/>
        <source>&amp;Close the plan</source>
        <translation>&amp;Закрыть программу</translation>
    </message>
</context>
<context>
    <name>apsida::app::PlanDialog</name>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="35"/>
        <location filename="../../app/desktop/PlanDialog.cpp" line="179"/>
        <source>Plan a survey</source>
        <translation>Программа инклинометрии</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="38"/>
        <source>Browse…</source>
        <translation>Обзор…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="53"/>
        <location filename="../../app/desktop/PlanDialog.cpp" line="58"/>
        <source>not bounded</source>
        <translation>не задан</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="60"/>
        <source>Point survey</source>
        <translation>Точечный замер</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="61"/>
        <source>Continuous survey</source>
        <translation>Непрерывный замер</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="64"/>
        <source>Planned path (CSV):</source>
        <translation>Проектный профиль (CSV):</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="65"/>
        <source>Latitude:</source>
        <translation>Широта:</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="66"/>
        <source>Tolerance, 95 % horizontal at TD:</source>
        <translation>Допуск на забое, 95 %, по горизонтали:</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="67"/>
        <source>Tolerance, 95 % TVD at TD:</source>
        <translation>Допуск на забое, 95 %, по вертикали:</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="68"/>
        <source>Mode:</source>
        <translation>Режим:</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="70"/>
        <source>Plan</source>
        <translation>Рассчитать программу</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="75"/>
        <source>Kind</source>
        <translation>Вид</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="75"/>
        <location filename="../../app/desktop/PlanDialog.cpp" line="90"/>
        <source>MD, m</source>
        <translation>Глубина, м</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="75"/>
        <source>Positions</source>
        <translation>Положений</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="75"/>
        <source>Dwell, s</source>
        <translation>Выдержка, с</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="76"/>
        <source>Formula</source>
        <translation>Формула</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="76"/>
        <source>σ azimuth, °</source>
        <translation>σ азимута, °</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="76"/>
        <source>Note</source>
        <translation>Примечание</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="136"/>
        <source>Open a planned path</source>
        <translation>Открыть проектный профиль</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="137"/>
        <source>Survey CSV (*.csv);;All files (*)</source>
        <translation>Таблица инклинометрии CSV (*.csv);;Все файлы (*)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="292"/>
        <source>initial station</source>
        <translation>начальная точка</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="295"/>
        <source>closing station at TD</source>
        <translation>замыкающая точка на забое</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="298"/>
        <source>quadrant-weak: add one more position</source>
        <translation>слабый квадрант: добавить ещё одно положение</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="301"/>
        <source>quadrant-weak: survey a firm station nearer</source>
        <translation>слабый квадрант: ближе надёжная соседняя точка</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="304"/>
        <source>intermediate station: bounds the drift</source>
        <translation>промежуточная точка: ограничивает дрейф</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="307"/>
        <source>after the near-vertical stretch</source>
        <translation>после почти вертикального участка</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="312"/>
        <source>station</source>
        <translation>точка</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="319"/>
        <source>span</source>
        <translation>интервал</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="321"/>
        <source>continuous to %1 m at %2 m/s at most</source>
        <translation>непрерывно до %1 м, не быстрее %2 м/с</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="327"/>
        <source>Predicted at TD %1 m (relative to the first station): 95 % ellipse %2 × %3 m, TVD ± %4 m; minimum curvature&apos;s error %5 m. Rig time %6 h %7 min.</source>
        <translation>Прогноз на забое %1 м (относительно первой точки): эллипс 95 % %2 × %3 м, по вертикали ± %4 м; погрешность метода минимальной кривизны %5 м. Время на скважине %6 ч %7 мин.</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="335"/>
        <source>The programme meets the tolerance.</source>
        <translation>Программа обеспечивает допуск.</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="336"/>
        <source>No programme within the tool&apos;s limits meets the tolerance.</source>
        <translation>Ни одна программа в пределах возможностей прибора не обеспечивает допуск.</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="339"/>
        <source>Binding: the TVD tolerance.</source>
        <translation>Определяющее ограничение: допуск по вертикали.</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="340"/>
        <source>Binding: the horizontal tolerance.</source>
        <translation>Определяющее ограничение: допуск по горизонтали.</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="345"/>
        <source>Chance within the horizontal tolerance: %1 %.</source>
        <translation>Вероятность попасть в допуск по горизонтали: %1&#xa0;%.</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="349"/>
        <source>Chance within the TVD tolerance: %1 %.</source>
        <translation>Вероятность попасть в допуск по вертикали: %1&#xa0;%.</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="86"/>
        <source>Predicted against achieved (the open run)</source>
        <translation>Прогноз и фактическая точность (открытый замер)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="90"/>
        <source>Semi-major
95 %, m
predicted</source>
        <translation>Большая ось
95 %, м
прогноз</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="90"/>
        <location filename="../../app/desktop/PlanDialog.cpp" line="91"/>
        <location filename="../../app/desktop/PlanDialog.cpp" line="92"/>
        <source>achieved</source>
        <translation>факт</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="91"/>
        <source>Semi-minor
95 %, m
predicted</source>
        <translation>Малая ось
95 %, м
прогноз</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="91"/>
        <source>TVD
95 %, m
predicted</source>
        <translation>Вертикаль
95 %, м
прогноз</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="92"/>
        <source>σ azimuth,
°
predicted</source>
        <translation>σ азимута,
°
прогноз</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="106"/>
        <source>Close the plan</source>
        <translation>Закрыть программу</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="213"/>
        <source>Open and process a run to see its achieved accuracy beside the plan&apos;s prediction.</source>
        <translation>Откройте и обработайте замер, чтобы сравнить его точность с прогнозом программы.</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="222"/>
        <source>The run states no accuracy over the plan&apos;s depths: nothing to compare.</source>
        <translation>Для глубин программы точность замера не оценена: сравнивать нечего.</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="245"/>
        <source>TD %1</source>
        <translation>забой %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="252"/>
        <source>The plan was made without a tolerance: no verdict.</source>
        <translation>Программа рассчитана без допуска: заключения нет.</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="256"/>
        <source>At the run&apos;s TD the achieved accuracy is within the plan&apos;s tolerance: the run met the plan&apos;s tolerance.</source>
        <translation>На забое замера фактическая точность в пределах допуска программы: замер выполнен с заданной точностью.</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="261"/>
        <source>At the run&apos;s TD the achieved TVD 95 % exceeds the plan&apos;s tolerance: the run did not meet the plan&apos;s tolerance.</source>
        <translation>На забое замера фактическая погрешность по вертикали (95 %) больше допуска программы: заданная точность не достигнута.</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="263"/>
        <source>At the run&apos;s TD the achieved 95 % semi-major axis exceeds the plan&apos;s tolerance: the run did not meet the plan&apos;s tolerance.</source>
        <translation>На забое замера фактическая большая полуось эллипса 95 % больше допуска программы: заданная точность не достигнута.</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="269"/>
        <source>The run stops short of the plan&apos;s TD (%1 m).</source>
        <translation>Замер не доходит до проектного забоя (%1 м).</translation>
    </message>
    <message>
        <location filename="../../app/desktop/PlanDialog.cpp" line="52"/>
        <location filename="../../app/desktop/PlanDialog.cpp" line="57"/>
        <source> m</source>
        <translation> м</translation>
    </message>
    <message>
        <source>The predicted 1σ azimuth of every station that has one (stations solved as vertical have none).</source>
        <translation>Прогнозная σ азимута (1σ) каждой точки, где азимут определён (у точек, решённых как вертикальные, его нет).</translation>
    </message>
    <message>
        <source>the project&apos;s tool model</source>
        <translation>модель прибора проекта</translation>
    </message>
    <message>
        <source>Tolerance, σ azimuth per station:</source>
        <translation>Допуск, σ азимута каждой точки:</translation>
    </message>
    <message>
        <source>Tool model (JSON):</source>
        <translation>Модель прибора (JSON):</translation>
    </message>
    <message>
        <source>Save programme…</source>
        <translation>Сохранить программу…</translation>
    </message>
    <message>
        <source>programme.csv, predicted-accuracy.csv and programme.pdf into a folder, as apsida-cli plan writes them</source>
        <translation>programme.csv, predicted-accuracy.csv и programme.pdf в папку — те же файлы, что пишет apsida-cli plan</translation>
    </message>
    <message>
        <source>not read</source>
        <translation>не прочитана</translation>
    </message>
    <message>
        <source>Choose a tool model</source>
        <translation>Выбор модели прибора</translation>
    </message>
    <message>
        <source>Tool models (*.json);;All files (*)</source>
        <translation>Модели прибора (*.json);;Все файлы (*)</translation>
    </message>
    <message>
        <source>Save the programme into</source>
        <translation>Сохранить программу в папку</translation>
    </message>
    <message>
        <source>Could not save: %1</source>
        <translation>Не удалось сохранить: %1</translation>
    </message>
    <message>
        <source>Largest station σ azimuth %1° (at %2 m) against %3°.</source>
        <translation>Наибольшая σ азимута точки %1° (на глубине %2 м) при допуске %3°.</translation>
    </message>
    <message>
        <source>Binding: the azimuth tolerance.</source>
        <translation>Определяющее ограничение: допуск по азимуту.</translation>
    </message>
</context>
<context>
    <name>apsida::app::RunMessages</name>
    <message>
        <location filename="../../app/desktop/RunMessages.cpp" line="38"/>
        <source>line %1</source>
        <translation>строка %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/RunMessages.cpp" line="38"/>
        <source>log</source>
        <translation>замер</translation>
    </message>
    <message>
        <location filename="../../app/desktop/RunMessages.cpp" line="48"/>
        <location filename="../../app/desktop/RunMessages.cpp" line="70"/>
        <source>run</source>
        <translation>замер</translation>
    </message>
    <message>
        <location filename="../../app/desktop/RunMessages.cpp" line="52"/>
        <location filename="../../app/desktop/RunMessages.cpp" line="55"/>
        <source>station %1</source>
        <translation>точка %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/RunMessages.cpp" line="56"/>
        <source>rejected: %1</source>
        <translation>отбракована: %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/RunMessages.cpp" line="61"/>
        <location filename="../../app/desktop/RunMessages.cpp" line="66"/>
        <source>span %1</source>
        <translation>участок %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/RunMessages.cpp" line="62"/>
        <source>not solved: %1</source>
        <translation>не обработан: %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/RunMessages.cpp" line="71"/>
        <source>accuracy not stated: %1</source>
        <translation>точность не указана: %1</translation>
    </message>
</context>
<context>
    <name>apsida::app::SettingsDialog</name>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="16"/>
        <source>Processing settings</source>
        <translation>Параметры обработки</translation>
    </message>
    <message>
        <source>override the log&apos;s LATI</source>
        <translation type="vanished">вместо LATI из файла</translation>
    </message>
    <message>
        <source>Latitude</source>
        <translation type="vanished">Широта</translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="19"/>
        <source>least squares (lsq)</source>
        <translation>наименьшие квадраты (LSQ)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="20"/>
        <source>corrected closed form</source>
        <translation>исправленная формула</translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="21"/>
        <source>the paper&apos;s closed form</source>
        <translation>формула статьи</translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="24"/>
        <source>Estimator</source>
        <translation>Оценка составляющих</translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="27"/>
        <source>auto: smaller σ of sin and tg</source>
        <translation>авто: меньшая σ из sin и tg</translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="28"/>
        <source>rule: the paper&apos;s rule</source>
        <translation>правило: критерий статьи</translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="31"/>
        <source>ml: maximum likelihood</source>
        <translation>ML: максимальное правдоподобие</translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="34"/>
        <source>Azimuth formula</source>
        <translation>Формула азимута</translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="37"/>
        <source>°/10 m</source>
        <translation>°/10 м</translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="38"/>
        <source>°/30 m</source>
        <translation>°/30 м</translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="40"/>
        <source>Dogleg severity</source>
        <translation>Интенсивность искривления</translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="44"/>
        <source> m</source>
        <translation> м</translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="46"/>
        <source>Output step of continuous spans</source>
        <translation>Шаг выдачи непрерывной съёмки</translation>
    </message>
    <message>
        <source>utm, utm:43N, gk-sk42, gk-sk42:13, gk-gsk2011, EPSG:28413 or none</source>
        <translation type="vanished">utm, utm:43N, gk-sk42, gk-sk42:13, gk-gsk2011, EPSG:28413 или none</translation>
    </message>
    <message>
        <source>Map grid</source>
        <translation type="vanished">Картографическая проекция</translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="48"/>
        <source>do not close continuous spans on the next station</source>
        <translation>не увязывать непрерывную съёмку по следующей точке</translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="50"/>
        <source>Continuous spans</source>
        <translation>Непрерывная съёмка</translation>
    </message>
</context>
<context>
    <name>apsida::app::ToolModelEditor</name>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="35"/>
        <source>Gyro angle random walk, °/√h</source>
        <translation>Случайное блуждание угла ДУС, °/√ч</translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="37"/>
        <source>Gyro bias (run to run), °/h</source>
        <translation>Смещение нуля ДУС (от запуска к запуску), °/ч</translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="39"/>
        <source>Gyro bias trend, °/h per hour</source>
        <translation>Тренд смещения нуля ДУС, °/ч за час</translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="41"/>
        <source>Gyro bias instability (Gauss–Markov σ), °/h</source>
        <translation>Нестабильность смещения нуля ДУС (σ процесса Гаусса–Маркова), °/ч</translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="43"/>
        <source>Its correlation time τ, s</source>
        <translation>Её время корреляции τ, с</translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="45"/>
        <source>Gyro bias temperature coefficient, °/h per °C</source>
        <translation>Температурный коэффициент смещения нуля ДУС, °/ч на °C</translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="47"/>
        <source>About the temperature, °C</source>
        <translation>Относительно температуры, °C</translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="49"/>
        <source>Gyro g-sensitivity residual per axis, °/h per g</source>
        <translation>Остаточная g-чувствительность ДУС по оси, °/ч на g</translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="51"/>
        <source>Gyro scale factor, ppm</source>
        <translation>Погрешность масштаба ДУС, млн⁻¹</translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="53"/>
        <source>Gyro input axis misalignment towards y, °</source>
        <translation>Перекос оси чувствительности ДУС к оси Y, °</translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="55"/>
        <source>Gyro input axis misalignment towards z, °</source>
        <translation>Перекос оси чувствительности ДУС к оси Z, °</translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="57"/>
        <source>Accelerometer bias per axis, g</source>
        <translation>Смещение нуля акселерометра по оси, g</translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="59"/>
        <source>Accelerometer noise per sample, g</source>
        <translation>Шум акселерометра на отсчёт, g</translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="61"/>
        <source>Accelerometer scale factor per axis, ppm</source>
        <translation>Погрешность масштаба акселерометра по оси, млн⁻¹</translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="63"/>
        <source>Frame indexing per position, °</source>
        <translation>Погрешность установки рамки в положении, °</translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="65"/>
        <source>Frame angle sensor step, °</source>
        <translation>Дискретность датчика угла рамки, °</translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="67"/>
        <source>Cable depth scale factor, ppm</source>
        <translation>Погрешность масштаба глубины по кабелю, млн⁻¹</translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="69"/>
        <source>Cable depth offset, m</source>
        <translation>Смещение глубины по кабелю, м</translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="71"/>
        <source>Wellhead latitude, °</source>
        <translation>Широта устья, °</translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="73"/>
        <source>Frame turn of 90°, s</source>
        <translation>Поворот рамки на 90°, с</translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="75"/>
        <source>Settling after a turn, s</source>
        <translation>Успокоение после поворота, с</translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="77"/>
        <source>Shortest dwell per position, s</source>
        <translation>Наименьшая выдержка в положении, с</translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="79"/>
        <source>Longest dwell per position, s</source>
        <translation>Наибольшая выдержка в положении, с</translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="81"/>
        <source>Slowest logging speed, m/s</source>
        <translation>Наименьшая скорость спуска-подъёма, м/с</translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="83"/>
        <source>Fastest logging speed, m/s</source>
        <translation>Наибольшая скорость спуска-подъёма, м/с</translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="85"/>
        <source>Sampling rate, Hz</source>
        <translation>Частота опроса, Гц</translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="90"/>
        <source>Tool model (1σ of the data sheet; the tool&apos;s limits)</source>
        <translation>Модель прибора (1σ по паспорту прибора; ограничения прибора)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="94"/>
        <source>Name</source>
        <translation>Название</translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="120"/>
        <source>Load…</source>
        <translation>Загрузить…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="121"/>
        <source>Save as…</source>
        <translation>Сохранить как…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="122"/>
        <source>Data sheet defaults</source>
        <translation>Значения паспорта прибора</translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="152"/>
        <source>Load a tool model</source>
        <translation>Загрузить модель прибора</translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="153"/>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="165"/>
        <source>Tool models (*.json)</source>
        <translation>Модели прибора (*.json)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="159"/>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="171"/>
        <source>Apsida</source>
        <translation>Apsida</translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="159"/>
        <source>Could not load: %1</source>
        <translation>Не удалось загрузить: %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="164"/>
        <source>Save the tool model</source>
        <translation>Сохранить модель прибора</translation>
    </message>
    <message>
        <location filename="../../app/desktop/ToolModelEditor.cpp" line="171"/>
        <source>Could not save: %1</source>
        <translation>Не удалось сохранить: %1</translation>
    </message>
</context>
<context>
    <name>apsida::app::WellDataDialog</name>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="48"/>
        <source>Well and run data</source>
        <translation>Данные скважины и замера</translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="49"/>
        <source> m</source>
        <translation> м</translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="55"/>
        <source>Wellhead and map grid</source>
        <translation>Устье и картографическая проекция</translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="58"/>
        <source>instead of the log&apos;s LATI (%1°)</source>
        <translation>вместо LATI замера (%1°)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="59"/>
        <source>the log has no LATI: required</source>
        <translation>в замере нет LATI: обязательно</translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="69"/>
        <source>Latitude</source>
        <translation>Широта</translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="70"/>
        <source>Longitude</source>
        <translation>Долгота</translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="75"/>
        <source>Map grid</source>
        <translation>Картографическая проекция</translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="78"/>
        <source>Tie-on (where the survey joins a known path)</source>
        <translation>Привязка (где съёмка продолжает известный ствол)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="80"/>
        <source>tie the first station on to</source>
        <translation>привязать первую точку к</translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="86"/>
        <source>with its direction</source>
        <translation>с направлением ствола</translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="91"/>
        <source>MD</source>
        <translation>L</translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="93"/>
        <source>TVD</source>
        <translation>H</translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="95"/>
        <source>North</source>
        <translation>Север</translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="97"/>
        <source>East</source>
        <translation>Восток</translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="100"/>
        <source>Inclination</source>
        <translation>Зенитный угол</translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="102"/>
        <source>Azimuth</source>
        <translation>Азимут</translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="115"/>
        <source>For the passport</source>
        <translation>Для паспорта</translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="118"/>
        <source>instead of the log&apos;s EKB (%1 m)</source>
        <translation>вместо EKB замера (%1 м)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="120"/>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="151"/>
        <source>the log has none</source>
        <translation>в замере нет</translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="129"/>
        <source>Rotary table / KB elevation</source>
        <translation>Альтитуда стола ротора</translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="130"/>
        <source>instead of the bottom&apos;s direction</source>
        <translation>вместо направления на забой</translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="138"/>
        <source>Vertical section azimuth</source>
        <translation>Азимут вертикального профиля</translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="142"/>
        <source>Pad</source>
        <translation>Куст</translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="146"/>
        <source>Crew</source>
        <translation>Партия (исполнители)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="152"/>
        <source>instead of the log&apos;s CALD (%1)</source>
        <translation>вместо даты поверки в замере (%1)</translation>
    </message>
    <message>
        <source>yyyy-mm-dd</source>
        <translation type="vanished">гггг-мм-дд</translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="169"/>
        <source>Calibration date</source>
        <translation>Дата поверки</translation>
    </message>
    <message>
        <location filename="../../app/desktop/WellDataDialog.cpp" line="170"/>
        <source>Empty fields keep the log&apos;s values (shown greyed).</source>
        <translation>Пустые поля оставляют значения замера (показаны серым).</translation>
    </message>
</context>
<context>
    <name>apsida::views::AllanScene</name>
    <message>
        <location filename="../../views/AllanScene.cpp" line="102"/>
        <source>°/h</source>
        <translation>°/ч</translation>
    </message>
    <message>
        <location filename="../../views/AllanScene.cpp" line="102"/>
        <source>mg</source>
        <translation>мg</translation>
    </message>
    <message>
        <location filename="../../views/AllanScene.cpp" line="127"/>
        <source>Allan deviation</source>
        <translation>Девиация Аллана</translation>
    </message>
    <message>
        <location filename="../../views/AllanScene.cpp" line="135"/>
        <source>white noise N/√τ</source>
        <translation>белый шум N/√τ</translation>
    </message>
    <message>
        <location filename="../../views/AllanScene.cpp" line="141"/>
        <source>bias instability floor 0.664 B</source>
        <translation>нестабильность смещения нуля 0.664 B</translation>
    </message>
    <message>
        <location filename="../../views/AllanScene.cpp" line="148"/>
        <source>advised dwell</source>
        <translation>рекомендуемая выдержка</translation>
    </message>
    <message>
        <location filename="../../views/AllanScene.cpp" line="151"/>
        <source>σ of a position mean</source>
        <translation>σ среднего в положении</translation>
    </message>
    <message>
        <location filename="../../views/AllanScene.cpp" line="160"/>
        <source>Averaging time τ, s</source>
        <translation>Время осреднения τ, с</translation>
    </message>
    <message>
        <location filename="../../views/AllanScene.cpp" line="161"/>
        <source>Allan deviation, %1</source>
        <translation>Девиация Аллана, %1</translation>
    </message>
    <message>
        <location filename="../../views/AllanScene.cpp" line="173"/>
        <source>ARW %1 °/√h</source>
        <translation>ARW %1 °/√ч</translation>
    </message>
    <message>
        <location filename="../../views/AllanScene.cpp" line="174"/>
        <source>VRW %1 mg·√h</source>
        <translation>VRW %1 мg·√ч</translation>
    </message>
    <message>
        <location filename="../../views/AllanScene.cpp" line="175"/>
        <source>%1: %2, B %3 %4, dwell %5 s</source>
        <translation>%1: %2, B %3 %4, выдержка %5 с</translation>
    </message>
</context>
<context>
    <name>apsida::views::AzimuthErrorScene</name>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="233"/>
        <source>expected ±2σ (both runs, shared tool constants once)</source>
        <translation>ожидаемые ±2σ (оба рейса, общие постоянные прибора один раз)</translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="235"/>
        <source>acceptance of the trade (±1°, ±5° below 10°)</source>
        <translation>допуск по нормам (±1°, ±5° при зенитном угле меньше 10°)</translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="261"/>
        <source>out − in, inside ±2σ</source>
        <translation>подъём − спуск, в пределах ±2σ</translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="264"/>
        <source>out − in, outside ±2σ</source>
        <translation>подъём − спуск, вне ±2σ</translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="96"/>
        <source>MD, m</source>
        <translation>Глубина по стволу, м</translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="165"/>
        <source>continuous σ</source>
        <translation>σ непрерывной съёмки</translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="183"/>
        <source>sin</source>
        <translation>sin</translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="185"/>
        <source>tg</source>
        <translation>tg</translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="187"/>
        <source>ml</source>
        <translation>ML</translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="189"/>
        <source>vertical (heading σ)</source>
        <translation>вертикаль (σ азимута метки)</translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="196"/>
        <source>Azimuth σ, deg</source>
        <translation>σ азимута, °</translation>
    </message>
    <message>
        <source>tolerance</source>
        <translation type="vanished">допуск</translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="261"/>
        <source>out − in, accepted</source>
        <translation>подъём − спуск, в допуске</translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="264"/>
        <source>out − in, outside</source>
        <translation>подъём − спуск, вне допуска</translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="266"/>
        <source>Azimuth out − in, deg</source>
        <translation>Азимут: подъём − спуск, °</translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="270"/>
        <source>No second pass to compare</source>
        <translation>Нет второго прохода для сравнения</translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="257"/>
        <source>±σ predicted</source>
        <translation>±σ расчётная</translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="258"/>
        <source>error against the truth file</source>
        <translation>погрешность по файлу истинных значений</translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="267"/>
        <source>Azimuth error, deg</source>
        <translation>Погрешность азимута, °</translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="268"/>
        <source>Azimuth error, out − in, deg</source>
        <translation>Погрешность азимута, подъём − спуск, °</translation>
    </message>
</context>
<context>
    <name>apsida::views::AzimuthErrorView</name>
    <message>
        <location filename="../../views/AzimuthErrorView.cpp" line="170"/>
        <source>Continuous point
MD %1 m
azimuth σ %2°</source>
        <translation>Точка непрерывной съёмки
L %1 м
σ азимута %2°</translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorView.cpp" line="176"/>
        <source>Station %1
MD %2 m
vertical: heading σ %3°</source>
        <translation>Точка %1
L %2 м
вертикаль: σ азимута метки %3°</translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorView.cpp" line="179"/>
        <source>Station %1
MD %2 m
azimuth σ %3°, formula %4</source>
        <translation>Точка %1
L %2 м
σ азимута %3°, формула %4</translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorView.cpp" line="187"/>
        <source>MD %1 m
azimuth out − in %2°, expected ±%3°</source>
        <translation>L %1 м
азимут, подъём − спуск %2°, ожидается ±%3°</translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorView.cpp" line="188"/>
        <source>MD %1 m
azimuth out − in %2°, tolerance ±%3°</source>
        <translation>L %1 м
азимут, подъём − спуск %2°, допуск ±%3°</translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorView.cpp" line="193"/>
        <source>MD %1 m
azimuth error against the truth %2°, σ %3°</source>
        <translation>L %1 м
погрешность азимута по истинным значениям %2°, σ %3°</translation>
    </message>
</context>
<context>
    <name>apsida::views::ContinuousTableModel</name>
    <message>
        <location filename="../../views/ContinuousTableModel.cpp" line="85"/>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location filename="../../views/ContinuousTableModel.cpp" line="87"/>
        <source>in</source>
        <translation>спуск</translation>
    </message>
    <message>
        <location filename="../../views/ContinuousTableModel.cpp" line="87"/>
        <source>out</source>
        <translation>подъём</translation>
    </message>
    <message>
        <location filename="../../views/ContinuousTableModel.cpp" line="97"/>
        <source>bridged</source>
        <translation>перекрыта</translation>
    </message>
    <message>
        <location filename="../../views/ContinuousTableModel.cpp" line="117"/>
        <source>Span</source>
        <translation>Участок</translation>
    </message>
    <message>
        <location filename="../../views/ContinuousTableModel.cpp" line="119"/>
        <source>MD, m</source>
        <translation>L, м</translation>
    </message>
    <message>
        <location filename="../../views/ContinuousTableModel.cpp" line="121"/>
        <source>Inclination, °</source>
        <translation>Зенитный угол, °</translation>
    </message>
    <message>
        <location filename="../../views/ContinuousTableModel.cpp" line="123"/>
        <source>Azimuth, °</source>
        <translation>Азимут, °</translation>
    </message>
    <message>
        <location filename="../../views/ContinuousTableModel.cpp" line="125"/>
        <source>σ azimuth, °</source>
        <translation>σ азимута, °</translation>
    </message>
    <message>
        <location filename="../../views/ContinuousTableModel.cpp" line="127"/>
        <source>Bridged</source>
        <translation>Перекрыта</translation>
    </message>
    <message>
        <location filename="../../views/ContinuousTableModel.cpp" line="129"/>
        <source>QC</source>
        <translation>Контроль</translation>
    </message>
</context>
<context>
    <name>apsida::views::MessagesModel</name>
    <message>
        <location filename="../../views/MessagesModel.cpp" line="48"/>
        <source>Where</source>
        <translation>Где</translation>
    </message>
    <message>
        <location filename="../../views/MessagesModel.cpp" line="50"/>
        <source>Time, s</source>
        <translation>Время, с</translation>
    </message>
    <message>
        <location filename="../../views/MessagesModel.cpp" line="52"/>
        <source>Message</source>
        <translation>Сообщение</translation>
    </message>
</context>
<context>
    <name>apsida::views::RawLogScene</name>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="51"/>
        <source>gyro, deg/h</source>
        <translation>ДУС, °/ч</translation>
    </message>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="52"/>
        <source>frame angle, deg</source>
        <translation>угол рамки, °</translation>
    </message>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="53"/>
        <source>depth, m</source>
        <translation>глубина, м</translation>
    </message>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="54"/>
        <source>accel X, g</source>
        <translation>акселерометр X, g</translation>
    </message>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="55"/>
        <source>accel Y, g</source>
        <translation>акселерометр Y, g</translation>
    </message>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="56"/>
        <source>accel Z, g</source>
        <translation>акселерометр Z, g</translation>
    </message>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="57"/>
        <source>temperature, C</source>
        <translation>температура, °C</translation>
    </message>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="135"/>
        <source>Gyro rate, deg/h</source>
        <translation>ДУС, °/ч</translation>
    </message>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="136"/>
        <source>Frame angle, deg</source>
        <translation>Рамка, °</translation>
    </message>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="137"/>
        <source>Depth, m</source>
        <translation>Глубина, м</translation>
    </message>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="138"/>
        <source>Accelerometers, g</source>
        <translation>ИУТ, g</translation>
    </message>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="140"/>
        <source>Temperature, °C</source>
        <translation>T, °C</translation>
    </message>
    <message>
        <source>Temperature, C</source>
        <translation type="vanished">T, °C</translation>
    </message>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="222"/>
        <source>Time, s</source>
        <translation>Время, с</translation>
    </message>
</context>
<context>
    <name>apsida::views::RawLogView</name>
    <message>
        <location filename="../../views/RawLogView.cpp" line="155"/>
        <source>t %1 s, MD %2 m
gyro %3 °/h, frame %4°
accel %5, %6, %7 g</source>
        <translation>t %1 с, L %2 м
ДУС %3 °/ч, рамка %4°
акселерометры %5, %6, %7 g</translation>
    </message>
    <message>
        <location filename="../../views/RawLogView.cpp" line="161"/>
        <source>
temperature %1 °C</source>
        <translation>
температура %1 °C</translation>
    </message>
    <message>
        <location filename="../../views/RawLogView.cpp" line="164"/>
        <source>
station %1</source>
        <translation>
точка %1</translation>
    </message>
</context>
<context>
    <name>apsida::views::RunSummaryPanel</name>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="112"/>
        <source>%1 of %2 within the expected ±2σ of both runs (the tool&apos;s constants counted once)</source>
        <translation>%1 из %2 в пределах ожидаемых ±2σ обоих рейсов (постоянные прибора учтены один раз)</translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="26"/>
        <source>Stations</source>
        <translation>Точки</translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="26"/>
        <source>Continuous</source>
        <translation>Непрерывная</translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="27"/>
        <source>In / out</source>
        <translation>Спуск / подъём</translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="27"/>
        <source>QC</source>
        <translation>Контроль</translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="28"/>
        <source>Warnings</source>
        <translation>Предупреждения</translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="28"/>
        <source>At TD, 95 %</source>
        <translation>На забое, 95 %</translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="29"/>
        <source>TVD at TD</source>
        <translation>H на забое</translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="63"/>
        <source>%1 solved, %2 rejected</source>
        <translation>обработано %1, отбраковано %2</translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="68"/>
        <source>%1: %2–%3 m</source>
        <translation>%1: %2–%3 м</translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="73"/>
        <source>, not solved: %1</source>
        <translation>, не обработан: %1</translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="77"/>
        <source>, %1, %2 points</source>
        <translation>, %1, точек %2</translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="78"/>
        <source>in-run</source>
        <translation>спуск</translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="78"/>
        <source>out-run</source>
        <translation>подъём</translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="81"/>
        <source>; misfit %1 ± %2°, initial azimuth corrected by %3°</source>
        <translation>; невязка %1 ± %2°, начальный азимут исправлен на %3°</translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="85"/>
        <source>; not closed</source>
        <translation>; без замыкания</translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="87"/>
        <source>; σA at the end %1°</source>
        <translation>; σA в конце %1°</translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="90"/>
        <source>none (a point survey)</source>
        <translation>нет (точечная съёмка)</translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="93"/>
        <source>no second pass</source>
        <translation>повторного прохода нет</translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="105"/>
        <source>%1: %2 of %3 depths within the acceptance; largest ΔInc %4°, ΔAz %5°</source>
        <translation>%1: %2 из %3 глубин в допуске; наибольшие ΔЗУ %4°, ΔАз %5°</translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="106"/>
        <source>accepted</source>
        <translation>принято</translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="106"/>
        <source>NOT accepted</source>
        <translation>НЕ принято</translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="125"/>
        <source>%1 station(s) flagged, %2 span flag(s), %3 run flag(s)</source>
        <translation>точек с замечаниями: %1, замечаний по участкам: %2, по замеру: %3</translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="134"/>
        <source>not stated</source>
        <translation>не указана</translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="135"/>
        <source>not stated: %1</source>
        <translation>не указана: %1</translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="142"/>
        <source>MD %1 m: %2 × %3 m</source>
        <translation>L %1 м: %2 × %3 м</translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="147"/>
        <source>, major axis at %1°</source>
        <translation>, большая ось %1°</translation>
    </message>
    <message>
        <location filename="../../views/RunSummaryPanel.cpp" line="149"/>
        <source>%1 ± %2 m (95 %)</source>
        <translation>%1 ± %2 м (95 %)</translation>
    </message>
</context>
<context>
    <name>apsida::views::StationTableModel</name>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="28"/>
        <source>vertical</source>
        <translation>вертикаль</translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="95"/>
        <source>Changed by the last edit (%1), not by an override of its own</source>
        <translation>Изменена последней правкой (%1), а не своей</translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="98"/>
        <source>Formula set by the user</source>
        <translation>Формула задана пользователем</translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="101"/>
        <source>Quadrant set by the user: the mirror 180° − A</source>
        <translation>Четверть задана пользователем: зеркальная 180° − A</translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="102"/>
        <source>Quadrant set by the user: the formulas&apos; branch</source>
        <translation>Четверть задана пользователем: ветвь формул</translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="104"/>
        <source>Excluded by the user</source>
        <translation>Исключена пользователем</translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="105"/>
        <source>Positions excluded by the user</source>
        <translation>Положения исключены пользователем</translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="124"/>
        <source>ok</source>
        <translation>принята</translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="124"/>
        <source>rejected</source>
        <translation>отбракована</translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="170"/>
        <source>#</source>
        <translation>№</translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="172"/>
        <source>Status</source>
        <translation>Состояние</translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="174"/>
        <source>MD, m</source>
        <translation>Глубина по стволу, м</translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="176"/>
        <source>Inclination, °</source>
        <translation>Зенитный угол, °</translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="178"/>
        <source>Azimuth, °</source>
        <translation>Азимут, °</translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="180"/>
        <source>σ azimuth, °</source>
        <translation>σ азимута, °</translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="182"/>
        <source>Formula</source>
        <translation>Формула</translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="184"/>
        <source>Why</source>
        <translation>Причина</translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="186"/>
        <source>Positions</source>
        <translation>Положений</translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="188"/>
        <source>Toolface, °</source>
        <translation>Угол установки, °</translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="190"/>
        <source>Heading, °</source>
        <translation>Азимут метки, °</translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="192"/>
        <source>Earth-rate check, °/h</source>
        <translation>Контроль Ω гор., °/ч</translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="194"/>
        <source>QC</source>
        <translation>Контроль</translation>
    </message>
</context>
<context>
    <name>apsida::views::TrajectoryScene</name>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="417"/>
        <source>Azimuth σ, deg</source>
        <translation>σ азимута, °</translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="418"/>
        <source>DLS, deg/30 m</source>
        <translation>Интенсивность,
°/30 м</translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="419"/>
        <source>DLS, deg/10 m</source>
        <translation>Интенсивность,
°/10 м</translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="426"/>
        <source>colour scale</source>
        <translation>шкала цвета</translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="453"/>
        <source>95 % uncertainty x%1</source>
        <translation>погрешность 95 % ×%1</translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="454"/>
        <source>95 % uncertainty</source>
        <translation>погрешность 95 %</translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="501"/>
        <source>wellhead</source>
        <translation>устье</translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="516"/>
        <source>N</source>
        <translation>С</translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="529"/>
        <source>%1 m</source>
        <translation>%1 м</translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="567"/>
        <source>%1 m TVD</source>
        <translation>%1 м по вертикали</translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="575"/>
        <source>East, m</source>
        <translation>Восток, м</translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="577"/>
        <source>North, m</source>
        <translation>Север, м</translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="377"/>
        <source>planned path (dashed)</source>
        <translation>проектный профиль (штрихи)</translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="379"/>
        <source>planned (dashed), predicted 95 % x%1</source>
        <translation>программа (штрихи), прогноз 95 % ×%1</translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="380"/>
        <source>planned (dashed), predicted 95 %</source>
        <translation>программа (штрихи), прогноз 95 %</translation>
    </message>
</context>
<context>
    <name>apsida::views::TrajectoryView</name>
    <message>
        <location filename="../../views/TrajectoryView.cpp" line="162"/>
        <source>MD %1 m
inclination %2°, azimuth %3°
TVD %4 m, N %5 m, E %6 m</source>
        <translation>L %1 м
зенитный угол %2°, азимут %3°
H %4 м, С %5 м, В %6 м</translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryView.cpp" line="169"/>
        <source>Station %1
</source>
        <translation>Точка %1
</translation>
    </message>
</context>
<context>
    <name>apsida::views::WellPlotScene</name>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="92"/>
        <source>selected</source>
        <translation>выбрана</translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="230"/>
        <source>95 % ellipse x%1</source>
        <translation>эллипс 95 % ×%1</translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="231"/>
        <source>95 % ellipse</source>
        <translation>эллипс 95 %</translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="234"/>
        <source>path</source>
        <translation>ствол</translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="247"/>
        <source>station</source>
        <translation>точка</translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="247"/>
        <source>flagged</source>
        <translation>с замечанием</translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="247"/>
        <source>rejected</source>
        <translation>отбракована</translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="217"/>
        <location filename="../../views/WellPlotScene.cpp" line="259"/>
        <source>wellhead</source>
        <translation>устье</translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="266"/>
        <source>East, m</source>
        <translation>Восток, м</translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="267"/>
        <source>North, m</source>
        <translation>Север, м</translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="270"/>
        <source>Displacement along %1 deg, m</source>
        <translation>Смещение по азимуту %1°, м</translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="273"/>
        <source>TVD, m</source>
        <translation>Вертикальная глубина, м</translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="204"/>
        <source>planned, predicted 95 % x%1</source>
        <translation>программа, прогноз 95 % ×%1</translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="205"/>
        <source>planned, predicted 95 %</source>
        <translation>программа, прогноз 95 %</translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="211"/>
        <source>planned path</source>
        <translation>проектный профиль</translation>
    </message>
</context>
<context>
    <name>apsida::views::WellPlotView</name>
    <message>
        <location filename="../../views/WellPlotView.cpp" line="151"/>
        <source>MD %1 m
inclination %2°, azimuth %3°
TVD %4 m, N %5 m, E %6 m</source>
        <translation>L %1 м
зенитный угол %2°, азимут %3°
H %4 м, С %5 м, В %6 м</translation>
    </message>
    <message>
        <location filename="../../views/WellPlotView.cpp" line="158"/>
        <source>Station %1
</source>
        <translation>Точка %1
</translation>
    </message>
</context>
<context>
    <name>apsida::views::WhipstockScene</name>
    <message>
        <location filename="../../views/WhipstockScene.cpp" line="96"/>
        <source>N</source>
        <translation>С</translation>
    </message>
    <message>
        <location filename="../../views/WhipstockScene.cpp" line="96"/>
        <source>E</source>
        <translation>В</translation>
    </message>
    <message>
        <location filename="../../views/WhipstockScene.cpp" line="96"/>
        <source>S</source>
        <translation>Ю</translation>
    </message>
    <message>
        <location filename="../../views/WhipstockScene.cpp" line="96"/>
        <source>W</source>
        <translation>З</translation>
    </message>
    <message>
        <location filename="../../views/WhipstockScene.cpp" line="97"/>
        <source>HS</source>
        <translation>Верх</translation>
    </message>
    <message>
        <location filename="../../views/WhipstockScene.cpp" line="97"/>
        <source>90 R</source>
        <translation>90 П</translation>
    </message>
    <message>
        <location filename="../../views/WhipstockScene.cpp" line="97"/>
        <source>LS</source>
        <translation>Низ</translation>
    </message>
    <message>
        <location filename="../../views/WhipstockScene.cpp" line="98"/>
        <source>270 L</source>
        <translation>270 Л</translation>
    </message>
    <message>
        <location filename="../../views/WhipstockScene.cpp" line="140"/>
        <source>target %1</source>
        <translation>цель %1°</translation>
    </message>
    <message>
        <location filename="../../views/WhipstockScene.cpp" line="145"/>
        <source>Gravity toolface: high side up, clockwise looking down-hole</source>
        <translation>Угол установки: верх ствола вверху, по часовой, взгляд к забою</translation>
    </message>
    <message>
        <location filename="../../views/WhipstockScene.cpp" line="146"/>
        <source>Housing-mark heading: north up, clockwise</source>
        <translation>Азимут метки: север вверху, по часовой стрелке</translation>
    </message>
</context>
<context>
    <name>apsida::views::WhipstockView</name>
    <message>
        <location filename="../../views/WhipstockView.cpp" line="99"/>
        <source>Station %1
MD %2 m, inclination %3°
toolface %4° ± %5°</source>
        <translation>Точка %1
L %2 м, зенитный угол %3°
угол установки %4° ± %5°</translation>
    </message>
    <message>
        <location filename="../../views/WhipstockView.cpp" line="100"/>
        <source>Station %1
MD %2 m, inclination %3°
heading %4° ± %5°</source>
        <translation>Точка %1
L %2 м, зенитный угол %3°
азимут метки %4° ± %5°</translation>
    </message>
</context>
</TS>
