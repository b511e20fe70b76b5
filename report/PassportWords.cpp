#include "PassportWords.h"

namespace apsida::report {

PassportWords passportWords(const QString& lang) {
    if (lang == QStringLiteral("ru"))
        return {
            QString::fromUtf8("Паспорт скважины: инклинометрия"),
            QString::fromUtf8("Данные скважины"),
            QString::fromUtf8("Месторождение"),
            QString::fromUtf8("Куст / площадь"),
            QString::fromUtf8("Скважина"),
            QString::fromUtf8("Недропользователь"),
            QString::fromUtf8("Сервисная компания"),
            QString::fromUtf8("Прибор"),
            QString::fromUtf8("Заводской номер"),
            QString::fromUtf8("Дата поверки"),
            QString::fromUtf8("Дата замера"),
            QString::fromUtf8("Интервал замера"),
            QString::fromUtf8("Исполнители"),
            QString::fromUtf8("Широта устья"),
            QString::fromUtf8("Долгота устья"),
            QString::fromUtf8("Широта, принятая в расчёте"),
            QString::fromUtf8("Картографическая проекция"),
            QString::fromUtf8("Устье в проекции (X, Y)"),
            QString::fromUtf8("Сближение меридианов"),
            QString::fromUtf8("Альтитуда стола ротора"),
            QString::fromUtf8("Альтитуда устья"),
            QString::fromUtf8("Инклинометрия"),
            QString::fromUtf8("Глубина по стволу, м"),
            QString::fromUtf8("Зенитный угол, °"),
            QString::fromUtf8("Азимут истинный, °"),
            QString::fromUtf8("Дирек\u00adци\u00adон\u00adный угол, °"),  // soft hyphens
            QString::fromUtf8("Вертикальная глубина, м"),
            QString::fromUtf8("Удлинение, м"),
            QString::fromUtf8("Абс. отметка, м"),
            QString::fromUtf8("X (север), м"),
            QString::fromUtf8("Y (восток), м"),
            QString::fromUtf8("Смещение, м"),
            QString::fromUtf8("Азимут смещения, °"),
            QString::fromUtf8("Интенсивность, °/10 м"),
            QString::fromUtf8("Контроль качества по точкам"),
            QString::fromUtf8("Точка"),
            QString::fromUtf8("Состояние"),
            QString::fromUtf8("Положений"),
            QString::fromUtf8("Формула"),
            QString::fromUtf8("Причина"),
            QString::fromUtf8("σ азимута, °"),
            QString::fromUtf8("Контроль Ω гор., °/ч"),
            QString::fromUtf8("Замечания"),
            QString::fromUtf8("Сравнение спуска и подъёма"),
            QString::fromUtf8("Ориентирование отклонителя"),
            QString::fromUtf8("Азимут метки, °"),
            QString::fromUtf8("Угол установки, °"),
            QString::fromUtf8("σ, °"),
            QString::fromUtf8("Графики"),
            QString::fromUtf8("План"),
            QString::fromUtf8("Вертикальный профиль"),
            QString::fromUtf8("Погрешность азимута по глубине"),
            QString::fromUtf8("Ориентирование отклонителя (по часовой, взгляд вниз)"),
            QString::fromUtf8("Параметры обработки"),
            QString::fromUtf8("Программа"),
            QString::fromUtf8("принята"),
            QString::fromUtf8("отбракована"),
            QString::fromUtf8("—"),
            QString::fromUtf8("стр."),
            QString::fromUtf8("ΔЗУ, °"),
            QString::fromUtf8("ΔАз, °"),
            QString::fromUtf8("Допуск"),
            QString::fromUtf8("да"),
            QString::fromUtf8("нет"),
            QString::fromUtf8("м"),
            QString::fromUtf8("ожидаемое σ ΔАз, °"),
            QString::fromUtf8("в пределах ±2σ"),
            QString::fromUtf8("Оценка точности"),
            QString::fromUtf8("Вид съёмки"),
            QString::fromUtf8("точечная"),
            QString::fromUtf8("непрерывная"),
            QString::fromUtf8("Эллипс в плане 95 %: большая полуось, м"),
            QString::fromUtf8("Малая полуось, м"),
            QString::fromUtf8("Азимут большой оси, °"),
            QString::fromUtf8("В апсидальной плоскости ±, м"),
            QString::fromUtf8("Поперёк апсидальной плоскости ±, м"),
            QString::fromUtf8("σ вертикальной глубины, м"),
            QString::fromUtf8("Вертикальная глубина ± 95 %, м"),
            QString::fromUtf8(
                "Модель: %1, собственная модель прибора (соглашения §3–§8), с погрешностями "
                "модели прибора, указанной в параметрах обработки: у каждой точки точечной "
                "съёмки — предсказанная σ азимута по выбранной для неё формуле и σ зенитного "
                "угла, у каждой точки непрерывной съёмки — σ азимута после увязки интервала "
                "по точкам; погрешности прибора (дрейф, нестабильность, термо- и "
                "g-чувствительность, масштаб, перекос оси, установка рамки) и масштаб глубины "
                "кабеля общие для всего замера, погрешность азимута интервала непрерывной "
                "съёмки общая для интервала и двух его точек; распространены по интервалам "
                "метода минимальной кривизны. Погрешность точки — отклонение вычисленного "
                "положения на глубине по кабелю от того места, где прибор действительно был, "
                "когда кабель показывал эту глубину. Точность указана для самих точек замера: "
                "между ними траектория принята по методу минимальной кривизны, и отклонение "
                "истинного ствола от неё (оно растёт с длиной интервала и изменением кривизны; "
                "при точках через 200 м может достигать метров по вертикали) в указанную "
                "точность не входит."),
            QString::fromUtf8(
                "Доверительная вероятность: эллипсы погрешностей — 95 % на плоскости (полуоси — "
                "2.45 σ); вертикальная глубина — ± 95 % по одной координате (1.96 σ). "
                "Относительно первой точки замера (глубина по стволу %1 м): участок выше неё "
                "(от точки привязки или устья) не учтён."),
            QString::fromUtf8(
                "«В апсидальной плоскости» и «поперёк апсидальной плоскости»: полуширина "
                "эллипса 95 % в плоскости, нормальной к оси скважины, вдоль апсидальной "
                "плоскости и поперёк неё."),
            QString::fromUtf8("Приведены все точки точечной съёмки; из точек непрерывной "
                              "съёмки — первая на каждые %1 м (все точки — в таблице "
                              "инклинометрии) и самая глубокая."),
            QString::fromUtf8(
                "На глубине по стволу %1 м положение забоя находится внутри эллипса с "
                "полуосями %2 м × %3 м (95 %), азимут большой оси %4°; вертикальная глубина "
                "± %5 м (95 %)."),
            QString::fromUtf8("Точность не оценена: %1."),
            QString::fromUtf8("Эллипсы погрешностей 95 % (%1)"),
            QString::fromUtf8("увеличены ×%1"),
            QString::fromUtf8("в масштабе плана"),
            QString::fromUtf8("Предупреждения при чтении и обработке"),
            QString::fromUtf8("Где"),
            QString::fromUtf8("Предупреждение"),
            QString::fromUtf8("нет"),
            QString::fromUtf8("строка %1"),
            QString::fromUtf8("С"),
            QString::fromUtf8("В"),
            QString::fromUtf8("Ю"),
            QString::fromUtf8("З"),
            QString::fromUtf8("Восток, м"),
            QString::fromUtf8("Север, м"),
            QString::fromUtf8("Смещение по азимуту %1°, м"),
            QString::fromUtf8("Вертикальная глубина, м"),
            QString::fromUtf8("Глубина по стволу, м"),
            QString::fromUtf8("σ азимута, °"),
            QString::fromUtf8("Вертикальный профиль по азимуту %1° (%2)"),
            QString::fromUtf8("смещения забоя"),
            QString::fromUtf8("задан в проекте"),
            QString::fromUtf8("Азимут метки корпуса: север вверху, по часовой стрелке"),
            QString::fromUtf8("Угол установки отклонителя: верх ствола вверху, по часовой, "
                              "взгляд к забою"),
            QString::fromUtf8("Верх"),
            QString::fromUtf8("90 П"),
            QString::fromUtf8("Низ"),
            QString::fromUtf8("270 Л")};
    return {QStringLiteral("Well passport: directional survey"),
            QStringLiteral("Well data"),
            QStringLiteral("Field"),
            QStringLiteral("Pad / location"),
            QStringLiteral("Well"),
            QStringLiteral("Operator"),
            QStringLiteral("Service company"),
            QStringLiteral("Tool"),
            QStringLiteral("Serial number"),
            QStringLiteral("Calibration date"),
            QStringLiteral("Survey date"),
            QStringLiteral("Survey interval"),
            QStringLiteral("Crew"),
            QStringLiteral("Wellhead latitude"),
            QStringLiteral("Wellhead longitude"),
            QStringLiteral("Latitude used"),
            QStringLiteral("Map grid"),
            QStringLiteral("Wellhead on the grid (X, Y)"),
            QStringLiteral("Meridian convergence"),
            QStringLiteral("Rotary-table elevation (EKB)"),
            QStringLiteral("Ground elevation"),
            QStringLiteral("Inclinometry"),
            QStringLiteral("MD, m"),
            QStringLiteral("Inclination, °"),
            QStringLiteral("True azimuth, °"),
            QStringLiteral("Grid azimuth, °"),
            QStringLiteral("TVD, m"),
            QStringLiteral("MD − TVD, m"),
            QStringLiteral("Abs. depth, m"),
            QStringLiteral("X (north), m"),
            QStringLiteral("Y (east), m"),
            QStringLiteral("Displacement, m"),
            QStringLiteral("Its azimuth, °"),
            QStringLiteral("Dogleg, °/10 m"),
            QStringLiteral("Station QC"),
            QStringLiteral("Station"),
            QStringLiteral("Status"),
            QStringLiteral("Positions"),
            QStringLiteral("Formula"),
            QStringLiteral("Why"),
            QStringLiteral("σ azimuth, °"),
            QStringLiteral("Earth-rate check, °/h"),
            QStringLiteral("Flags"),
            QStringLiteral("In-run / out-run"),
            QStringLiteral("Whipstock orientation"),
            QStringLiteral("Housing-mark heading, °"),
            QStringLiteral("Gravity toolface, °"),
            QStringLiteral("σ, °"),
            QStringLiteral("Plots"),
            QStringLiteral("Plan view"),
            QStringLiteral("Vertical section"),
            QStringLiteral("Azimuth error against depth"),
            QStringLiteral("Whipstock orientation (clockwise, looking down-hole)"),
            QStringLiteral("Processing settings"),
            QStringLiteral("Software"),
            QStringLiteral("ok"),
            QStringLiteral("rejected"),
            QStringLiteral("—"),
            QStringLiteral("page"),
            QStringLiteral("ΔInc, °"),
            QStringLiteral("ΔAz, °"),
            QStringLiteral("Accepted"),
            QStringLiteral("yes"),
            QStringLiteral("no"),
            QStringLiteral("m"),
            QStringLiteral("expected σ ΔAz, °"),
            QStringLiteral("within ±2σ"),
            QStringLiteral("Accuracy statement"),
            QStringLiteral("Source"),
            QStringLiteral("station"),
            QStringLiteral("continuous"),
            QStringLiteral("Plan ellipse 95 %: semi-major, m"),
            QStringLiteral("Semi-minor, m"),
            QStringLiteral("Major-axis azimuth, °"),
            QStringLiteral("High side ±, m"),
            QStringLiteral("Lateral ±, m"),
            QStringLiteral("σ TVD, m"),
            QStringLiteral("TVD ± 95 %, m"),
            QStringLiteral("Model: %1, the tool's own (conventions §3–§8), with the errors of the "
                           "tool model named in the processing settings: each station carries "
                           "the predicted σ of the azimuth formula selected for it and its σ of "
                           "inclination, each continuous point its σ of azimuth after the span's "
                           "closure on its stations; the tool's errors (drift, instability, "
                           "temperature and g-sensitivity, scale factor, input axis "
                           "misalignment, frame indexing) and the cable depth's scale factor are "
                           "common to the run, a continuous span's azimuth error is common to the "
                           "span and its two stations; propagated through the minimum-curvature "
                           "courses. A point's error is that of its computed position at the "
                           "depth the cable read against where the probe truly was when the cable "
                           "read that depth. The accuracy stated is that of the survey points: "
                           "between them the path is taken as minimum curvature, and how far the "
                           "true hole departs from it (it grows with the course length and the "
                           "change of curvature; with points 200 m apart it can reach metres in "
                           "TVD) is not included."),
            QStringLiteral("Confidence: the error ellipses 95 % in 2D (semi-axes k = 2.45 σ); TVD "
                           "± 95 % in 1D (1.96 σ). Relative to the first survey point (MD %1 m): "
                           "the course above it (from the tie-on or the wellhead) is not "
                           "included."),
            QStringLiteral("High side and lateral: the half-widths of the 95 % ellipse in the "
                           "plane normal to the hole, along the high side and across it."),
            QStringLiteral("Every station is listed; of the continuous points the first of every "
                           "%1 m (the inclinometry table has them all) and the deepest point."),
            QStringLiteral("At MD %1 m the bottom-hole position lies within an ellipse of %2 m × "
                           "%3 m semi-axes (95 %), major axis at azimuth %4°; TVD ± %5 m (95 %)."),
            QStringLiteral("Accuracy not stated: %1."),
            QStringLiteral("95 % ellipses (%1)"),
            QStringLiteral("drawn %1× enlarged"),
            QStringLiteral("to the plan's scale"),
            QStringLiteral("Warnings of the reading and the processing"),
            QStringLiteral("Where"),
            QStringLiteral("Warning"),
            QStringLiteral("none"),
            QStringLiteral("line %1"),
            QStringLiteral("N"),
            QStringLiteral("E"),
            QStringLiteral("S"),
            QStringLiteral("W"),
            QStringLiteral("East, m"),
            QStringLiteral("North, m"),
            QStringLiteral("Displacement along %1°, m"),
            QStringLiteral("TVD, m"),
            QStringLiteral("MD, m"),
            QStringLiteral("σ azimuth, °"),
            QStringLiteral("Vertical section along azimuth %1° (%2)"),
            QStringLiteral("of the displacement at TD"),
            QStringLiteral("set in the project"),
            QStringLiteral("Housing-mark heading: north up, clockwise"),
            QStringLiteral("Gravity toolface: high side up, clockwise looking down-hole"),
            QStringLiteral("HS"),
            QStringLiteral("90 R"),
            QStringLiteral("LS"),
            QStringLiteral("270 L")};
}

ParameterWords parameterWords(const QString& lang) {
    if (lang == QStringLiteral("ru"))
        return {
            QString::fromUtf8("Оценка составляющих скорости"),
            {QString::fromUtf8("метод наименьших квадратов (LSQ)"),
             QString::fromUtf8("замкнутая форма, исправленная"),
             QString::fromUtf8("замкнутая форма статьи")},
            QString::fromUtf8("Формула азимута"),
            {QString::fromUtf8("автоматически: меньшая σ из sin и tg"),
             QString::fromUtf8("правило статьи (sin или tg)"), QStringLiteral("sin"),
             QStringLiteral("tg"), QString::fromUtf8("максимальное правдоподобие (ML)")},
            QString::fromUtf8("Шаг точек непрерывной съёмки"),
            QString::fromUtf8("Интервалы непрерывной съёмки"),
            QString::fromUtf8("увязаны по точке в конце интервала"),
            QString::fromUtf8("без увязки в конце"),
            QString::fromUtf8("Картографическая проекция"),
            QString::fromUtf8("не задана"),
            QString::fromUtf8("Широта, принятая в расчёте"),
            QString::fromUtf8("из файла замера"),
            QString::fromUtf8("задана пользователем"),
            QString::fromUtf8("Начало траектории"),
            QString::fromUtf8("глубина %1 м, вертикальная глубина %2 м, север %3 м, восток %4 м"),
            QString::fromUtf8("Интенсивность искривления на"),
            QString::fromUtf8("Файл замера"),
            QString::fromUtf8("%1 (%2 байт)"),
            QString::fromUtf8("Программа"),
            QString::fromUtf8("Дата обработки"),
            QString::fromUtf8("Контрольная сумма файла замера (SHA-256)"),
            QString::fromUtf8("Модель прибора (1σ)"),
            QString::fromUtf8("%1; гироскоп: случайное блуждание %2 °/√ч, смещение %3 °/ч, "
                              "дрейф %4 °/ч за час, нестабильность %5 °/ч (τ %6 с), "
                              "термокоэффициент %7 °/ч на °C, чувствительность к ускорению "
                              "%8 °/ч/g, масштаб %9 млн⁻¹, перекос оси %10° и %11°"),
            QString::fromUtf8("акселерометры: смещение %1 g, масштаб %2 млн⁻¹; погрешность "
                              "установки рамки %3°; глубина: масштаб %4 млн⁻¹, смещение %5 м")};
    return {QStringLiteral("Rate estimator"),
            {QStringLiteral("least squares (LSQ)"), QStringLiteral("closed form, corrected"),
             QStringLiteral("the paper's closed form")},
            QStringLiteral("Azimuth formula"),
            {QStringLiteral("automatic: the smaller σ of sin and tg"),
             QStringLiteral("the paper's rule (sin or tg)"), QStringLiteral("sin"),
             QStringLiteral("tg"), QStringLiteral("maximum likelihood (ML)")},
            QStringLiteral("Continuous output step"),
            QStringLiteral("Continuous spans"),
            QStringLiteral("closed on the station after them"),
            QStringLiteral("open-ended"),
            QStringLiteral("Map grid"),
            QStringLiteral("none"),
            QStringLiteral("Latitude used"),
            QStringLiteral("the log's"),
            QStringLiteral("set by the user"),
            QStringLiteral("Trajectory start"),
            QStringLiteral("MD %1 m, TVD %2 m, north %3 m, east %4 m"),
            QStringLiteral("Dogleg severity per"),
            QStringLiteral("Raw log"),
            QStringLiteral("%1 (%2 bytes)"),
            QStringLiteral("Software"),
            QStringLiteral("Processed on"),
            QStringLiteral("Raw log checksum (SHA-256)"),
            QStringLiteral("Tool model (1σ)"),
            QStringLiteral("%1; gyro: random walk %2 °/√h, bias %3 °/h, trend %4 °/h per hour, "
                           "instability %5 °/h (τ %6 s), temperature %7 °/h per °C, "
                           "g-sensitivity %8 °/h/g, scale %9 ppm, input axis misalignment %10° "
                           "and %11°"),
            QStringLiteral("accelerometers: bias %1 g, scale %2 ppm; frame indexing %3°; depth: "
                           "scale %4 ppm, offset %5 m")};
}

/// The processing parameters of run::describe, worded: one (name, value) per row.

}  // namespace apsida::report
