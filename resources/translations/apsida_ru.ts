<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ru_RU">
<context>
    <name>QObject</name>
    <message>
        <location filename="../../app/desktop/RunDocument.cpp" line="55"/>
        <source>The raw log changed since the project was saved; the station overrides may no longer fit it.</source>
        <translation>Исходный файл замера изменился после сохранения проекта; правки по точкам могут ему уже не соответствовать.</translation>
    </message>
</context>
<context>
    <name>apsida::app::AllanDialog</name>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="43"/>
        <location filename="../../app/desktop/AllanDialog.cpp" line="169"/>
        <source>Allan deviation</source>
        <translation>Девиация Аллана</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="47"/>
        <source>a raw log (LAS) of the probe standing still</source>
        <translation>исходный файл (LAS) неподвижного прибора</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="48"/>
        <source>Browse…</source>
        <translation>Обзор…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="55"/>
        <source>GYRO (°/h)</source>
        <translation>GYRO, ДУС (°/ч)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="56"/>
        <source>ACCX (mg)</source>
        <translation>ACCX (мg)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="57"/>
        <source>ACCY (mg)</source>
        <translation>ACCY (мg)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="58"/>
        <source>ACCZ (mg)</source>
        <translation>ACCZ (мg)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="65"/>
        <location filename="../../app/desktop/AllanDialog.cpp" line="183"/>
        <source> s</source>
        <translation> с</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="71"/>
        <source>Static record</source>
        <translation>Статическая запись</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="72"/>
        <source>Curve</source>
        <translation>Кривая</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="73"/>
        <source>Shortest dwell</source>
        <translation>Наименьшая выдержка</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="74"/>
        <source>Longest dwell</source>
        <translation>Наибольшая выдержка</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="75"/>
        <source>&amp;Compute</source>
        <translation>&amp;Рассчитать</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="80"/>
        <location filename="../../app/desktop/AllanDialog.cpp" line="179"/>
        <source>Angle random walk</source>
        <translation>Случайное блуждание угла</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="88"/>
        <source>Read off the curve</source>
        <translation>По кривой</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="91"/>
        <source>Bias instability</source>
        <translation>Нестабильность смещения нуля</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="92"/>
        <source>Advised dwell per position</source>
        <translation>Рекомендуемая выдержка в положении</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="93"/>
        <source>σ of one position mean</source>
        <translation>σ среднего в одном положении</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="94"/>
        <source>Station time, %1 positions</source>
        <translation>Время на точке, положений: %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="130"/>
        <source>Open a static record</source>
        <translation>Открыть статическую запись</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="131"/>
        <source>Raw logs (*.las *.LAS);;All files (*)</source>
        <translation>Исходные файлы (*.las *.LAS);;Все файлы (*)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="153"/>
        <source>The Allan deviation failed: %1</source>
        <translation>Расчёт девиации Аллана не удался: %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="170"/>
        <source>The record was refused:

%1</source>
        <translation>Запись не принята:

%1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="177"/>
        <source>°/h</source>
        <translation>°/ч</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="177"/>
        <source>mg</source>
        <translation>мg</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="179"/>
        <source>Velocity random walk</source>
        <translation>Случайное блуждание скорости</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="181"/>
        <source>°/√h</source>
        <translation>°/√ч</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="181"/>
        <source>mg·√h</source>
        <translation>мg·√ч</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="185"/>
        <source>%1 s plus the turns</source>
        <translation>%1 с плюс повороты рамки</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="190"/>
        <source>%1 missing %2 samples interpolated linearly.</source>
        <translation>Пропущенные отсчёты %2 (%1) заполнены линейной интерполяцией.</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="194"/>
        <source>No −1/2 slope region: the random walk is read at the first point.</source>
        <translation>Нет участка с наклоном −1/2: случайное блуждание взято по первой точке.</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="196"/>
        <source>The deviation still falls at the longest trusted τ (%1 s): the bias instability is an upper bound; record longer.</source>
        <translation>Девиация ещё убывает на наибольшем надёжном τ (%1 с): нестабильность смещения нуля — лишь оценка сверху; нужна более длинная запись.</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="200"/>
        <source>The minimum lies at %1 s; the dwell is held to %2…%3 s.</source>
        <translation>Минимум при %1 с; выдержка ограничена пределами %2…%3 с.</translation>
    </message>
    <message>
        <location filename="../../app/desktop/AllanDialog.cpp" line="202"/>
        <source>%1 samples at %2 Hz.</source>
        <translation>%1 отсчётов с частотой %2 Гц.</translation>
    </message>
</context>
<context>
    <name>apsida::app::MainWindow</name>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="55"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="358"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="379"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="560"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="588"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="603"/>
        <source>Apsida</source>
        <translation>Apsida</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="81"/>
        <source>Cancel</source>
        <translation>Отмена</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="111"/>
        <source>Trajectory 3D</source>
        <translation>Траектория 3D</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="111"/>
        <source>Plan</source>
        <translation>План</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="111"/>
        <source>Vertical section</source>
        <translation>Вертикальный профиль</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="112"/>
        <source>Azimuth error</source>
        <translation>Погрешность азимута</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="112"/>
        <source>Whipstock</source>
        <translation>Отклонитель</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="112"/>
        <source>Raw log</source>
        <translation>Исходные данные</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="134"/>
        <source>&amp;File</source>
        <translation>&amp;Файл</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="135"/>
        <source>&amp;Open log or project…</source>
        <translation>&amp;Открыть замер или проект…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="136"/>
        <source>Open &amp;recent</source>
        <translation>&amp;Недавние</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="138"/>
        <source>&amp;Save project</source>
        <translation>&amp;Сохранить проект</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="144"/>
        <source>Save project &amp;as…</source>
        <translation>Сохранить проект &amp;как…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="146"/>
        <source>Export the well &amp;passport (PDF)…</source>
        <translation>Экспорт &amp;паспорта скважины (PDF)…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="149"/>
        <source>Export the well passport</source>
        <translation>Экспорт паспорта скважины</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="150"/>
        <source>passport.pdf</source>
        <translation>паспорт.pdf</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="150"/>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="155"/>
        <source>E&amp;xport</source>
        <translation>Э&amp;кспорт</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="157"/>
        <source>Survey table (CSV)…</source>
        <translation>Таблица инклинометрии (CSV)…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="158"/>
        <source>Processed LAS 2.0…</source>
        <translation>Обработанный LAS 2.0…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="159"/>
        <source>WITSML 1.4.1.1 trajectory…</source>
        <translation>Траектория WITSML 1.4.1.1…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="160"/>
        <source>The whole result (JSON)…</source>
        <translation>Весь результат (JSON)…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="168"/>
        <source>Export</source>
        <translation>Экспорт</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="175"/>
        <source>&amp;Quit</source>
        <translation>В&amp;ыход</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="177"/>
        <source>&amp;Edit</source>
        <translation>&amp;Правка</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="178"/>
        <source>&amp;Undo</source>
        <translation>&amp;Отменить</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="180"/>
        <source>&amp;Redo</source>
        <translation>&amp;Повторить</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="185"/>
        <source>&amp;Station</source>
        <translation>&amp;Точка</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="188"/>
        <source>&amp;View</source>
        <translation>&amp;Вид</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="189"/>
        <source>Error &amp;ellipses (95 %)</source>
        <translation>&amp;Эллипсы погрешностей (95 %)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="201"/>
        <source>Colour the path by &amp;dogleg severity</source>
        <translation>Цвет ствола по &amp;интенсивности искривления</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="202"/>
        <source>Colour the path by azimuth &amp;σ</source>
        <translation>Цвет ствола по σ &amp;азимута</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="216"/>
        <source>S&amp;ettings</source>
        <translation>&amp;Настройки</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="217"/>
        <source>&amp;Processing…</source>
        <translation>&amp;Обработка…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="219"/>
        <source>&amp;Tools</source>
        <translation>С&amp;ервис</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="220"/>
        <source>&amp;Allan deviation…</source>
        <translation>&amp;Девиация Аллана…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="223"/>
        <source>&amp;Help</source>
        <translation>&amp;Справка</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="224"/>
        <source>&amp;About Apsida</source>
        <translation>&amp;О программе Apsida</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="225"/>
        <source>About Apsida</source>
        <translation>О программе Apsida</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="226"/>
        <source>Apsida: post-processing of one-axis gyroscopic inclinometer logs.</source>
        <translation>Apsida: камеральная обработка данных гироинклинометра с одноосным ДУС.</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="262"/>
        <source>&amp;Formula</source>
        <translation>&amp;Формула</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="267"/>
        <source>As the run (no override)</source>
        <translation>Как для всего замера (без правки)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="268"/>
        <source>auto: smaller σ of sin and tg</source>
        <translation>авто: меньшая σ из sin и tg</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="269"/>
        <source>rule: the paper&apos;s rule</source>
        <translation>правило: критерий статьи</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="272"/>
        <source>ml: maximum likelihood</source>
        <translation>ml: максимальное правдоподобие</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="273"/>
        <source>&amp;Quadrant</source>
        <translation>&amp;Четверть азимута</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="278"/>
        <source>As the run (the neighbouring stations decide)</source>
        <translation>Как в обработке (решают соседние точки)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="279"/>
        <source>The formulas&apos; branch A</source>
        <translation>Ветвь формул A</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="280"/>
        <source>The mirror 180° − A</source>
        <translation>Зеркальная 180° − A</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="281"/>
        <source>&amp;Exclude station</source>
        <translation>&amp;Исключить точку</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="288"/>
        <source>Exclude &amp;position</source>
        <translation>Исключить &amp;положение рамки</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="297"/>
        <source>Position %1</source>
        <translation>Положение %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="310"/>
        <source>Opening %1…</source>
        <translation>Открывается %1…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="352"/>
        <source>%1: %2 stations, %3 solved, %4 continuous spans</source>
        <translation>%1: точек %2, обработано %3, участков непрерывной съёмки %4</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="368"/>
        <source>Cancelled.</source>
        <translation>Отменено.</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="372"/>
        <source>The file was refused:

%1

Check it against the raw-log profile (sections ~V ~W ~C ~A; curves TIME, DEPT, GYRO, ACCX, ACCY, ACCZ, FRAM with their units; LATI and LONG in ~W). A log without LATI opens once a latitude is set in Settings ▸ Processing.</source>
        <translation>Файл не принят:

%1

Проверьте его по профилю исходного файла (разделы ~V ~W ~C ~A; кривые TIME, DEPT, GYRO, ACCX, ACCY, ACCZ, FRAM с их единицами; LATI и LONG в ~W). Файл без LATI откроется, если задать широту в «Настройки ▸ Обработка».</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="377"/>
        <source>Processing failed:

%1</source>
        <translation>Обработка не удалась:

%1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="404"/>
        <source>Apsida — %1</source>
        <translation>Apsida — %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="420"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="436"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="443"/>
        <source>Processing…</source>
        <translation>Обработка…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="452"/>
        <source>Formula of station %1</source>
        <translation>Формула точки %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="461"/>
        <source>Exclude station %1</source>
        <translation>Исключить точку %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="462"/>
        <source>Include station %1</source>
        <translation>Вернуть точку %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="472"/>
        <source>Quadrant of station %1</source>
        <translation>Четверть азимута точки %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="485"/>
        <source>Position %1 of station %2</source>
        <translation>Положение %1 точки %2</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="491"/>
        <source>Processing settings</source>
        <translation>Параметры обработки</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="560"/>
        <source>Could not export: %1</source>
        <translation>Не удалось экспортировать: %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="563"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="591"/>
        <source>Wrote %1</source>
        <translation>Записано: %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="575"/>
        <source>estimator %1
formula %2
step %3 m
grid %4
%5</source>
        <translation>оценка %1
формула %2
шаг %3 м
проекция %4
%5</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="599"/>
        <source>Saved %1</source>
        <translation>Сохранено: %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="603"/>
        <source>Could not save: %1</source>
        <translation>Не удалось сохранить: %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="610"/>
        <source>Open a raw log or a project</source>
        <translation>Открыть замер или проект</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="611"/>
        <source>Raw logs and projects (*.las *.LAS *.apsida);;All files (*)</source>
        <translation>Замеры и проекты (*.las *.LAS *.apsida);;Все файлы (*)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="622"/>
        <source>Save the project</source>
        <translation>Сохранить проект</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="623"/>
        <source>Apsida projects (*.apsida)</source>
        <translation>Проекты Apsida (*.apsida)</translation>
    </message>
</context>
<context>
    <name>apsida::app::SettingsDialog</name>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="15"/>
        <source>Processing settings</source>
        <translation>Параметры обработки</translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="17"/>
        <source>override the log&apos;s LATI</source>
        <translation>вместо LATI из файла</translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="29"/>
        <source>Latitude</source>
        <translation>Широта</translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="32"/>
        <source>least squares (lsq)</source>
        <translation>наименьшие квадраты (lsq)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="33"/>
        <source>corrected closed form</source>
        <translation>исправленная формула</translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="34"/>
        <source>the paper&apos;s closed form</source>
        <translation>формула статьи</translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="37"/>
        <source>Estimator</source>
        <translation>Оценка составляющих</translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="40"/>
        <source>auto: smaller σ of sin and tg</source>
        <translation>авто: меньшая σ из sin и tg</translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="41"/>
        <source>rule: the paper&apos;s rule</source>
        <translation>правило: критерий статьи</translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="44"/>
        <source>ml: maximum likelihood</source>
        <translation>ml: максимальное правдоподобие</translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="47"/>
        <source>Azimuth formula</source>
        <translation>Формула азимута</translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="50"/>
        <source>°/10 m</source>
        <translation>°/10 м</translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="51"/>
        <source>°/30 m</source>
        <translation>°/30 м</translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="53"/>
        <source>Dogleg severity</source>
        <translation>Интенсивность искривления</translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="57"/>
        <source> m</source>
        <translation> м</translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="59"/>
        <source>Output step of continuous spans</source>
        <translation>Шаг выдачи непрерывной съёмки</translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="62"/>
        <source>utm, utm:43N, gk-sk42, gk-sk42:13, gk-gsk2011, EPSG:28413 or none</source>
        <translation>utm, utm:43N, gk-sk42, gk-sk42:13, gk-gsk2011, EPSG:28413 или none</translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="63"/>
        <source>Map grid</source>
        <translation>Картографическая проекция</translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="65"/>
        <source>do not close continuous spans on the next station</source>
        <translation>не увязывать непрерывную съёмку по следующей точке</translation>
    </message>
    <message>
        <location filename="../../app/desktop/SettingsDialog.cpp" line="67"/>
        <source>Continuous spans</source>
        <translation>Непрерывная съёмка</translation>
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
        <location filename="../../views/AzimuthErrorScene.cpp" line="74"/>
        <source>MD, m</source>
        <translation>Глубина по стволу, м</translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="114"/>
        <source>continuous σ</source>
        <translation>σ непрерывной съёмки</translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="129"/>
        <source>sin</source>
        <translation>sin</translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="131"/>
        <source>tg</source>
        <translation>tg</translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="133"/>
        <source>ml</source>
        <translation>ml</translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="135"/>
        <source>vertical (heading σ)</source>
        <translation>вертикаль (σ азимута метки)</translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="142"/>
        <source>Azimuth σ, deg</source>
        <translation>σ азимута, °</translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="157"/>
        <source>tolerance</source>
        <translation>допуск</translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="158"/>
        <source>out − in, accepted</source>
        <translation>подъём − спуск, в допуске</translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="160"/>
        <source>out − in, outside</source>
        <translation>подъём − спуск, вне допуска</translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="162"/>
        <source>Azimuth out − in, deg</source>
        <translation>Азимут: подъём − спуск, °</translation>
    </message>
    <message>
        <location filename="../../views/AzimuthErrorScene.cpp" line="164"/>
        <source>No second pass to compare</source>
        <translation>Нет второго прохода для сравнения</translation>
    </message>
</context>
<context>
    <name>apsida::views::RawLogScene</name>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="47"/>
        <source>gyro, deg/h</source>
        <translation>ДУС, °/ч</translation>
    </message>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="48"/>
        <source>frame angle, deg</source>
        <translation>угол рамки, °</translation>
    </message>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="49"/>
        <source>depth, m</source>
        <translation>глубина, м</translation>
    </message>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="50"/>
        <source>accel X, g</source>
        <translation>акселерометр X, g</translation>
    </message>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="51"/>
        <source>accel Y, g</source>
        <translation>акселерометр Y, g</translation>
    </message>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="52"/>
        <source>accel Z, g</source>
        <translation>акселерометр Z, g</translation>
    </message>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="53"/>
        <source>temperature, C</source>
        <translation>температура, °C</translation>
    </message>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="110"/>
        <source>Gyro rate, deg/h</source>
        <translation>ДУС, °/ч</translation>
    </message>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="111"/>
        <source>Frame angle, deg</source>
        <translation>Рамка, °</translation>
    </message>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="112"/>
        <source>Depth, m</source>
        <translation>Глубина, м</translation>
    </message>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="113"/>
        <source>Accelerometers, g</source>
        <translation>ИУТ, g</translation>
    </message>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="115"/>
        <source>Temperature, C</source>
        <translation>T, °C</translation>
    </message>
    <message>
        <location filename="../../views/RawLogScene.cpp" line="193"/>
        <source>Time, s</source>
        <translation>Время, с</translation>
    </message>
</context>
<context>
    <name>apsida::views::StationTableModel</name>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="27"/>
        <source>vertical</source>
        <translation>вертикаль</translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="91"/>
        <source>ok</source>
        <translation>принята</translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="91"/>
        <source>rejected</source>
        <translation>отбракована</translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="130"/>
        <source>#</source>
        <translation>№</translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="132"/>
        <source>Status</source>
        <translation>Состояние</translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="134"/>
        <source>MD, m</source>
        <translation>Глубина по стволу, м</translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="136"/>
        <source>Inclination, °</source>
        <translation>Зенитный угол, °</translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="138"/>
        <source>Azimuth, °</source>
        <translation>Азимут, °</translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="140"/>
        <source>σ azimuth, °</source>
        <translation>σ азимута, °</translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="142"/>
        <source>Formula</source>
        <translation>Формула</translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="144"/>
        <source>Why</source>
        <translation>Причина</translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="146"/>
        <source>Positions</source>
        <translation>Положений</translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="148"/>
        <source>Toolface, °</source>
        <translation>Угол установки, °</translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="150"/>
        <source>Heading, °</source>
        <translation>Азимут метки, °</translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="152"/>
        <source>Earth-rate check, °/h</source>
        <translation>Контроль Ω гор., °/ч</translation>
    </message>
    <message>
        <location filename="../../views/StationTableModel.cpp" line="154"/>
        <source>QC</source>
        <translation>Контроль</translation>
    </message>
</context>
<context>
    <name>apsida::views::TrajectoryScene</name>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="318"/>
        <source>Azimuth σ, deg</source>
        <translation>σ азимута, °</translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="319"/>
        <source>DLS, deg/30 m</source>
        <translation>Интенсивность,
°/30 м</translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="320"/>
        <source>DLS, deg/10 m</source>
        <translation>Интенсивность,
°/10 м</translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="351"/>
        <source>95 % uncertainty x%1</source>
        <translation>погрешность 95 % ×%1</translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="352"/>
        <source>95 % uncertainty</source>
        <translation>погрешность 95 %</translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="405"/>
        <source>wellhead</source>
        <translation>устье</translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="420"/>
        <source>N</source>
        <translation>С</translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="433"/>
        <source>%1 m</source>
        <translation>%1 м</translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="447"/>
        <source>%1 m TVD</source>
        <translation>%1 м по вертикали</translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="454"/>
        <source>East, m</source>
        <translation>Восток, м</translation>
    </message>
    <message>
        <location filename="../../views/TrajectoryScene.cpp" line="455"/>
        <source>North, m</source>
        <translation>Север, м</translation>
    </message>
</context>
<context>
    <name>apsida::views::WellPlotScene</name>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="123"/>
        <source>95 % ellipse x%1</source>
        <translation>эллипс 95 % ×%1</translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="124"/>
        <source>95 % ellipse</source>
        <translation>эллипс 95 %</translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="132"/>
        <source>path</source>
        <translation>ствол</translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="136"/>
        <source>station</source>
        <translation>точка</translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="136"/>
        <source>flagged</source>
        <translation>с замечанием</translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="136"/>
        <source>rejected</source>
        <translation>отбракована</translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="150"/>
        <source>wellhead</source>
        <translation>устье</translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="156"/>
        <source>East, m</source>
        <translation>Восток, м</translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="157"/>
        <source>North, m</source>
        <translation>Север, м</translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="160"/>
        <source>Displacement along %1 deg, m</source>
        <translation>Смещение по азимуту %1°, м</translation>
    </message>
    <message>
        <location filename="../../views/WellPlotScene.cpp" line="163"/>
        <source>TVD, m</source>
        <translation>Вертикальная глубина, м</translation>
    </message>
</context>
<context>
    <name>apsida::views::WhipstockScene</name>
    <message>
        <location filename="../../views/WhipstockScene.cpp" line="95"/>
        <source>N</source>
        <translation>С</translation>
    </message>
    <message>
        <location filename="../../views/WhipstockScene.cpp" line="95"/>
        <source>E</source>
        <translation>В</translation>
    </message>
    <message>
        <location filename="../../views/WhipstockScene.cpp" line="95"/>
        <source>S</source>
        <translation>Ю</translation>
    </message>
    <message>
        <location filename="../../views/WhipstockScene.cpp" line="95"/>
        <source>W</source>
        <translation>З</translation>
    </message>
    <message>
        <location filename="../../views/WhipstockScene.cpp" line="96"/>
        <source>HS</source>
        <translation>Верх</translation>
    </message>
    <message>
        <location filename="../../views/WhipstockScene.cpp" line="96"/>
        <source>90 R</source>
        <translation>90 П</translation>
    </message>
    <message>
        <location filename="../../views/WhipstockScene.cpp" line="96"/>
        <source>LS</source>
        <translation>Низ</translation>
    </message>
    <message>
        <location filename="../../views/WhipstockScene.cpp" line="97"/>
        <source>270 L</source>
        <translation>270 Л</translation>
    </message>
    <message>
        <location filename="../../views/WhipstockScene.cpp" line="133"/>
        <source>target %1</source>
        <translation>цель %1°</translation>
    </message>
    <message>
        <location filename="../../views/WhipstockScene.cpp" line="138"/>
        <source>Gravity toolface: high side up, clockwise looking down-hole</source>
        <translation>Угол установки: верх ствола вверху, по часовой, взгляд к забою</translation>
    </message>
    <message>
        <location filename="../../views/WhipstockScene.cpp" line="139"/>
        <source>Housing-mark heading: north up, clockwise</source>
        <translation>Азимут метки: север вверху, по часовой стрелке</translation>
    </message>
</context>
</TS>
