<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es_ES">
<context>
    <name>spectramap::gui</name>
    <message>
        <source>No cube is shown.</source>
        <translation>No se muestra ningún cubo.</translation>
    </message>
    <message>
        <source>Choose a truth raster.</source>
        <translation>Elija un ráster de referencia.</translation>
    </message>
    <message>
        <source>Cannot read the truth raster %1: %2</source>
        <translation>No se puede leer el ráster de referencia %1: %2</translation>
    </message>
    <message>
        <source>The truth raster is %1 x %2 pixels but the cube is %3 x %4: they must be the same size.</source>
        <translation>El ráster de referencia tiene %1 x %2 píxeles, pero el cubo %3 x %4: deben tener el mismo tamaño.</translation>
    </message>
    <message>
        <source>The library has no classes.</source>
        <translation>La biblioteca no tiene clases.</translation>
    </message>
    <message>
        <source>The library&apos;s classes do not match the truth&apos;s: %1</source>
        <translation>Las clases de la biblioteca no coinciden con las del ráster de referencia: %1</translation>
    </message>
    <message>
        <source>%1 is a map-level truth: a georeferenced raster of %2 x %3 cells of %4 m, not a label image of this %5 x %6 pixel frame. Compare it with the stitched map in the Map tab.</source>
        <translation>%1 es una referencia a nivel de mapa: un ráster georreferenciado de %2 x %3 celdas de %4 m, no una imagen de etiquetas de este fotograma de %5 x %6 píxeles. Compárela con el mapa unido en la pestaña Mapa.</translation>
    </message>
    <message>
        <source>%1 has no class names, so its values cannot be matched to the library&apos;s classes by name: choose the library class of each truth value in the class mapping table, then evaluate.</source>
        <translation>%1 no tiene nombres de clase, por lo que sus valores no pueden asociarse por nombre a las clases de la biblioteca: elija la clase de la biblioteca de cada valor de referencia en la tabla de correspondencia de clases y luego evalúe.</translation>
    </message>
    <message>
        <source>&amp;Browse...</source>
        <translation>Exa&amp;minar...</translation>
    </message>
    <message>
        <source>Label rasters (*.tif *.tiff *.hdr *.img);;All files (*)</source>
        <translation>Rásteres de etiquetas (*.tif *.tiff *.hdr *.img);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation>&amp;Cancelar</translation>
    </message>
    <message>
        <source>E&amp;xport CSV...</source>
        <translation>E&amp;xportar CSV...</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>Nothing to export yet: evaluate first.</source>
        <translation>Aún no hay nada que exportar: evalúe primero.</translation>
    </message>
    <message>
        <source>Cannot write the figures: %1</source>
        <translation>No se pueden escribir las métricas: %1</translation>
    </message>
    <message>
        <source>There is no map: process a flight first (Map &gt; Process Flight).</source>
        <translation>No hay ningún mapa: procese primero un vuelo (Mapa &gt; Procesar vuelo).</translation>
    </message>
    <message>
        <source>Choose a georeferenced truth raster.</source>
        <translation>Elija un ráster de referencia georreferenciado.</translation>
    </message>
    <message>
        <source>Cannot compare the map with %1: %2</source>
        <translation>No se puede comparar el mapa con %1: %2</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::AccuracyDialog</name>
    <message>
        <source>Accuracy Assessment</source>
        <translation>Evaluación de la exactitud</translation>
    </message>
    <message>
        <source>Label raster of the cube&apos;s size (0 = unlabelled)</source>
        <translation>Ráster de etiquetas del tamaño del cubo (0 = sin etiqueta)</translation>
    </message>
    <message>
        <source>Truth raster</source>
        <translation>Ráster de referencia</translation>
    </message>
    <message numerus="yes">
        <source>Current library (%n class(es))</source>
        <translation>
            <numerusform>Biblioteca actual (%n clase)</numerusform>
            <numerusform>Biblioteca actual (%n clases)</numerusform>
        </translation>
    </message>
    <message>
        <source>Class means from the truth</source>
        <translation>Medias de clase del ráster de referencia</translation>
    </message>
    <message>
        <source>from</source>
        <translation>desde</translation>
    </message>
    <message>
        <source>to</source>
        <translation>hasta</translation>
    </message>
    <message>
        <source>step</source>
        <translation>paso</translation>
    </message>
    <message>
        <source>%1, threshold %2</source>
        <translation>%1, umbral %2</translation>
    </message>
    <message>
        <source>&amp;Truth raster:</source>
        <translation>Ráster de &amp;referencia:</translation>
    </message>
    <message>
        <source>&amp;References:</source>
        <translation>Re&amp;ferencias:</translation>
    </message>
    <message>
        <source>Classifier:</source>
        <translation>Clasificador:</translation>
    </message>
    <message>
        <source>Threshold sweep:</source>
        <translation>Barrido de umbral:</translation>
    </message>
    <message>
        <source>Evaluation</source>
        <translation>Evaluación</translation>
    </message>
    <message>
        <source>&amp;Evaluate</source>
        <translation>&amp;Evaluar</translation>
    </message>
    <message>
        <source>Confusion matrix (pixels)</source>
        <translation>Matriz de confusión (píxeles)</translation>
    </message>
    <message>
        <source>Overall accuracy</source>
        <translation>Exactitud global</translation>
    </message>
    <message>
        <source>Kappa</source>
        <translation>Kappa</translation>
    </message>
    <message>
        <source>Mean IoU</source>
        <translation>IoU media</translation>
    </message>
    <message>
        <source>Unknown</source>
        <translation>Desconocido</translation>
    </message>
    <message>
        <source>Class</source>
        <translation>Clase</translation>
    </message>
    <message>
        <source>Producer&apos;s</source>
        <translation>Exactitud del productor</translation>
    </message>
    <message>
        <source>User&apos;s</source>
        <translation>Exactitud del usuario</translation>
    </message>
    <message>
        <source>F1</source>
        <translation>F1</translation>
    </message>
    <message>
        <source>IoU</source>
        <translation>IoU</translation>
    </message>
    <message>
        <source>Truth pixels</source>
        <translation>Píxeles de referencia</translation>
    </message>
    <message>
        <source>Export accuracy figures</source>
        <translation>Exportar métricas de exactitud</translation>
    </message>
    <message>
        <source>Figures</source>
        <translation>Métricas</translation>
    </message>
    <message>
        <source>&amp;Use This Threshold</source>
        <translation>&amp;Usar este umbral</translation>
    </message>
    <message>
        <source>Set the classification panel&apos;s threshold to the one chosen on the plot</source>
        <translation>Ajustar el umbral del panel de clasificación al elegido en el gráfico</translation>
    </message>
    <message>
        <source>Threshold sweep (click to choose a threshold)</source>
        <translation>Barrido de umbral (haga clic para elegir un umbral)</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>The sweep needs FROM &lt;= TO and a positive STEP.</source>
        <translation>El barrido requiere DESDE &lt;= HASTA y un PASO positivo.</translation>
    </message>
    <message>
        <source>The sweep would have %1 thresholds; choose a larger step (at most %2).</source>
        <translation>El barrido tendría %1 umbrales; elija un paso mayor (como máximo %2).</translation>
    </message>
    <message>
        <source>Classifying and evaluating...</source>
        <translation>Clasificando y evaluando...</translation>
    </message>
    <message>
        <source>Canceled.</source>
        <translation>Cancelado.</translation>
    </message>
    <message numerus="yes">
        <source>Evaluated %n labelled pixel(s).</source>
        <translation>
            <numerusform>Se evaluó %n píxel etiquetado.</numerusform>
            <numerusform>Se evaluaron %n píxeles etiquetados.</numerusform>
        </translation>
    </message>
    <message>
        <source>No reference for the truth class(es) %1: their pixels count as errors.</source>
        <translation>No hay referencia para la(s) clase(s) %1 del ráster de referencia: sus píxeles cuentan como errores.</translation>
    </message>
    <message>
        <source>At threshold %1 (the classification panel&apos;s: %2)</source>
        <translation>Con el umbral %1 (el del panel de clasificación: %2)</translation>
    </message>
    <message>
        <source>Accuracy assessment</source>
        <translation>Evaluación de la exactitud</translation>
    </message>
    <message>
        <source>Wrote %1</source>
        <translation>Se escribió %1</translation>
    </message>
    <message>
        <source>Truth value</source>
        <translation>Valor de referencia</translation>
    </message>
    <message>
        <source>Library class</source>
        <translation>Clase de la biblioteca</translation>
    </message>
    <message>
        <source>The truth raster has no class names, and its values need not be the library&apos;s class ids: choose the library class of each truth value (or &quot;none&quot;: its pixels count as errors).</source>
        <translation>El ráster de referencia no tiene nombres de clase y sus valores no tienen por qué ser los ID de clase de la biblioteca: elija la clase de la biblioteca de cada valor de referencia (o «ninguna»: sus píxeles cuentan como errores).</translation>
    </message>
    <message>
        <source>Class mapping</source>
        <translation>Correspondencia de clases</translation>
    </message>
    <message>
        <source>&amp;Frame</source>
        <translation>F&amp;otograma</translation>
    </message>
    <message>
        <source>&amp;Map</source>
        <translation>M&amp;apa</translation>
    </message>
    <message>
        <source>Choose the library class of every truth value in the class mapping table.</source>
        <translation>Elija la clase de la biblioteca de cada valor de referencia en la tabla de correspondencia de clases.</translation>
    </message>
    <message>
        <source>Classes matched by name (library class = truth class of that name).</source>
        <translation>Clases asociadas por nombre (clase de la biblioteca = clase de referencia con ese nombre).</translation>
    </message>
    <message>
        <source>Classes matched by hand (the class mapping table).</source>
        <translation>Clases asociadas a mano (tabla de correspondencia de clases).</translation>
    </message>
    <message>
        <source>References made from the truth&apos;s own classes.</source>
        <translation>Referencias creadas a partir de las propias clases del ráster de referencia.</translation>
    </message>
    <message>
        <source>Classes matched by id: neither side has class names.</source>
        <translation>Clases asociadas por ID: ninguna de las dos partes tiene nombres de clase.</translation>
    </message>
    <message>
        <source>(choose)</source>
        <translation>(elegir)</translation>
    </message>
    <message>
        <source>none (its pixels count as errors)</source>
        <translation>ninguna (sus píxeles cuentan como errores)</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::AddClassDialog</name>
    <message>
        <source>Add Class from Pixel</source>
        <translation>Añadir clase desde píxel</translation>
    </message>
    <message>
        <source>landscape/water</source>
        <translation>paisaje/agua</translation>
    </message>
    <message>
        <source>Class colour</source>
        <translation>Color de la clase</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Nombre</translation>
    </message>
    <message>
        <source>Colour</source>
        <translation>Color</translation>
    </message>
    <message>
        <source>Instance label</source>
        <translation>Etiqueta de instancia</translation>
    </message>
    <message>
        <source>the pixel itself</source>
        <translation>solo el píxel</translation>
    </message>
    <message>
        <source>mean of %1 x %1 pixels</source>
        <translation>media de %1 x %1 píxeles</translation>
    </message>
    <message>
        <source>On calibrated frames the weak bands carry more noise: a 3 x 3 mean keeps most of it out of the class</source>
        <translation>En los fotogramas calibrados las bandas débiles llevan más ruido: una media de 3 x 3 deja la mayor parte fuera de la clase</translation>
    </message>
    <message>
        <source>Spectrum</source>
        <translation>Espectro</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::BandSelectionForm</name>
    <message>
        <source>bad in the header&apos;s band list (bbl)</source>
        <translation>marcada como mala en la cabecera (bbl)</translation>
    </message>
    <message>
        <source>no data in any pixel</source>
        <translation>sin datos en ningún píxel</translation>
    </message>
    <message>
        <source>left out by the selection</source>
        <translation>omitida por la selección</translation>
    </message>
    <message>
        <source>none; e.g. 1340-1460, 1790-1960</source>
        <translation>ninguno; p. ej. 1340-1460, 1790-1960</translation>
    </message>
    <message>
        <source>all; e.g. 1-120, 135-218 (from 1)</source>
        <translation>todas; p. ej. 1-120, 135-218 (desde 1)</translation>
    </message>
    <message>
        <source>No cube shown</source>
        <translation>Ningún cubo mostrado</translation>
    </message>
    <message>
        <source>Band</source>
        <translation>Banda</translation>
    </message>
    <message>
        <source>Wavelength (nm)</source>
        <translation>Longitud de onda (nm)</translation>
    </message>
    <message>
        <source>Why</source>
        <translation>Motivo</translation>
    </message>
    <message>
        <source>Leave out (nm)</source>
        <translation>Omitir (nm)</translation>
    </message>
    <message>
        <source>Use bands</source>
        <translation>Usar bandas</translation>
    </message>
    <message>
        <source>Not used: %1</source>
        <translation>No usado: %1</translation>
    </message>
    <message>
        <source>Cannot classify: %1</source>
        <translation>No se puede clasificar: %1</translation>
    </message>
    <message>
        <source>All %1 bands compared</source>
        <translation>Las %1 bandas comparadas</translation>
    </message>
    <message>
        <source>%1 of %2 bands compared, %3 left out:</source>
        <translation>%1 de %2 bandas comparadas, %3 omitidas:</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::CalibrationDialog</name>
    <message>
        <source>Calibration - %1</source>
        <translation>Calibración - %1</translation>
    </message>
    <message>
        <source>Cubes (*.hdr *.img *.tif *.tiff *.mat);;All files (*)</source>
        <translation>Cubos (*.hdr *.img *.tif *.tiff *.mat);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Spectra (*.csv *.txt *.json *.sli *.hdr);;All files (*)</source>
        <translation>Espectros (*.csv *.txt *.json *.sli *.hdr);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Dark reference</source>
        <translation>Referencia oscura</translation>
    </message>
    <message>
        <source>None: no dark subtraction</source>
        <translation>Ninguna: sin restar la referencia oscura</translation>
    </message>
    <message>
        <source>A dark cube (lens cap, or the camera&apos;s dark session): its mean per band is subtracted</source>
        <translation>Un cubo oscuro (tapa del objetivo o la sesión oscura de la cámara): se resta su media por banda</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>Examinar...</translation>
    </message>
    <message>
        <source>&amp;Dark cube:</source>
        <translation>Cubo &amp;oscuro:</translation>
    </message>
    <message>
        <source>White reference cube</source>
        <translation>Cubo de referencia blanca</translation>
    </message>
    <message>
        <source>None: panels in the frames only</source>
        <translation>Ninguno: solo paneles en los fotogramas</translation>
    </message>
    <message>
        <source>A cube recorded on a white panel before the flight (the Cubert workflow)</source>
        <translation>Un cubo grabado sobre un panel blanco antes del vuelo (el flujo de trabajo de Cubert)</translation>
    </message>
    <message>
        <source>&amp;White cube:</source>
        <translation>Cubo &amp;blanco:</translation>
    </message>
    <message>
        <source> ms</source>
        <translation> ms</translation>
    </message>
    <message>
        <source>not known</source>
        <translation>desconocido</translation>
    </message>
    <message>
        <source>The white cube&apos;s integration time: frames with other exposures are scaled by it</source>
        <translation>Tiempo de exposición del cubo blanco: los fotogramas con otros tiempos de exposición se escalan según él</translation>
    </message>
    <message>
        <source>&amp;Exposure:</source>
        <translation>Tiempo de &amp;exposición:</translation>
    </message>
    <message>
        <source>Co&amp;nstant</source>
        <translation>Co&amp;nstante</translation>
    </message>
    <message>
        <source>&amp;Spectrum file</source>
        <translation>Archivo de e&amp;spectro</translation>
    </message>
    <message>
        <source>Panel reflectance:</source>
        <translation>Reflectancia del panel:</translation>
    </message>
    <message>
        <source>Reference panels in the frames</source>
        <translation>Paneles de referencia en los fotogramas</translation>
    </message>
    <message>
        <source>Draw on &amp;Frame</source>
        <translation>Dibujar en el &amp;fotograma</translation>
    </message>
    <message>
        <source>Drag a rectangle over a panel on the shown frame: it becomes a row</source>
        <translation>Arrastre un rectángulo sobre un panel del fotograma mostrado: se convierte en una fila</translation>
    </message>
    <message>
        <source>&amp;Add</source>
        <translation>&amp;Añadir</translation>
    </message>
    <message>
        <source>&amp;Remove</source>
        <translation>&amp;Quitar</translation>
    </message>
    <message>
        <source>&amp;Load...</source>
        <translation>&amp;Cargar...</translation>
    </message>
    <message>
        <source>Read the panels from a panels.json file</source>
        <translation>Leer los paneles de un archivo panels.json</translation>
    </message>
    <message>
        <source>Sa&amp;ve...</source>
        <translation>&amp;Guardar...</translation>
    </message>
    <message>
        <source>Write the panels to a panels.json file</source>
        <translation>Escribir los paneles en un archivo panels.json</translation>
    </message>
    <message>
        <source>One panel: a white reference; two or more of different reflectance: the empirical line (least squares per band).</source>
        <translation>Un panel: referencia blanca; dos o más de distinta reflectancia: la línea empírica (mínimos cuadrados por banda).</translation>
    </message>
    <message>
        <source>Choose the references, then Compute.</source>
        <translation>Elija las referencias y luego Calcular.</translation>
    </message>
    <message>
        <source>Warnings and errors of the last Compute</source>
        <translation>Advertencias y errores del último cálculo</translation>
    </message>
    <message>
        <source>C&amp;ompute</source>
        <translation>Ca&amp;lcular</translation>
    </message>
    <message>
        <source>A&amp;pply</source>
        <translation>A&amp;plicar</translation>
    </message>
    <message>
        <source>Calibrate the flight with this and save it to the flight file</source>
        <translation>Calibrar el vuelo con esto y guardarlo en el archivo del vuelo</translation>
    </message>
    <message>
        <source>Dark cube</source>
        <translation>Cubo oscuro</translation>
    </message>
    <message>
        <source>White-reference cube</source>
        <translation>Cubo de referencia blanca</translation>
    </message>
    <message>
        <source>White panel spectrum</source>
        <translation>Espectro del panel blanco</translation>
    </message>
    <message>
        <source>Load panels</source>
        <translation>Cargar paneles</translation>
    </message>
    <message>
        <source>Panels (*.json);;All files (*)</source>
        <translation>Paneles (*.json);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Save panels</source>
        <translation>Guardar paneles</translation>
    </message>
    <message>
        <source>Panels (*.json)</source>
        <translation>Paneles (*.json)</translation>
    </message>
    <message>
        <source>The session&apos;s calibration inputs do not read: %1</source>
        <translation>No se pueden leer los datos de calibración de la sesión: %1</translation>
    </message>
    <message>
        <source>Give the white panel&apos;s spectrum file, or choose a constant reflectance</source>
        <translation>Indique el archivo de espectro del panel blanco o elija una reflectancia constante</translation>
    </message>
    <message>
        <source>The inputs changed: Compute again to apply them.</source>
        <translation>Los datos de entrada cambiaron: pulse de nuevo Calcular para aplicarlos.</translation>
    </message>
    <message>
        <source>No calibration: see the error below.</source>
        <translation>Sin calibración: vea el error más abajo.</translation>
    </message>
    <message>
        <source>Cannot compute the calibration</source>
        <translation>No se puede calcular la calibración</translation>
    </message>
    <message>
        <source>Computing...</source>
        <translation>Calculando...</translation>
    </message>
    <message numerus="yes">
        <source>&lt;b&gt;Empirical line&lt;/b&gt; over %n panel(s)</source>
        <translation>
            <numerusform>&lt;b&gt;Línea empírica&lt;/b&gt; con %n panel</numerusform>
            <numerusform>&lt;b&gt;Línea empírica&lt;/b&gt; con %n paneles</numerusform>
        </translation>
    </message>
    <message>
        <source>&lt;b&gt;White reference&lt;/b&gt;</source>
        <translation>&lt;b&gt;Referencia blanca&lt;/b&gt;</translation>
    </message>
    <message>
        <source>white-reference cube</source>
        <translation>cubo de referencia blanca</translation>
    </message>
    <message>
        <source>frame %1</source>
        <translation>fotograma %1</translation>
    </message>
    <message numerus="yes">
        <source>%1 (%2): %n pixel(s)</source>
        <translation>
            <numerusform>%1 (%2): %n píxel</numerusform>
            <numerusform>%1 (%2): %n píxeles</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>, %n saturated left out</source>
        <translation>
            <numerusform>, %n saturado excluido</numerusform>
            <numerusform>, %n saturados excluidos</numerusform>
        </translation>
    </message>
    <message>
        <source>Reference exposure %1 ms: frames are scaled by their own</source>
        <translation>Tiempo de exposición de referencia %1 ms: los fotogramas se escalan según el suyo propio</translation>
    </message>
    <message>
        <source>No exposure scaling</source>
        <translation>Sin escalado por tiempo de exposición</translation>
    </message>
    <message>
        <source>RMS residual: median %1, largest %2 (band %3)</source>
        <translation>Residuo RMS: mediana %1, máximo %2 (banda %3)</translation>
    </message>
    <message>
        <source>&lt;b&gt;Applied&lt;/b&gt;: saved to %1</source>
        <translation>&lt;b&gt;Aplicada&lt;/b&gt;: guardada en %1</translation>
    </message>
    <message>
        <source>Cannot load the panels</source>
        <translation>No se pueden cargar los paneles</translation>
    </message>
    <message>
        <source>Cannot save the panels</source>
        <translation>No se pueden guardar los paneles</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::CalibrationPlot</name>
    <message>
        <source>Compute a calibration to see its gain per band</source>
        <translation>Calcule una calibración para ver su ganancia por banda</translation>
    </message>
    <message>
        <source>Wavelength (nm)</source>
        <translation>Longitud de onda (nm)</translation>
    </message>
    <message>
        <source>Band</source>
        <translation>Banda</translation>
    </message>
    <message>
        <source>Gain (reflectance per DN)</source>
        <translation>Ganancia (reflectancia por DN)</translation>
    </message>
    <message>
        <source>Gain</source>
        <translation>Ganancia</translation>
    </message>
    <message>
        <source>Offset, RMS residual (reflectance)</source>
        <translation>Desplazamiento, residuo RMS (reflectancia)</translation>
    </message>
    <message>
        <source>Offset</source>
        <translation>Desplazamiento</translation>
    </message>
    <message>
        <source>RMS residual</source>
        <translation>Residuo RMS</translation>
    </message>
    <message>
        <source>Empirical line: gain, offset and residual per band</source>
        <translation>Línea empírica: ganancia, desplazamiento y residuo por banda</translation>
    </message>
    <message>
        <source>White reference: gain per band</source>
        <translation>Referencia blanca: ganancia por banda</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::ClassThresholdTable</name>
    <message>
        <source>Class</source>
        <translation>Clase</translation>
    </message>
    <message>
        <source>Own threshold</source>
        <translation>Umbral propio</translation>
    </message>
    <message>
        <source>Check a class to give it its own threshold instead of the global one</source>
        <translation>Marque una clase para darle su propio umbral en lugar del global</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::ClassificationPanel</name>
    <message>
        <source>Show edge image</source>
        <translation>Mostrar imagen de bordes</translation>
    </message>
    <message>
        <source>No classification yet</source>
        <translation>Aún sin clasificación</translation>
    </message>
    <message>
        <source>Classifier</source>
        <translation>Clasificador</translation>
    </message>
    <message>
        <source>Overlay opacity</source>
        <translation>Opacidad de la superposición</translation>
    </message>
    <message>
        <source>Legend</source>
        <translation>Leyenda</translation>
    </message>
    <message>
        <source>No classifier plugins are loaded (see Help &gt; About Plugins)</source>
        <translation>No hay plugins de clasificación cargados (véase Ayuda &gt; Acerca de los plugins)</translation>
    </message>
    <message>
        <source>Threshold (%1)</source>
        <translation>Umbral (%1)</translation>
    </message>
    <message>
        <source>Unknown</source>
        <translation>Desconocido</translation>
    </message>
    <message>
        <source> m²</source>
        <translation> m²</translation>
    </message>
    <message>
        <source>off</source>
        <translation>desactivado</translation>
    </message>
    <message>
        <source>Regions smaller than this on the ground are absorbed by their neighbour (the paper&apos;s size filter, Eq. 1)</source>
        <translation>Las regiones menores que esto sobre el terreno se integran en su vecina (filtro de tamaño del artículo, ec. 1)</translation>
    </message>
    <message>
        <source>Thickness (paper)</source>
        <translation>Grosor (artículo)</translation>
    </message>
    <message>
        <source>Douglas-Peucker</source>
        <translation>Douglas-Peucker</translation>
    </message>
    <message>
        <source>Exact pixel boundaries</source>
        <translation>Límites exactos de píxel</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>The largest distance of a dropped vertex from the simplified boundary</source>
        <translation>Distancia máxima de un vértice eliminado al límite simplificado</translation>
    </message>
    <message>
        <source>Polygons before approximation</source>
        <translation>Polígonos antes de la simplificación</translation>
    </message>
    <message>
        <source>Polygons after approximation</source>
        <translation>Polígonos después de la simplificación</translation>
    </message>
    <message>
        <source> m AGL</source>
        <translation> m AGL</translation>
    </message>
    <message>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <source>Minimum area</source>
        <translation>Área mínima</translation>
    </message>
    <message>
        <source>Approximation</source>
        <translation>Simplificación</translation>
    </message>
    <message>
        <source>Thickness</source>
        <translation>Grosor</translation>
    </message>
    <message>
        <source>Camera height</source>
        <translation>Altura de la cámara</translation>
    </message>
    <message>
        <source>Field of view</source>
        <translation>Campo de visión</translation>
    </message>
    <message>
        <source>Per-class thresholds</source>
        <translation>Umbrales por clase</translation>
    </message>
    <message>
        <source>Polygons</source>
        <translation>Polígonos</translation>
    </message>
    <message>
        <source>From the flight&apos;s telemetry</source>
        <translation>De la telemetría del vuelo</translation>
    </message>
    <message>
        <source>Camera height above ground, for the area filter</source>
        <translation>Altura de la cámara sobre el terreno, para el filtro de área mínima</translation>
    </message>
    <message>
        <source>Camera field of view, for the area filter</source>
        <translation>Campo de visión de la cámara, para el filtro de área mínima</translation>
    </message>
    <message>
        <source>Before the size filter, each pixel takes the most frequent class of the window around it</source>
        <translation>Antes del filtro de área mínima, cada píxel toma la clase más frecuente de la ventana que lo rodea</translation>
    </message>
    <message>
        <source>Majority filter</source>
        <translation>Filtro de mayoría</translation>
    </message>
    <message>
        <source>Bands</source>
        <translation>Bandas</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::ConfusionHeatMap</name>
    <message>
        <source>unknown</source>
        <translation>desconocido</translation>
    </message>
    <message>
        <source>Truth: %1
Predicted: %2
Pixels: %3
%4 % of the truth row</source>
        <translation>Referencia: %1
Predicción: %2
Píxeles: %3
%4 % de la fila de referencia</translation>
    </message>
    <message>
        <source>Evaluate to see the confusion matrix</source>
        <translation>Evalúe para ver la matriz de confusión</translation>
    </message>
    <message>
        <source>Predicted class</source>
        <translation>Clase predicha</translation>
    </message>
    <message>
        <source>Truth class</source>
        <translation>Clase de referencia</translation>
    </message>
    <message>
        <source>Share of truth row</source>
        <translation>Proporción de la fila de referencia</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::ExportDialog</name>
    <message>
        <source>Export Map</source>
        <translation>Exportar mapa</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>Examinar...</translation>
    </message>
    <message>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <source>Ground size of one mosaic cell</source>
        <translation>Tamaño sobre el terreno de una celda del mosaico</translation>
    </message>
    <message>
        <source>GeoPackage and Shapefile are in the map&apos;s UTM zone; GeoJSON and KML in WGS 84 longitude/latitude. Files are written to a temporary name and renamed, so an existing file is only replaced by a complete one.</source>
        <translation>GeoPackage y Shapefile usan la zona UTM del mapa; GeoJSON y KML, longitud/latitud WGS 84. Los archivos se escriben con un nombre temporal y luego se renombran, de modo que un archivo existente solo se sustituye por uno completo.</translation>
    </message>
    <message>
        <source>&amp;Format:</source>
        <translation>&amp;Formato:</translation>
    </message>
    <message>
        <source>&amp;Path:</source>
        <translation>&amp;Ruta:</translation>
    </message>
    <message>
        <source>Mosaic &amp;cell:</source>
        <translation>&amp;Celda del mosaico:</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Exportar</translation>
    </message>
    <message>
        <source>Export folder</source>
        <translation>Carpeta de exportación</translation>
    </message>
    <message>
        <source>%1 (*%2)</source>
        <translation>%1 (*%2)</translation>
    </message>
    <message>
        <source>Export map</source>
        <translation>Exportar mapa</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::FileOpener</name>
    <message>
        <source>Opening %1...</source>
        <translation>Abriendo %1...</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>Abrir</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::FrameView</name>
    <message>
        <source>Classifying...</source>
        <translation>Clasificando...</translation>
    </message>
    <message>
        <source>Live: frame %1</source>
        <translation>En vivo: fotograma %1</translation>
    </message>
    <message>
        <source>%1 nm</source>
        <translation>%1 nm</translation>
    </message>
    <message>
        <source>no wavelength</source>
        <translation>sin longitud de onda</translation>
    </message>
    <message>
        <source>Nearest band: %1 (%2)</source>
        <translation>Banda más cercana: %1 (%2)</translation>
    </message>
    <message>
        <source>%1: %2 x %3 px, %4 bands</source>
        <translation>%1: %2 x %3 px, %4 bandas</translation>
    </message>
    <message>
        <source>Open or build a library to classify</source>
        <translation>Abra o cree una biblioteca para clasificar</translation>
    </message>
    <message>
        <source>No area filter: %1</source>
        <translation>Sin filtro de área mínima: %1</translation>
    </message>
    <message>
        <source>Classification failed: %1</source>
        <translation>Falló la clasificación: %1</translation>
    </message>
    <message>
        <source>Mean %1 (%2 px)</source>
        <translation>Media %1 (%2 px)</translation>
    </message>
    <message>
        <source>%1: %2 of %3 pixels unknown</source>
        <translation>%1: %2 de %3 píxeles desconocidos</translation>
    </message>
    <message>
        <source>; %1 regions (%2 absorbed), %3 vertices</source>
        <translation>; %1 regiones (%2 absorbidas), %3 vértices</translation>
    </message>
    <message>
        <source> -&gt; %1 after approximation</source>
        <translation> -&gt; %1 tras la simplificación</translation>
    </message>
    <message>
        <source>Pixel x=%1 y=%2</source>
        <translation>Píxel x=%1 y=%2</translation>
    </message>
    <message>
        <source>Not calibrated: %1</source>
        <translation>Sin calibrar: %1</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::ImportFlightDialog</name>
    <message>
        <source>Time (UTC):</source>
        <translation>Hora (UTC):</translation>
    </message>
    <message>
        <source>Latitude:</source>
        <translation>Latitud:</translation>
    </message>
    <message>
        <source>Longitude:</source>
        <translation>Longitud:</translation>
    </message>
    <message>
        <source>Altitude MSL:</source>
        <translation>Altitud MSL:</translation>
    </message>
    <message>
        <source>Heading:</source>
        <translation>Rumbo:</translation>
    </message>
    <message>
        <source>Height above take-off:</source>
        <translation>Altura sobre el despegue:</translation>
    </message>
    <message>
        <source>Gimbal heading:</source>
        <translation>Rumbo del gimbal:</translation>
    </message>
    <message>
        <source>Gimbal pitch:</source>
        <translation>Cabeceo del gimbal:</translation>
    </message>
    <message>
        <source>Gimbal roll:</source>
        <translation>Alabeo del gimbal:</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>Examinar...</translation>
    </message>
    <message>
        <source>Import Flight</source>
        <translation>Importar vuelo</translation>
    </message>
    <message>
        <source>Preview</source>
        <translation>Vista previa</translation>
    </message>
    <message>
        <source>Log:</source>
        <translation>Registro:</translation>
    </message>
    <message>
        <source>Time offset:</source>
        <translation>Desfase horario:</translation>
    </message>
    <message>
        <source>Track:</source>
        <translation>Trayectoria:</translation>
    </message>
    <message>
        <source>Frames:</source>
        <translation>Fotogramas:</translation>
    </message>
    <message>
        <source>Height above ground:</source>
        <translation>Altura sobre el terreno:</translation>
    </message>
    <message>
        <source>Frame left out</source>
        <translation>Fotograma omitido</translation>
    </message>
    <message>
        <source>Reason</source>
        <translation>Motivo</translation>
    </message>
    <message>
        <source>Preview shows the log&apos;s track and each kept frame&apos;s footprint here, before any processing.</source>
        <translation>La vista previa muestra aquí la trayectoria del registro y la huella de cada fotograma conservado, antes de cualquier procesamiento.</translation>
    </message>
    <message>
        <source>&amp;Preview</source>
        <translation>&amp;Vista previa</translation>
    </message>
    <message>
        <source>&amp;Save Flight...</source>
        <translation>&amp;Guardar vuelo...</translation>
    </message>
    <message>
        <source>Write the previewed flight file and open it (then Map &gt; Process Flight)</source>
        <translation>Escribir el archivo de vuelo de la vista previa y abrirlo (luego Mapa &gt; Procesar vuelo)</translation>
    </message>
    <message>
        <source>Inputs</source>
        <translation>Datos de entrada</translation>
    </message>
    <message>
        <source>Flight &amp;log:</source>
        <translation>&amp;Registro de vuelo:</translation>
    </message>
    <message>
        <source>The drone&apos;s log: PX4 ULog (.ulg), ArduPilot DataFlash (.bin) or a CSV flight record</source>
        <translation>El registro del dron: PX4 ULog (.ulg), ArduPilot DataFlash (.bin) o un registro de vuelo CSV</translation>
    </message>
    <message>
        <source>Detect: PX4 ULog, ArduPilot DataFlash or DJI flight record CSV</source>
        <translation>Detectar: PX4 ULog, ArduPilot DataFlash o registro de vuelo DJI en CSV</translation>
    </message>
    <message>
        <source>CSV with the columns below</source>
        <translation>CSV con las columnas de abajo</translation>
    </message>
    <message>
        <source>Log &amp;columns:</source>
        <translation>&amp;Columnas del registro:</translation>
    </message>
    <message>
        <source>&amp;DEM (optional):</source>
        <translation>&amp;DEM (opcional):</translation>
    </message>
    <message>
        <source>none: flat ground at the take-off elevation</source>
        <translation>ninguno: terreno llano a la altitud del despegue</translation>
    </message>
    <message>
        <source>The terrain (DEM/DSM, any GDAL raster in any CRS): heights above ground from the log&apos;s altitude minus the terrain, and footprints on it</source>
        <translation>El terreno (DEM/DSM, cualquier ráster GDAL en cualquier SRC): alturas sobre el terreno a partir de la altitud del registro menos el terreno, y huellas sobre él</translation>
    </message>
    <message>
        <source>&amp;Estimate from the camera&apos;s GPS within</source>
        <translation>&amp;Estimar a partir del GPS de la cámara dentro de</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>± </source>
        <translation>± </translation>
    </message>
    <message>
        <source>G&amp;iven:</source>
        <translation>&amp;Indicado:</translation>
    </message>
    <message>
        <source>Camera clock + offset = GPS time</source>
        <translation>Reloj de la cámara + desfase = hora GPS</translation>
    </message>
    <message>
        <source>Clock &amp;offset:</source>
        <translation>De&amp;sfase del reloj:</translation>
    </message>
    <message>
        <source>A frame in a longer gap of the log is left out</source>
        <translation>Se omite un fotograma situado en un hueco más largo del registro</translation>
    </message>
    <message>
        <source>Longest log &amp;gap:</source>
        <translation>&amp;Hueco máximo del registro:</translation>
    </message>
    <message>
        <source>yaw </source>
        <translation>guiñada </translation>
    </message>
    <message>
        <source>pitch </source>
        <translation>cabeceo </translation>
    </message>
    <message>
        <source>roll </source>
        <translation>alabeo </translation>
    </message>
    <message>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <source>&amp;Boresight:</source>
        <translation>Ángulos de &amp;boresight:</translation>
    </message>
    <message>
        <source>Use the log&apos;s gimbal angles</source>
        <translation>Usar los ángulos del gimbal del registro</translation>
    </message>
    <message>
        <source>For frames without fov_deg:</source>
        <translation>Para fotogramas sin fov_deg:</translation>
    </message>
    <message>
        <source>Field of &amp;view:</source>
        <translation>Ca&amp;mpo de visión:</translation>
    </message>
    <message>
        <source>Strict: a frame the log does not cover is an error</source>
        <translation>Estricto: un fotograma que el registro no cubre es un error</translation>
    </message>
    <message>
        <source>Frames folder</source>
        <translation>Carpeta de fotogramas</translation>
    </message>
    <message>
        <source>Flight log</source>
        <translation>Registro de vuelo</translation>
    </message>
    <message>
        <source>Flight logs (*.ulg *.bin *.csv);;All files (*)</source>
        <translation>Registros de vuelo (*.ulg *.bin *.csv);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>DEM</source>
        <translation>DEM</translation>
    </message>
    <message>
        <source>Rasters (*.tif *.tiff *.img *.vrt *.asc);;All files (*)</source>
        <translation>Rásteres (*.tif *.tiff *.img *.vrt *.asc);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Choose the drone&apos;s flight log.</source>
        <translation>Elija el registro de vuelo del dron.</translation>
    </message>
    <message>
        <source>Name the CSV log&apos;s time, latitude and longitude columns (or let the log&apos;s format be detected).</source>
        <translation>Indique las columnas de hora, latitud y longitud del registro CSV (o deje que se detecte el formato del registro).</translation>
    </message>
    <message>
        <source>Cannot import the flight</source>
        <translation>No se puede importar el vuelo</translation>
    </message>
    <message>
        <source>Importing...</source>
        <translation>Importando...</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>%1 s, estimated from %2 of %3 camera GPS fixes (± %4 s, residual RMS %5 m)</source>
        <translation>%1 s, estimado a partir de %2 de %3 posiciones GPS de la cámara (± %4 s, residuo RMS %5 m)</translation>
    </message>
    <message>
        <source>%1 s, given</source>
        <translation>%1 s, indicado</translation>
    </message>
    <message numerus="yes">
        <source>%1 to %2 (%3 s), %4 m long, %n position(s)</source>
        <translation>
            <numerusform>%1 a %2 (%3 s), %4 m de longitud, %n posición</numerusform>
            <numerusform>%1 a %2 (%3 s), %4 m de longitud, %n posiciones</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n kept</source>
        <translation>
            <numerusform>%n conservado</numerusform>
            <numerusform>%n conservados</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n left out</source>
        <translation>
            <numerusform>%n omitido</numerusform>
            <numerusform>%n omitidos</numerusform>
        </translation>
    </message>
    <message>
        <source>flat ground at the take-off elevation (no DEM)</source>
        <translation>terreno llano a la altitud del despegue (sin DEM)</translation>
    </message>
    <message>
        <source>the DEM %1: the log&apos;s altitude minus the terrain under the camera</source>
        <translation>el DEM %1: la altitud del registro menos el terreno bajo la cámara</translation>
    </message>
    <message>
        <source>Warning: %1</source>
        <translation>Advertencia: %1</translation>
    </message>
    <message>
        <source>Note: %1</source>
        <translation>Nota: %1</translation>
    </message>
    <message>
        <source>Footprint not drawn: %1</source>
        <translation>Huella no dibujada: %1</translation>
    </message>
    <message>
        <source>No warnings from the log or the track.</source>
        <translation>Sin advertencias del registro ni de la trayectoria.</translation>
    </message>
    <message>
        <source>Preview of the import: Save Flight... writes it and opens it for Map &gt; Process Flight.</source>
        <translation>Vista previa de la importación: Guardar vuelo... escribe el vuelo y lo abre para Mapa &gt; Procesar vuelo.</translation>
    </message>
    <message>
        <source>Save flight</source>
        <translation>Guardar vuelo</translation>
    </message>
    <message>
        <source>Flight (*.json)</source>
        <translation>Vuelo (*.json)</translation>
    </message>
    <message>
        <source>Saving %1...</source>
        <translation>Guardando %1...</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>Se guardó %1</translation>
    </message>
    <message>
        <source>Cannot save the flight</source>
        <translation>No se puede guardar el vuelo</translation>
    </message>
    <message>
        <source>The inputs changed since the preview: Preview again before saving.</source>
        <translation>Los datos de entrada cambiaron desde la vista previa: pulse de nuevo Vista previa antes de guardar.</translation>
    </message>
    <message>
        <source>Choose the frames (a folder or a camera session file) and the flight log, then Preview.</source>
        <translation>Elija los fotogramas (una carpeta o un archivo de sesión de la cámara) y el registro de vuelo; luego Vista previa.</translation>
    </message>
    <message>
        <source>&amp;Frames:</source>
        <translation>&amp;Fotogramas:</translation>
    </message>
    <message>
        <source>a folder with telemetry.csv, or a session file (%1)</source>
        <translation>una carpeta con telemetry.csv o un archivo de sesión (%1)</translation>
    </message>
    <message>
        <source>A folder of cubes with telemetry.csv (the camera&apos;s time and, if it has one, its GPS), or a camera session file (%1: the camera&apos;s own record, read through its source plugin; the flight&apos;s frames then name the session&apos;s measurements)</source>
        <translation>Una carpeta de cubos con telemetry.csv (la hora de la cámara y, si lo tiene, su GPS) o un archivo de sesión de la cámara (%1: el registro propio de la cámara, leído a través de su plugin de fuente; los fotogramas del vuelo nombran entonces las mediciones de la sesión)</translation>
    </message>
    <message>
        <source>Folder...</source>
        <translation>Carpeta...</translation>
    </message>
    <message>
        <source>Choose a frames folder (cubes and telemetry.csv)</source>
        <translation>Elegir una carpeta de fotogramas (cubos y telemetry.csv)</translation>
    </message>
    <message>
        <source>Session...</source>
        <translation>Sesión...</translation>
    </message>
    <message>
        <source>Choose a camera session file (%1)</source>
        <translation>Elegir un archivo de sesión de la cámara (%1)</translation>
    </message>
    <message>
        <source>Camera session</source>
        <translation>Sesión de la cámara</translation>
    </message>
    <message>
        <source>Camera sessions (*%1);;All files (*)</source>
        <translation>Sesiones de cámara (*%1);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Session settings (%1)</source>
        <translation>Ajustes de la sesión (%1)</translation>
    </message>
    <message>
        <source>Session settings</source>
        <translation>Ajustes de la sesión</translation>
    </message>
    <message>
        <source>The source plugin %1 reads the session with these settings; processing the flight uses the same.</source>
        <translation>El plugin de fuente %1 lee la sesión con estos ajustes; el procesamiento del vuelo usa los mismos.</translation>
    </message>
    <message>
        <source>The source plugin %1 that reads camera sessions is not loaded (Help &gt; About Plugins): a session cannot be imported without it.</source>
        <translation>El plugin de fuente %1 que lee las sesiones de cámara no está cargado (Ayuda &gt; Acerca de los plugins): sin él no se puede importar una sesión.</translation>
    </message>
    <message>
        <source>Choose the frames: a folder (the cubes and telemetry.csv) or a camera session file (%1).</source>
        <translation>Elija los fotogramas: una carpeta (los cubos y telemetry.csv) o un archivo de sesión de la cámara (%1).</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::LibraryDocument</name>
    <message>
        <source>Recovered changes</source>
        <translation>Cambios recuperados</translation>
    </message>
    <message>
        <source>Rename &quot;%1&quot; to &quot;%2&quot;</source>
        <translation>Renombrar «%1» como «%2»</translation>
    </message>
    <message>
        <source>Recolour &quot;%1&quot;</source>
        <translation>Cambiar el color de «%1»</translation>
    </message>
    <message>
        <source>Change the label path of &quot;%1&quot;</source>
        <translation>Cambiar la ruta de etiqueta de «%1»</translation>
    </message>
    <message>
        <source>Delete &quot;%1&quot;</source>
        <translation>Eliminar «%1»</translation>
    </message>
    <message numerus="yes">
        <source>Import %n class(es) from %1</source>
        <translation>
            <numerusform>Importar %n clase de %1</numerusform>
            <numerusform>Importar %n clases de %1</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>spectramap::gui::LibraryFiles</name>
    <message>
        <source>New, empty library: pick pixels to add classes</source>
        <translation>Biblioteca nueva y vacía: elija píxeles para añadir clases</translation>
    </message>
    <message>
        <source>Open flight</source>
        <translation>Abrir vuelo</translation>
    </message>
    <message>
        <source>The flight comes with its library %1. Open it in place of the current library?</source>
        <translation>El vuelo trae su biblioteca %1. ¿Abrirla en lugar de la biblioteca actual?</translation>
    </message>
    <message>
        <source>Cannot open library</source>
        <translation>No se puede abrir la biblioteca</translation>
    </message>
    <message>
        <source>Library saved to %1</source>
        <translation>Biblioteca guardada en %1</translation>
    </message>
    <message>
        <source>Cannot save library</source>
        <translation>No se puede guardar la biblioteca</translation>
    </message>
    <message>
        <source>Import library</source>
        <translation>Importar biblioteca</translation>
    </message>
    <message>
        <source>Spectral libraries (*.json *.sli *.hdr *.txt *.csv);;All files (*)</source>
        <translation>Bibliotecas espectrales (*.json *.sli *.hdr *.txt *.csv);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Export library</source>
        <translation>Exportar biblioteca</translation>
    </message>
    <message>
        <source>Spectramap library (*.json);;ENVI spectral library (*.sli)</source>
        <translation>Biblioteca de Spectramap (*.json);;Biblioteca espectral ENVI (*.sli)</translation>
    </message>
    <message>
        <source>Cannot import library</source>
        <translation>No se puede importar la biblioteca</translation>
    </message>
    <message numerus="yes">
        <source>Imported %n class(es) from %1</source>
        <translation>
            <numerusform>%n clase importada de %1</numerusform>
            <numerusform>%n clases importadas de %1</numerusform>
        </translation>
    </message>
    <message>
        <source>Library exported to %1</source>
        <translation>Biblioteca exportada a %1</translation>
    </message>
    <message>
        <source>Cannot export library</source>
        <translation>No se puede exportar la biblioteca</translation>
    </message>
    <message>
        <source>Save library</source>
        <translation>Guardar biblioteca</translation>
    </message>
    <message>
        <source>Library (*.json)</source>
        <translation>Biblioteca (*.json)</translation>
    </message>
    <message>
        <source>Unsaved library</source>
        <translation>Biblioteca sin guardar</translation>
    </message>
    <message>
        <source>The spectral library has unsaved changes. Save them?</source>
        <translation>La biblioteca espectral tiene cambios sin guardar. ¿Guardarlos?</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::LibraryPanel</name>
    <message>
        <source>Colour</source>
        <translation>Color</translation>
    </message>
    <message>
        <source>Change the class colour</source>
        <translation>Cambiar el color de la clase</translation>
    </message>
    <message>
        <source>Label</source>
        <translation>Etiqueta</translation>
    </message>
    <message>
        <source>Change the instanceLabel path (e.g. landscape/water)</source>
        <translation>Cambiar la ruta instanceLabel (p. ej., paisaje/agua)</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Eliminar</translation>
    </message>
    <message>
        <source>Delete the class (undo with Edit &gt; Undo)</source>
        <translation>Eliminar la clase (se deshace con Editar &gt; Deshacer)</translation>
    </message>
    <message>
        <source>Import...</source>
        <translation>Importar...</translation>
    </message>
    <message>
        <source>Add classes from a library file (JSON, ENVI .sli, USGS, ECOSTRESS, CSV)</source>
        <translation>Añadir clases desde un archivo de biblioteca (JSON, ENVI .sli, USGS, ECOSTRESS, CSV)</translation>
    </message>
    <message>
        <source>Export...</source>
        <translation>Exportar...</translation>
    </message>
    <message>
        <source>Write the library as JSON or ENVI .sli</source>
        <translation>Escribir la biblioteca como JSON o ENVI .sli</translation>
    </message>
    <message>
        <source>(no label path)</source>
        <translation>(sin ruta de etiqueta)</translation>
    </message>
    <message>
        <source>%1
id %2, %3 spectrum(s)
%4</source>
        <translation>%1
ID %2, %3 espectro(s)
%4</translation>
    </message>
    <message>
        <source>Colour of %1</source>
        <translation>Color de %1</translation>
    </message>
    <message>
        <source>Label path</source>
        <translation>Ruta de etiqueta</translation>
    </message>
    <message>
        <source>instanceLabel path of %1 (e.g. landscape/vegetation/grass):</source>
        <translation>Ruta instanceLabel de %1 (p. ej., paisaje/vegetación/hierba):</translation>
    </message>
    <message>
        <source>Delete Class</source>
        <translation>Eliminar clase</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::LiveDialog</name>
    <message>
        <source>Live Mapping</source>
        <translation>Cartografía en vivo</translation>
    </message>
    <message>
        <source>Recording (flight, cube folder + telemetry, session file)</source>
        <translation>Grabación (vuelo, carpeta de cubos + telemetría, archivo de sesión)</translation>
    </message>
    <message>
        <source>Live camera</source>
        <translation>Cámara en vivo</translation>
    </message>
    <message>
        <source>Simulated camera (from a recording)</source>
        <translation>Cámara simulada (a partir de una grabación)</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>Examinar...</translation>
    </message>
    <message>
        <source>At the recorded times</source>
        <translation>En los tiempos grabados</translation>
    </message>
    <message>
        <source>At a fixed rate</source>
        <translation>A frecuencia fija</translation>
    </message>
    <message>
        <source>As fast as possible</source>
        <translation>Lo más rápido posible</translation>
    </message>
    <message>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <source>Loop the recording</source>
        <translation>Reproducir la grabación en bucle</translation>
    </message>
    <message>
        <source>Frames waiting for the pipeline; when it falls behind the oldest are dropped</source>
        <translation>Fotogramas en espera de procesamiento; si este se retrasa, se descartan los más antiguos</translation>
    </message>
    <message>
        <source>&amp;Source:</source>
        <translation>&amp;Fuente:</translation>
    </message>
    <message>
        <source>&amp;Open:</source>
        <translation>&amp;Abrir:</translation>
    </message>
    <message>
        <source>&amp;Path:</source>
        <translation>&amp;Ruta:</translation>
    </message>
    <message>
        <source>Pa&amp;ce:</source>
        <translation>Ri&amp;tmo:</translation>
    </message>
    <message>
        <source>&amp;Rate:</source>
        <translation>Fre&amp;cuencia:</translation>
    </message>
    <message>
        <source>&amp;Queue:</source>
        <translation>C&amp;ola:</translation>
    </message>
    <message>
        <source>Go Live</source>
        <translation>Iniciar en vivo</translation>
    </message>
    <message>
        <source>Recording folder</source>
        <translation>Carpeta de la grabación</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::MainWindow</name>
    <message>
        <source>Spectramap[*]</source>
        <translation>Spectramap[*]</translation>
    </message>
    <message>
        <source>Open a cube or a flight to begin</source>
        <translation>Abra un cubo o un vuelo para empezar</translation>
    </message>
    <message>
        <source>%1 nm</source>
        <translation>%1 nm</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Archivo</translation>
    </message>
    <message>
        <source>Open &amp;Cube...</source>
        <translation>Abrir &amp;cubo...</translation>
    </message>
    <message>
        <source>Open cube</source>
        <translation>Abrir cubo</translation>
    </message>
    <message>
        <source>Cubes (*.hdr *.img *.tif *.tiff *.mat);;All files (*)</source>
        <translation>Cubos (*.hdr *.img *.tif *.tiff *.mat);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Open &amp;Flight...</source>
        <translation>Abrir &amp;vuelo...</translation>
    </message>
    <message>
        <source>Open flight</source>
        <translation>Abrir vuelo</translation>
    </message>
    <message>
        <source>Flight (*.json)</source>
        <translation>Vuelo (*.json)</translation>
    </message>
    <message>
        <source>Open &amp;Library...</source>
        <translation>Abrir &amp;biblioteca...</translation>
    </message>
    <message>
        <source>Open library</source>
        <translation>Abrir biblioteca</translation>
    </message>
    <message>
        <source>Library (*.json)</source>
        <translation>Biblioteca (*.json)</translation>
    </message>
    <message>
        <source>&amp;Save Library</source>
        <translation>&amp;Guardar biblioteca</translation>
    </message>
    <message>
        <source>Save Library &amp;As...</source>
        <translation>Guardar biblioteca c&amp;omo...</translation>
    </message>
    <message>
        <source>&amp;Recent Files</source>
        <translation>Archivos &amp;recientes</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Salir</translation>
    </message>
    <message>
        <source>&amp;Library</source>
        <translation>&amp;Biblioteca</translation>
    </message>
    <message>
        <source>&amp;Add Class from Pixel...</source>
        <translation>&amp;Añadir clase desde píxel...</translation>
    </message>
    <message>
        <source>Make a class of the picked pixel&apos;s spectrum and classify again</source>
        <translation>Crear una clase con el espectro del píxel elegido y volver a clasificar</translation>
    </message>
    <message>
        <source>&amp;Pin Pixel Spectrum</source>
        <translation>&amp;Fijar espectro del píxel</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ver</translation>
    </message>
    <message>
        <source>Zoom to &amp;Fit</source>
        <translation>&amp;Ajustar a la ventana</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>A&amp;yuda</translation>
    </message>
    <message>
        <source>&amp;About Spectramap</source>
        <translation>&amp;Acerca de Spectramap</translation>
    </message>
    <message>
        <source>About Spectramap</source>
        <translation>Acerca de Spectramap</translation>
    </message>
    <message>
        <source>&lt;b&gt;Spectramap %1&lt;/b&gt;&lt;p&gt;Hyperspectral frames to georeferenced semantic maps, with no training data.&lt;/p&gt;</source>
        <translation>&lt;b&gt;Spectramap %1&lt;/b&gt;&lt;p&gt;De fotogramas hiperespectrales a mapas semánticos georreferenciados, sin datos de entrenamiento.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>About &amp;Plugins...</source>
        <translation>Acerca de los &amp;plugins...</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>Acerca de &amp;Qt</translation>
    </message>
    <message>
        <source>Main</source>
        <translation>Principal</translation>
    </message>
    <message>
        <source>Frames</source>
        <translation>Fotogramas</translation>
    </message>
    <message>
        <source>Library</source>
        <translation>Biblioteca</translation>
    </message>
    <message>
        <source>Classification</source>
        <translation>Clasificación</translation>
    </message>
    <message>
        <source>Spectral Plot</source>
        <translation>Gráfico espectral</translation>
    </message>
    <message>
        <source>Spectramap - %1[*]</source>
        <translation>Spectramap - %1[*]</translation>
    </message>
    <message>
        <source>Cannot open cube</source>
        <translation>No se puede abrir el cubo</translation>
    </message>
    <message>
        <source>Frame %1  (%2 m AGL, heading %3°)</source>
        <translation>Fotograma %1  (%2 m AGL, rumbo %3°)</translation>
    </message>
    <message>
        <source>Cannot open flight</source>
        <translation>No se puede abrir el vuelo</translation>
    </message>
    <message>
        <source>Frame %1</source>
        <translation>Fotograma %1</translation>
    </message>
    <message>
        <source>Cannot open frame</source>
        <translation>No se puede abrir el fotograma</translation>
    </message>
    <message>
        <source>Add class</source>
        <translation>Añadir clase</translation>
    </message>
    <message>
        <source>Click a pixel first</source>
        <translation>Haga clic primero en un píxel</translation>
    </message>
    <message>
        <source>Class %1</source>
        <translation>Clase %1</translation>
    </message>
    <message>
        <source>Added class &quot;%1&quot; from pixel (%2, %3)</source>
        <translation>Clase «%1» añadida desde el píxel (%2, %3)</translation>
    </message>
    <message>
        <source>Cannot add class</source>
        <translation>No se puede añadir la clase</translation>
    </message>
    <message>
        <source>x %1, y %2</source>
        <translation>x %1, y %2</translation>
    </message>
    <message>
        <source>Frame</source>
        <translation>Fotograma</translation>
    </message>
    <message>
        <source>Map</source>
        <translation>Mapa</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Editar</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Deshacer</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Rehacer</translation>
    </message>
    <message>
        <source>&amp;Import Classes...</source>
        <translation>&amp;Importar clases...</translation>
    </message>
    <message>
        <source>&amp;Export Library...</source>
        <translation>&amp;Exportar biblioteca...</translation>
    </message>
    <message>
        <source>&amp;Map</source>
        <translation>&amp;Mapa</translation>
    </message>
    <message>
        <source>&amp;Process Flight</source>
        <translation>&amp;Procesar vuelo</translation>
    </message>
    <message>
        <source>Classify, vectorize, georeference and stitch every frame of the flight</source>
        <translation>Clasificar, vectorizar, georreferenciar y unir todos los fotogramas del vuelo</translation>
    </message>
    <message>
        <source>&amp;Export Map...</source>
        <translation>&amp;Exportar mapa...</translation>
    </message>
    <message>
        <source>Go &amp;Live...</source>
        <translation>Iniciar modo en &amp;vivo...</translation>
    </message>
    <message>
        <source>Map frames as a camera (or a replayed recording) delivers them</source>
        <translation>Cartografiar los fotogramas a medida que los entrega una cámara (o una grabación reproducida)</translation>
    </message>
    <message>
        <source>&amp;Stop Live</source>
        <translation>&amp;Detener modo en vivo</translation>
    </message>
    <message>
        <source>Zoom Map to &amp;Fit</source>
        <translation>&amp;Ajustar mapa a la ventana</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>&amp;Herramientas</translation>
    </message>
    <message>
        <source>&amp;Accuracy Assessment...</source>
        <translation>&amp;Evaluación de la exactitud...</translation>
    </message>
    <message>
        <source>Accuracy assessment</source>
        <translation>Evaluación de la exactitud</translation>
    </message>
    <message>
        <source>Open a cube (with a classifier plugin loaded) first.</source>
        <translation>Abra primero un cubo (con un plugin de clasificación cargado).</translation>
    </message>
    <message>
        <source>Cannot edit the library</source>
        <translation>No se puede editar la biblioteca</translation>
    </message>
    <message>
        <source>Attribute</source>
        <translation>Atributo</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Valor</translation>
    </message>
    <message>
        <source>Map Feature</source>
        <translation>Entidad del mapa</translation>
    </message>
    <message>
        <source>Processing</source>
        <translation>Procesamiento</translation>
    </message>
    <message>
        <source>A flight is being processed. Stop it and quit?</source>
        <translation>Se está procesando un vuelo. ¿Detenerlo y salir?</translation>
    </message>
    <message>
        <source>Add class &quot;%1&quot;</source>
        <translation>Añadir la clase «%1»</translation>
    </message>
    <message>
        <source>Process flight</source>
        <translation>Procesar vuelo</translation>
    </message>
    <message>
        <source>Open a flight first (File &gt; Open Flight)</source>
        <translation>Abra primero un vuelo (Archivo &gt; Abrir vuelo)</translation>
    </message>
    <message>
        <source>The library has no classes: pick pixels or open a library first</source>
        <translation>La biblioteca no tiene clases: elija primero píxeles o abra una biblioteca</translation>
    </message>
    <message>
        <source>Live mapping</source>
        <translation>Cartografía en vivo</translation>
    </message>
    <message>
        <source>Cannot recover the library</source>
        <translation>No se puede recuperar la biblioteca</translation>
    </message>
    <message>
        <source>Cannot recover the map</source>
        <translation>No se puede recuperar el mapa</translation>
    </message>
    <message>
        <source>Recovered the session saved %1</source>
        <translation>Se recuperó la sesión guardada el %1</translation>
    </message>
    <message>
        <source>Recover session</source>
        <translation>Recuperar sesión</translation>
    </message>
    <message>
        <source>Spectramap did not close properly. Recover the session saved %1?

%2%3</source>
        <translation>Spectramap no se cerró correctamente. ¿Recuperar la sesión guardada el %1?

%2%3</translation>
    </message>
    <message>
        <source>
with its processed map</source>
        <translation>
con su mapa procesado</translation>
    </message>
    <message>
        <source>False RGB</source>
        <translation>RGB en falso color</translation>
    </message>
    <message>
        <source> False RGB: </source>
        <translation> RGB en falso color: </translation>
    </message>
    <message>
        <source>R</source>
        <translation>R</translation>
    </message>
    <message>
        <source>G</source>
        <translation>G</translation>
    </message>
    <message>
        <source>B</source>
        <translation>B</translation>
    </message>
    <message>
        <source> nm</source>
        <translation> nm</translation>
    </message>
    <message>
        <source>Open a flight (flight.json): its frames, poses and library</source>
        <translation>Abrir un vuelo (flight.json): sus fotogramas, poses y biblioteca</translation>
    </message>
    <message>
        <source>&amp;New Library</source>
        <translation>&amp;Nueva biblioteca</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>Deshacer</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>Rehacer</translation>
    </message>
    <message>
        <source>Undo %1</source>
        <translation>Deshacer %1</translation>
    </message>
    <message>
        <source>Nothing to undo</source>
        <translation>Nada que deshacer</translation>
    </message>
    <message>
        <source>Redo %1</source>
        <translation>Rehacer %1</translation>
    </message>
    <message>
        <source>Nothing to redo</source>
        <translation>Nada que rehacer</translation>
    </message>
    <message>
        <source>Cannot open</source>
        <translation>No se puede abrir</translation>
    </message>
    <message>
        <source>Stop the running flight processing or live run first.</source>
        <translation>Detenga primero el procesamiento del vuelo o el modo en vivo en curso.</translation>
    </message>
    <message>
        <source>the spectral library&apos;s changes (%1)</source>
        <translation>los cambios de la biblioteca espectral (%1)</translation>
    </message>
    <message>
        <source>never saved</source>
        <translation>nunca guardada</translation>
    </message>
    <message numerus="yes">
        <source>the processed map (%n feature(s)), not exported</source>
        <translation>
            <numerusform>el mapa procesado (%n entidad), sin exportar</numerusform>
            <numerusform>el mapa procesado (%n entidades), sin exportar</numerusform>
        </translation>
    </message>
    <message>
        <source>Map &amp;Accuracy...</source>
        <translation>E&amp;xactitud del mapa...</translation>
    </message>
    <message>
        <source>Compare the stitched map with a georeferenced truth raster</source>
        <translation>Comparar el mapa unido con un ráster de referencia georreferenciado</translation>
    </message>
    <message>
        <source>Map accuracy</source>
        <translation>Exactitud del mapa</translation>
    </message>
    <message>
        <source>Process a flight first (Map &gt; Process Flight): there is no map to assess.</source>
        <translation>Procese primero un vuelo (Mapa &gt; Procesar vuelo): no hay ningún mapa que evaluar.</translation>
    </message>
    <message>
        <source>&amp;Calibration...</source>
        <translation>&amp;Calibración...</translation>
    </message>
    <message>
        <source>Calibrate the flight&apos;s raw counts to reflectance: dark and white references, panels in the frames</source>
        <translation>Calibrar los valores brutos del vuelo a reflectancia: referencias oscura y blanca, paneles en los fotogramas</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>Calibración</translation>
    </message>
    <message>
        <source>Open a flight first (File &gt; Open Flight): a calibration belongs to the flight whose frames it calibrates.</source>
        <translation>Abra primero un vuelo (Archivo &gt; Abrir vuelo): una calibración pertenece al vuelo cuyos fotogramas calibra.</translation>
    </message>
    <message>
        <source>Draw a panel</source>
        <translation>Dibujar un panel</translation>
    </message>
    <message>
        <source>Show a frame of the flight first: panels are drawn on its frames.</source>
        <translation>Muestre primero un fotograma del vuelo: los paneles se dibujan en sus fotogramas.</translation>
    </message>
    <message>
        <source>Drag a rectangle over the panel on frame %1 (Esc cancels)</source>
        <translation>Arrastre un rectángulo sobre el panel del fotograma %1 (Esc cancela)</translation>
    </message>
    <message>
        <source>Cannot apply the calibration</source>
        <translation>No se puede aplicar la calibración</translation>
    </message>
    <message>
        <source>the flight has no file to save it to</source>
        <translation>el vuelo no tiene ningún archivo en el que guardarla</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Calibration applied and saved to %1</source>
        <translation>Calibración aplicada y guardada en %1</translation>
    </message>
    <message>
        <source>I&amp;mport Flight...</source>
        <translation>I&amp;mportar vuelo...</translation>
    </message>
    <message>
        <source>Pose a folder of frames from the drone&apos;s flight log (PX4, ArduPilot, DJI CSV) and write its flight file</source>
        <translation>Asignar poses a una carpeta de fotogramas a partir del registro de vuelo del dron (PX4, ArduPilot, DJI CSV) y escribir su archivo de vuelo</translation>
    </message>
    <message>
        <source>Open &amp;Team Map...</source>
        <translation>Abrir &amp;mapa de equipo...</translation>
    </message>
    <message>
        <source>Show the flights of a team map store (a GeoPackage or PostGIS)</source>
        <translation>Mostrar los vuelos de un almacén de mapa de equipo (GeoPackage o PostGIS)</translation>
    </message>
    <message>
        <source>P&amp;ublish Flight...</source>
        <translation>P&amp;ublicar vuelo...</translation>
    </message>
    <message>
        <source>Publish the processed flight into a team map store</source>
        <translation>Publicar el vuelo procesado en un almacén de mapa de equipo</translation>
    </message>
    <message>
        <source>Team Map</source>
        <translation>Mapa de equipo</translation>
    </message>
    <message>
        <source>Flight published</source>
        <translation>Vuelo publicado</translation>
    </message>
    <message>
        <source>Open team map</source>
        <translation>Abrir mapa de equipo</translation>
    </message>
    <message>
        <source>Give a store: a .gpkg file or PG:service=NAME</source>
        <translation>Indique un almacén: un archivo .gpkg o PG:service=NAME</translation>
    </message>
    <message>
        <source>Publish flight</source>
        <translation>Publicar vuelo</translation>
    </message>
    <message>
        <source>Process a flight first (Map &gt; Process Flight): there is no map to publish.</source>
        <translation>Procese primero un vuelo (Mapa &gt; Procesar vuelo): no hay ningún mapa que publicar.</translation>
    </message>
    <message>
        <source>Wait for the running flight processing or live run to end.</source>
        <translation>Espere a que termine el procesamiento del vuelo o el modo en vivo en curso.</translation>
    </message>
    <message>
        <source>A flight is being published: wait for it to land.</source>
        <translation>Se está publicando un vuelo: espere a que aterrice.</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::MapAccuracyPanel</name>
    <message>
        <source>Georeferenced label raster in the map&apos;s CRS (0 = unlabelled)</source>
        <translation>Ráster de etiquetas georreferenciado en el SRC del mapa (0 = sin etiqueta)</translation>
    </message>
    <message>
        <source>Map truth raster</source>
        <translation>Ráster de referencia del mapa</translation>
    </message>
    <message>
        <source>Map:</source>
        <translation>Mapa:</translation>
    </message>
    <message>
        <source>&amp;Truth raster:</source>
        <translation>Ráster de &amp;referencia:</translation>
    </message>
    <message>
        <source>Stitched map against a georeferenced truth</source>
        <translation>Mapa unido frente a una referencia georreferenciada</translation>
    </message>
    <message>
        <source>&amp;Evaluate Map</source>
        <translation>&amp;Evaluar mapa</translation>
    </message>
    <message>
        <source>Overall accuracy</source>
        <translation>Exactitud global</translation>
    </message>
    <message>
        <source>Evaluated area (m²)</source>
        <translation>Área evaluada (m²)</translation>
    </message>
    <message>
        <source>Edge error mean (m)</source>
        <translation>Error de borde medio (m)</translation>
    </message>
    <message>
        <source>Edge error median (m)</source>
        <translation>Error de borde mediano (m)</translation>
    </message>
    <message>
        <source>Edge error p90 (m)</source>
        <translation>Error de borde p90 (m)</translation>
    </message>
    <message>
        <source>Inside the frames&apos; footprints, on the truth&apos;s grid; classes matched by name. Edge error: the distance from each class boundary to the nearest boundary of the other raster.</source>
        <translation>Dentro de las huellas de los fotogramas, en la cuadrícula de la referencia; clases asociadas por nombre. Error de borde: la distancia de cada límite de clase al límite más cercano del otro ráster.</translation>
    </message>
    <message>
        <source>Class</source>
        <translation>Clase</translation>
    </message>
    <message>
        <source>IoU</source>
        <translation>IoU</translation>
    </message>
    <message>
        <source>Truth m²</source>
        <translation>Referencia (m²)</translation>
    </message>
    <message>
        <source>Map m²</source>
        <translation>Mapa (m²)</translation>
    </message>
    <message>
        <source>Export map accuracy</source>
        <translation>Exportar la exactitud del mapa</translation>
    </message>
    <message>
        <source>Figures</source>
        <translation>Métricas</translation>
    </message>
    <message>
        <source>none yet: process a flight first (Map &gt; Process Flight)</source>
        <translation>aún ninguno: procese primero un vuelo (Mapa &gt; Procesar vuelo)</translation>
    </message>
    <message numerus="yes">
        <source>%n frame(s), </source>
        <translation>
            <numerusform>%n fotograma, </numerusform>
            <numerusform>%n fotogramas, </numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n feature(s) in %1</source>
        <translation>
            <numerusform>%n entidad en %1</numerusform>
            <numerusform>%n entidades en %1</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 is a map-level truth: compare the stitched map with it here (Evaluate Map).</source>
        <translation>%1 es una referencia a nivel de mapa: compare aquí el mapa unido con ella (Evaluar mapa).</translation>
    </message>
    <message>
        <source>%1 is a map-level truth: process a flight first (Map &gt; Process Flight), then compare its stitched map with it here.</source>
        <translation>%1 es una referencia a nivel de mapa: procese primero un vuelo (Mapa &gt; Procesar vuelo) y compare después aquí su mapa unido con ella.</translation>
    </message>
    <message>
        <source>There is no map: process a flight first (Map &gt; Process Flight).</source>
        <translation>No hay ningún mapa: procese primero un vuelo (Mapa &gt; Procesar vuelo).</translation>
    </message>
    <message>
        <source>Comparing the map with the truth...</source>
        <translation>Comparando el mapa con la referencia...</translation>
    </message>
    <message>
        <source>Canceled.</source>
        <translation>Cancelado.</translation>
    </message>
    <message numerus="yes">
        <source>Evaluated %1 m² inside %n footprint(s).</source>
        <translation>
            <numerusform>Se evaluaron %1 m² dentro de %n huella.</numerusform>
            <numerusform>Se evaluaron %1 m² dentro de %n huellas.</numerusform>
        </translation>
    </message>
    <message>
        <source>Map accuracy</source>
        <translation>Exactitud del mapa</translation>
    </message>
    <message>
        <source>Wrote %1</source>
        <translation>Se escribió %1</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::MapCanvas</name>
    <message>
        <source>Process a flight to build the map (Map &gt; Process Flight)</source>
        <translation>Procese un vuelo para crear el mapa (Mapa &gt; Procesar vuelo)</translation>
    </message>
    <message>
        <source>frame %1</source>
        <translation>fotograma %1</translation>
    </message>
    <message>
        <source>%1 km</source>
        <translation>%1 km</translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <source>Classes</source>
        <translation>Clases</translation>
    </message>
    <message>
        <source>%1  (%2 m²)</source>
        <translation>%1  (%2 m²)</translation>
    </message>
    <message>
        <source>WGS 84 / UTM zone %1%2 (EPSG:%3)</source>
        <translation>WGS 84 / UTM zona %1%2 (EPSG:%3)</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::MapView</name>
    <message>
        <source>Live: %1 received, %2 processed, %3 dropped; last latency %4 ms</source>
        <translation>En vivo: %1 recibidos, %2 procesados, %3 descartados; última latencia %4 ms</translation>
    </message>
    <message>
        <source>Processing the flight...</source>
        <translation>Procesando el vuelo...</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <source>Process Flight</source>
        <translation>Procesar vuelo</translation>
    </message>
    <message>
        <source>Processing frame %1 (%2 of %3)...</source>
        <translation>Procesando fotograma %1 (%2 de %3)...</translation>
    </message>
    <message>
        <source>Processed %1 of %2 frames</source>
        <translation>%1 de %2 fotogramas procesados</translation>
    </message>
    <message numerus="yes">
        <source>Processing %n frame(s)...</source>
        <translation>
            <numerusform>Procesando %n fotograma...</numerusform>
            <numerusform>Procesando %n fotogramas...</numerusform>
        </translation>
    </message>
    <message>
        <source>Canceling: the frames done so far stay in the map...</source>
        <translation>Cancelando: los fotogramas ya procesados permanecen en el mapa...</translation>
    </message>
    <message>
        <source>Canceling...</source>
        <translation>Cancelando...</translation>
    </message>
    <message>
        <source>Processing failed</source>
        <translation>Falló el procesamiento</translation>
    </message>
    <message numerus="yes">
        <source>Canceled after %n frame(s)</source>
        <translation>
            <numerusform>Cancelado tras %n fotograma</numerusform>
            <numerusform>Cancelado tras %n fotogramas</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Processed %n frame(s)</source>
        <translation>
            <numerusform>%n fotograma procesado</numerusform>
            <numerusform>%n fotogramas procesados</numerusform>
        </translation>
    </message>
    <message>
        <source>: %1 features, %2 ms</source>
        <translation>: %1 entidades, %2 ms</translation>
    </message>
    <message>
        <source>Some frames failed</source>
        <translation>Algunos fotogramas fallaron</translation>
    </message>
    <message numerus="yes">
        <source>%n frame(s) could not be processed:
</source>
        <translation>
            <numerusform>No se pudo procesar %n fotograma:
</numerusform>
            <numerusform>No se pudieron procesar %n fotogramas:
</numerusform>
        </translation>
    </message>
    <message>
        <source>Live: waiting for frames from %1...</source>
        <translation>En vivo: esperando fotogramas de %1...</translation>
    </message>
    <message>
        <source>Live mapping failed</source>
        <translation>Falló la cartografía en vivo</translation>
    </message>
    <message>
        <source>Live run ended: %1 received, %2 processed, %3 dropped, %7 failed; latency median %4 ms, p95 %5 ms; %6 Hz</source>
        <translation>Ejecución en vivo terminada: %1 recibidos, %2 procesados, %3 descartados, %7 fallidos; latencia mediana %4 ms, p95 %5 ms; %6 Hz</translation>
    </message>
    <message>
        <source>Unexported map</source>
        <translation>Mapa sin exportar</translation>
    </message>
    <message numerus="yes">
        <source>The processed map (%n feature(s)) has not been exported. Export it first?</source>
        <translation>
            <numerusform>El mapa procesado (%n entidad) no se ha exportado. ¿Exportarlo primero?</numerusform>
            <numerusform>El mapa procesado (%n entidades) no se ha exportado. ¿Exportarlo primero?</numerusform>
        </translation>
    </message>
    <message>
        <source>&amp;Export...</source>
        <translation>&amp;Exportar...</translation>
    </message>
    <message>
        <source>An autosave keeps it only until Spectramap closes cleanly.</source>
        <translation>Un guardado automático lo conserva solo hasta que Spectramap se cierre correctamente.</translation>
    </message>
    <message>
        <source>Export map</source>
        <translation>Exportar mapa</translation>
    </message>
    <message>
        <source>Process a flight first: there is no map to export</source>
        <translation>Procese primero un vuelo: no hay ningún mapa que exportar</translation>
    </message>
    <message>
        <source>Map exported to %1</source>
        <translation>Mapa exportado a %1</translation>
    </message>
    <message>
        <source>Cannot export the map</source>
        <translation>No se puede exportar el mapa</translation>
    </message>
    <message>
        <source>Feature id</source>
        <translation>ID de entidad</translation>
    </message>
    <message>
        <source>Class</source>
        <translation>Clase</translation>
    </message>
    <message>
        <source>Class id</source>
        <translation>ID de clase</translation>
    </message>
    <message>
        <source>instanceLabel</source>
        <translation>instanceLabel</translation>
    </message>
    <message>
        <source>Area</source>
        <translation>Área</translation>
    </message>
    <message>
        <source>%1 m²</source>
        <translation>%1 m²</translation>
    </message>
    <message>
        <source>Frames</source>
        <translation>Fotogramas</translation>
    </message>
    <message>
        <source>Mean score</source>
        <translation>Puntuación media</translation>
    </message>
    <message>
        <source>Colour</source>
        <translation>Color</translation>
    </message>
    <message>
        <source>n/a</source>
        <translation>n/d</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source> (%1 %2)</source>
        <translation> (%1 %2)</translation>
    </message>
    <message>
        <source>%1° %2, %3° %4  (E %5 m, N %6 m)</source>
        <translation>%1° %2, %3° %4  (E %5 m, N %6 m)</translation>
    </message>
    <message>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <source>S</source>
        <translation>S</translation>
    </message>
    <message>
        <source>E</source>
        <translation>E</translation>
    </message>
    <message>
        <source>W</source>
        <translation>O</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::PanelTable</name>
    <message>
        <source>Name</source>
        <translation>Nombre</translation>
    </message>
    <message>
        <source>Frame</source>
        <translation>Fotograma</translation>
    </message>
    <message>
        <source>X</source>
        <translation>X</translation>
    </message>
    <message>
        <source>Y</source>
        <translation>Y</translation>
    </message>
    <message>
        <source>Width</source>
        <translation>Ancho</translation>
    </message>
    <message>
        <source>Height</source>
        <translation>Alto</translation>
    </message>
    <message>
        <source>Reflectance</source>
        <translation>Reflectancia</translation>
    </message>
    <message>
        <source>Spectrum file</source>
        <translation>Archivo de espectro</translation>
    </message>
    <message>
        <source>The panel&apos;s reflectance as a fraction (0.99), or leave it empty and give a spectrum file</source>
        <translation>Reflectancia del panel como fracción (0.99), o déjela vacía e indique un archivo de espectro</translation>
    </message>
    <message>
        <source>The panel&apos;s reflectance spectrum (CSV or any library format), resampled to the bands</source>
        <translation>Espectro de reflectancia del panel (CSV o cualquier formato de biblioteca), remuestreado a las bandas</translation>
    </message>
    <message>
        <source>Panel row %1: %2 &quot;%3&quot; is not a whole number</source>
        <translation>Fila de panel %1: %2 «%3» no es un número entero</translation>
    </message>
    <message>
        <source>Panel row %1: give the reflectance (a fraction such as 0.99) or a spectrum file; &quot;%2&quot; is not a number</source>
        <translation>Fila de panel %1: indique la reflectancia (una fracción como 0.99) o un archivo de espectro; «%2» no es un número</translation>
    </message>
    <message>
        <source>panel %1</source>
        <translation>panel %1</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::PlotExportDialog</name>
    <message>
        <source>Plot Image Size</source>
        <translation>Tamaño de la imagen del gráfico</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source> dpi</source>
        <translation> ppp</translation>
    </message>
    <message>
        <source>&amp;Width:</source>
        <translation>&amp;Ancho:</translation>
    </message>
    <message>
        <source>&amp;Height:</source>
        <translation>A&amp;lto:</translation>
    </message>
    <message>
        <source>&amp;Resolution:</source>
        <translation>&amp;Resolución:</translation>
    </message>
    <message>
        <source>Print size:</source>
        <translation>Tamaño de impresión:</translation>
    </message>
    <message>
        <source>%1 x %2 cm</source>
        <translation>%1 x %2 cm</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::PluginsDialog</name>
    <message>
        <source>About Plugins</source>
        <translation>Acerca de los plugins</translation>
    </message>
    <message>
        <source>Id</source>
        <translation>Id</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Nombre</translation>
    </message>
    <message>
        <source>Version</source>
        <translation>Versión</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Estado</translation>
    </message>
    <message>
        <source>Reason</source>
        <translation>Motivo</translation>
    </message>
    <message>
        <source>File</source>
        <translation>Archivo</translation>
    </message>
    <message>
        <source>Search path: %1</source>
        <translation>Ruta de búsqueda: %1</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::SourceOptionsForm</name>
    <message>
        <source>not set</source>
        <translation>sin valor</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>Examinar...</translation>
    </message>
    <message>
        <source>Choose a folder</source>
        <translation>Elegir una carpeta</translation>
    </message>
    <message>
        <source>Choose a file</source>
        <translation>Elegir un archivo</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::SpectrumPlot</name>
    <message>
        <source>Spectra</source>
        <translation>Espectros</translation>
    </message>
    <message>
        <source>Wavelength (nm)</source>
        <translation>Longitud de onda (nm)</translation>
    </message>
    <message>
        <source>Pin Pixel</source>
        <translation>Fijar píxel</translation>
    </message>
    <message>
        <source>Keep the picked pixel&apos;s spectrum in the plot</source>
        <translation>Mantener el espectro del píxel elegido en el gráfico</translation>
    </message>
    <message>
        <source>Clear Pins</source>
        <translation>Quitar fijados</translation>
    </message>
    <message>
        <source>Library references</source>
        <translation>Referencias de la biblioteca</translation>
    </message>
    <message>
        <source>Class means</source>
        <translation>Medias de clase</translation>
    </message>
    <message>
        <source>Mean spectrum of the pixels classified as each class</source>
        <translation>Espectro medio de los píxeles de cada clase</translation>
    </message>
    <message>
        <source>Export CSV...</source>
        <translation>Exportar CSV...</translation>
    </message>
    <message>
        <source>Pin %1: %2</source>
        <translation>Fijado %1: %2</translation>
    </message>
    <message>
        <source>Band</source>
        <translation>Banda</translation>
    </message>
    <message>
        <source>Cannot write %1: %2</source>
        <translation>No se puede escribir %1: %2</translation>
    </message>
    <message>
        <source>Export plot</source>
        <translation>Exportar gráfico</translation>
    </message>
    <message>
        <source>Export spectra</source>
        <translation>Exportar espectros</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>Archivos CSV (*.csv)</translation>
    </message>
    <message>
        <source>Export Plot...</source>
        <translation>Exportar gráfico...</translation>
    </message>
    <message>
        <source>Save the plot as a PNG image or an SVG drawing</source>
        <translation>Guardar el gráfico como imagen PNG o dibujo SVG</translation>
    </message>
    <message>
        <source>Spectral plot exported by Spectramap</source>
        <translation>Gráfico espectral exportado por Spectramap</translation>
    </message>
    <message>
        <source>PNG images (*.png);;SVG drawings (*.svg)</source>
        <translation>Imágenes PNG (*.png);;Dibujos SVG (*.svg)</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>Falló la exportación</translation>
    </message>
    <message>
        <source>Cannot write %1</source>
        <translation>No se puede escribir %1</translation>
    </message>
    <message>
        <source>Curves in the plot</source>
        <translation>Curvas del gráfico</translation>
    </message>
    <message>
        <source>Reflectance</source>
        <translation>Reflectancia</translation>
    </message>
    <message>
        <source>Reflectance x %1</source>
        <translation>Reflectancia x %1</translation>
    </message>
    <message>
        <source>Radiance (%1)</source>
        <translation>Radiancia (%1)</translation>
    </message>
    <message>
        <source>Digital number (DN)</source>
        <translation>Número digital (ND)</translation>
    </message>
    <message>
        <source>Value (%1)</source>
        <translation>Valor (%1)</translation>
    </message>
    <message>
        <source>Value (no unit)</source>
        <translation>Valor (sin unidad)</translation>
    </message>
    <message>
        <source>Pin %1: %2 (%3)</source>
        <translation>Fijado %1: %2 (%3)</translation>
    </message>
    <message>
        <source>Calibration gain</source>
        <translation>Ganancia de calibración</translation>
    </message>
    <message>
        <source>The calibration&apos;s gain per band (reflectance per DN), on an axis of its own</source>
        <translation>Ganancia de la calibración por banda (reflectancia por DN), en un eje propio</translation>
    </message>
    <message>
        <source>Gain (per DN)</source>
        <translation>Ganancia (por DN)</translation>
    </message>
    <message>
        <source>Raw (%1)</source>
        <translation>Valor bruto (%1)</translation>
    </message>
    <message>
        <source>DN</source>
        <translation>DN</translation>
    </message>
    <message>
        <source>%1 reflectance</source>
        <translation>%1 reflectancia</translation>
    </message>
    <message>
        <source>%1 raw (DN, right axis)</source>
        <translation>%1 valor bruto (DN, eje derecho)</translation>
    </message>
    <message>
        <source>Calibration gain (per DN, far right axis)</source>
        <translation>Ganancia de calibración (por DN, eje del extremo derecho)</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::StoreDialog</name>
    <message>
        <source>Open Team Map</source>
        <translation>Abrir mapa de equipo</translation>
    </message>
    <message>
        <source>Publish Flight</source>
        <translation>Publicar vuelo</translation>
    </message>
    <message>
        <source>team.gpkg or PG:service=team</source>
        <translation>team.gpkg o PG:service=team</translation>
    </message>
    <message>
        <source>&amp;Browse...</source>
        <translation>Exa&amp;minar...</translation>
    </message>
    <message>
        <source>&amp;Store:</source>
        <translation>A&amp;lmacén:</translation>
    </message>
    <message>
        <source>A GeoPackage file, or a PostGIS database as PG:service=NAME or PG:dbname=... host=...; put the password in the service or password file, not here.</source>
        <translation>Un archivo GeoPackage o una base de datos PostGIS como PG:service=NAME o PG:dbname=... host=...; ponga la contraseña en el archivo de servicio o de contraseñas, no aquí.</translation>
    </message>
    <message>
        <source>GeoPackage (*.gpkg)</source>
        <translation>GeoPackage (*.gpkg)</translation>
    </message>
    <message>
        <source>Team map store</source>
        <translation>Almacén del mapa de equipo</translation>
    </message>
    <message>
        <source>Flight &amp;id:</source>
        <translation>&amp;ID del vuelo:</translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation>&amp;Nombre:</translation>
    </message>
    <message>
        <source>&amp;Open</source>
        <translation>&amp;Abrir</translation>
    </message>
    <message>
        <source>&amp;Publish</source>
        <translation>&amp;Publicar</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::SweepPlot</name>
    <message>
        <source>Overall accuracy</source>
        <translation>Exactitud global</translation>
    </message>
    <message>
        <source>Kappa</source>
        <translation>Kappa</translation>
    </message>
    <message>
        <source>Unknown fraction</source>
        <translation>Fracción desconocida</translation>
    </message>
    <message>
        <source>Chosen threshold</source>
        <translation>Umbral elegido</translation>
    </message>
    <message>
        <source>Threshold</source>
        <translation>Umbral</translation>
    </message>
    <message>
        <source>Fraction (0 to 1)</source>
        <translation>Fracción (0 a 1)</translation>
    </message>
    <message>
        <source>Click to choose a threshold</source>
        <translation>Haga clic para elegir un umbral</translation>
    </message>
    <message>
        <source>Threshold (%1)</source>
        <translation>Umbral (%1)</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::TeamMapPanel</name>
    <message>
        <source>No team map open (Map &gt; Open Team Map...)</source>
        <translation>Ningún mapa de equipo abierto (Mapa &gt; Abrir mapa de equipo...)</translation>
    </message>
    <message>
        <source>Show</source>
        <translation>Mostrar</translation>
    </message>
    <message>
        <source>Flight</source>
        <translation>Vuelo</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Nombre</translation>
    </message>
    <message>
        <source>Time (UTC)</source>
        <translation>Hora (UTC)</translation>
    </message>
    <message>
        <source>Frames</source>
        <translation>Fotogramas</translation>
    </message>
    <message>
        <source>Classifier</source>
        <translation>Clasificador</translation>
    </message>
    <message>
        <source>Area per class (m²)</source>
        <translation>Área por clase (m²)</translation>
    </message>
    <message>
        <source>Foot&amp;prints</source>
        <translation>H&amp;uellas</translation>
    </message>
    <message>
        <source>Late&amp;st (the newest flight at each point)</source>
        <translation>Más &amp;reciente (el vuelo más nuevo en cada punto)</translation>
    </message>
    <message>
        <source>&amp;Changes (class transitions between flights)</source>
        <translation>&amp;Cambios (transiciones de clase entre vuelos)</translation>
    </message>
    <message>
        <source>Flights</source>
        <translation>Vuelos</translation>
    </message>
    <message>
        <source>Change</source>
        <translation>Cambio</translation>
    </message>
    <message>
        <source>Area (m²)</source>
        <translation>Área (m²)</translation>
    </message>
    <message>
        <source>Open a team map (Map &gt; Open Team Map...) and check its flights</source>
        <translation>Abra un mapa de equipo (Mapa &gt; Abrir mapa de equipo...) y marque sus vuelos</translation>
    </message>
    <message numerus="yes">
        <source>%1: %n flight(s)</source>
        <translation>
            <numerusform>%1: %n vuelo</numerusform>
            <numerusform>%1: %n vuelos</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 – %2</source>
        <translation>%1 – %2</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>Change %1 (flights %2): %3 m²</source>
        <translation>Cambio %1 (vuelos %2): %3 m²</translation>
    </message>
    <message>
        <source>%1, flight %2: %3 m²</source>
        <translation>%1, vuelo %2: %3 m²</translation>
    </message>
    <message>
        <source>%1 → %2</source>
        <translation>%1 → %2</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::TeamMapView</name>
    <message>
        <source>Reading the team map %1...</source>
        <translation>Leyendo el mapa de equipo %1...</translation>
    </message>
    <message numerus="yes">
        <source>Team map %1: %n flight(s)</source>
        <translation>
            <numerusform>Mapa de equipo %1: %n vuelo</numerusform>
            <numerusform>Mapa de equipo %1: %n vuelos</numerusform>
        </translation>
    </message>
    <message>
        <source>Cannot open the team map</source>
        <translation>No se puede abrir el mapa de equipo</translation>
    </message>
    <message>
        <source>Publishing flight %1 to %2...</source>
        <translation>Publicando el vuelo %1 en %2...</translation>
    </message>
    <message numerus="yes">
        <source>Published flight %1 (%n feature(s), %2 frames) to %3</source>
        <translation>
            <numerusform>Vuelo %1 (%n entidad, %2 fotogramas) publicado en %3</numerusform>
            <numerusform>Vuelo %1 (%n entidades, %2 fotogramas) publicado en %3</numerusform>
        </translation>
    </message>
    <message>
        <source>Cannot publish the flight</source>
        <translation>No se puede publicar el vuelo</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::Workspace</name>
    <message>
        <source>%1: frame %2: %3</source>
        <translation>%1: fotograma %2: %3</translation>
    </message>
</context>
</TS>
