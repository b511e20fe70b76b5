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
    <name>apsida::app::MainWindow</name>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="53"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="302"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="323"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="491"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="519"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="534"/>
        <source>Apsida</source>
        <translation>Apsida</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="79"/>
        <source>Cancel</source>
        <translation>Отмена</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="109"/>
        <source>Trajectory 3D</source>
        <translation>Траектория 3D</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="109"/>
        <source>Plan</source>
        <translation>План</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="109"/>
        <source>Vertical section</source>
        <translation>Вертикальный профиль</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="110"/>
        <source>Azimuth error</source>
        <translation>Погрешность азимута</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="110"/>
        <source>Whipstock</source>
        <translation>Отклонитель</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="110"/>
        <source>Raw log</source>
        <translation>Исходные данные</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="132"/>
        <source>&amp;File</source>
        <translation>&amp;Файл</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="133"/>
        <source>&amp;Open log or project…</source>
        <translation>&amp;Открыть замер или проект…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="134"/>
        <source>Open &amp;recent</source>
        <translation>&amp;Недавние</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="136"/>
        <source>&amp;Save project</source>
        <translation>&amp;Сохранить проект</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="142"/>
        <source>Save project &amp;as…</source>
        <translation>Сохранить проект &amp;как…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="144"/>
        <source>Export the well &amp;passport (PDF)…</source>
        <translation>Экспорт &amp;паспорта скважины (PDF)…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="147"/>
        <source>Export the well passport</source>
        <translation>Экспорт паспорта скважины</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="148"/>
        <source>passport.pdf</source>
        <translation>паспорт.pdf</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="148"/>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="153"/>
        <source>E&amp;xport</source>
        <translation>Э&amp;кспорт</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="155"/>
        <source>Survey table (CSV)…</source>
        <translation>Таблица инклинометрии (CSV)…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="156"/>
        <source>Processed LAS 2.0…</source>
        <translation>Обработанный LAS 2.0…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="157"/>
        <source>WITSML 1.4.1.1 trajectory…</source>
        <translation>Траектория WITSML 1.4.1.1…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="158"/>
        <source>The whole result (JSON)…</source>
        <translation>Весь результат (JSON)…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="166"/>
        <source>Export</source>
        <translation>Экспорт</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="173"/>
        <source>&amp;Quit</source>
        <translation>В&amp;ыход</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="175"/>
        <source>&amp;Edit</source>
        <translation>&amp;Правка</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="176"/>
        <source>&amp;Undo</source>
        <translation>&amp;Отменить</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="178"/>
        <source>&amp;Redo</source>
        <translation>&amp;Повторить</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="183"/>
        <source>&amp;Station</source>
        <translation>&amp;Точка</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="186"/>
        <source>S&amp;ettings</source>
        <translation>&amp;Настройки</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="187"/>
        <source>&amp;Processing…</source>
        <translation>&amp;Обработка…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="189"/>
        <source>&amp;Help</source>
        <translation>&amp;Справка</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="190"/>
        <source>&amp;About Apsida</source>
        <translation>&amp;О программе Apsida</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="191"/>
        <source>About Apsida</source>
        <translation>О программе Apsida</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="192"/>
        <source>Apsida: post-processing of one-axis gyroscopic inclinometer logs.</source>
        <translation>Apsida: камеральная обработка данных гироинклинометра с одноосным ДУС.</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="207"/>
        <source>&amp;Formula</source>
        <translation>&amp;Формула</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="219"/>
        <source>As the run (no override)</source>
        <translation>Как для всего замера (без правки)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="220"/>
        <source>auto: smaller σ of sin and tg</source>
        <translation>авто: меньшая σ из sin и tg</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="221"/>
        <source>rule: the paper&apos;s rule</source>
        <translation>правило: критерий статьи</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="224"/>
        <source>ml: maximum likelihood</source>
        <translation>ml: максимальное правдоподобие</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="225"/>
        <source>&amp;Exclude station</source>
        <translation>&amp;Исключить точку</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="232"/>
        <source>Exclude &amp;position</source>
        <translation>Исключить &amp;положение рамки</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="241"/>
        <source>Position %1</source>
        <translation>Положение %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="254"/>
        <source>Opening %1…</source>
        <translation>Открывается %1…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="296"/>
        <source>%1: %2 stations, %3 solved, %4 continuous spans</source>
        <translation>%1: точек %2, обработано %3, участков непрерывной съёмки %4</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="312"/>
        <source>Cancelled.</source>
        <translation>Отменено.</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="316"/>
        <source>The file was refused:

%1

Check it against the raw-log profile (sections ~V ~W ~C ~A; curves TIME, DEPT, GYRO, ACCX, ACCY, ACCZ, FRAM with their units; LATI and LONG in ~W). A log without LATI opens once a latitude is set in Settings ▸ Processing.</source>
        <translation>Файл не принят:

%1

Проверьте его по профилю исходного файла (разделы ~V ~W ~C ~A; кривые TIME, DEPT, GYRO, ACCX, ACCY, ACCZ, FRAM с их единицами; LATI и LONG в ~W). Файл без LATI откроется, если задать широту в «Настройки ▸ Обработка».</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="321"/>
        <source>Processing failed:

%1</source>
        <translation>Обработка не удалась:

%1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="345"/>
        <source>Apsida — %1</source>
        <translation>Apsida — %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="361"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="377"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="384"/>
        <source>Processing…</source>
        <translation>Обработка…</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="393"/>
        <source>Formula of station %1</source>
        <translation>Формула точки %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="402"/>
        <source>Exclude station %1</source>
        <translation>Исключить точку %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="403"/>
        <source>Include station %1</source>
        <translation>Вернуть точку %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="416"/>
        <source>Position %1 of station %2</source>
        <translation>Положение %1 точки %2</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="422"/>
        <source>Processing settings</source>
        <translation>Параметры обработки</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="491"/>
        <source>Could not export: %1</source>
        <translation>Не удалось экспортировать: %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="494"/>
        <location filename="../../app/desktop/MainWindow.cpp" line="522"/>
        <source>Wrote %1</source>
        <translation>Записано: %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="506"/>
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
        <location filename="../../app/desktop/MainWindow.cpp" line="530"/>
        <source>Saved %1</source>
        <translation>Сохранено: %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="534"/>
        <source>Could not save: %1</source>
        <translation>Не удалось сохранить: %1</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="541"/>
        <source>Open a raw log or a project</source>
        <translation>Открыть замер или проект</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="542"/>
        <source>Raw logs and projects (*.las *.LAS *.apsida);;All files (*)</source>
        <translation>Замеры и проекты (*.las *.LAS *.apsida);;Все файлы (*)</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="553"/>
        <source>Save the project</source>
        <translation>Сохранить проект</translation>
    </message>
    <message>
        <location filename="../../app/desktop/MainWindow.cpp" line="554"/>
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
</TS>
