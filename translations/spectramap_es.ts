<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es_ES">
<context>
    <name>spectramap::gui</name>
    <message>
        <source>No cube is shown.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a truth raster.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot read the truth raster %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The truth raster is %1 x %2 pixels but the cube is %3 x %4: they must be the same size.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The library has no classes.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The library&apos;s classes do not match the truth&apos;s: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>spectramap::gui::AccuracyDialog</name>
    <message>
        <source>Accuracy Assessment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Label raster of the cube&apos;s size (0 = unlabelled)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Browse...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Truth raster</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Label rasters (*.tif *.tiff *.hdr *.img);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Current library (%n class(es))</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Class means from the truth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>from</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>to</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, threshold %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Truth raster:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;References:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Classifier:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Threshold sweep:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Evaluation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Evaluate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Confusion matrix (pixels)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Overall accuracy</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Kappa</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mean IoU</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unknown</source>
        <translation type="unfinished">Desconocido</translation>
    </message>
    <message>
        <source>Class</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Producer&apos;s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>User&apos;s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>F1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>IoU</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Truth pixels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>E&amp;xport CSV...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export accuracy figures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Figures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Use This Threshold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set the classification panel&apos;s threshold to the one chosen on the plot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Threshold sweep (click to choose a threshold)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sweep needs FROM &lt;= TO and a positive STEP.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sweep would have %1 thresholds; choose a larger step (at most %2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Classifying and evaluating...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Canceled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Evaluated %n labelled pixel(s).</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>No reference for the truth class(es) %1: their pixels count as errors.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>At threshold %1 (the classification panel&apos;s: %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Accuracy assessment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nothing to export yet: evaluate first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot write %1: %2</source>
        <translation type="unfinished">No se puede escribir %1: %2</translation>
    </message>
    <message>
        <source>Wrote %1</source>
        <translation type="unfinished"></translation>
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
</context>
<context>
    <name>spectramap::gui::ClassThresholdTable</name>
    <message>
        <source>Class</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Own threshold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Check a class to give it its own threshold instead of the global one</source>
        <translation type="unfinished"></translation>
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
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>off</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Regions smaller than this on the ground are absorbed by their neighbour (the paper&apos;s size filter, Eq. 1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Thickness (paper)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Douglas-Peucker</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exact pixel boundaries</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> px</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The largest distance of a dropped vertex from the simplified boundary</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Polygons before approximation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Polygons after approximation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> m AGL</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Minimum area</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Approximation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Thickness</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Camera height</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Field of view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Per-class thresholds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Polygons</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>From the flight&apos;s telemetry</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Camera height above ground, for the area filter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Camera field of view, for the area filter</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>spectramap::gui::ConfusionHeatMap</name>
    <message>
        <source>unknown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Truth: %1
Predicted: %2
Pixels: %3
%4 % of the truth row</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Evaluate to see the confusion matrix</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Predicted class</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Truth class</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Share of truth row</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>spectramap::gui::ExportDialog</name>
    <message>
        <source>Export Map</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ground size of one mosaic cell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GeoPackage and Shapefile are in the map&apos;s UTM zone; GeoJSON and KML in WGS 84 longitude/latitude. Files are written to a temporary name and renamed, so an existing file is only replaced by a complete one.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Format:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Path:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mosaic &amp;cell:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (*%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export map</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>spectramap::gui::LibraryDocument</name>
    <message>
        <source>Recovered changes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rename &quot;%1&quot; to &quot;%2&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recolour &quot;%1&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change the label path of &quot;%1&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete &quot;%1&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Import %n class(es) from %1</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
</context>
<context>
    <name>spectramap::gui::LibraryPanel</name>
    <message>
        <source>Colour</source>
        <translation type="unfinished">Color</translation>
    </message>
    <message>
        <source>Change the class colour</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Label</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change the instanceLabel path (e.g. landscape/water)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete the class (undo with Edit &gt; Undo)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add classes from a library file (JSON, ENVI .sli, USGS, ECOSTRESS, CSV)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write the library as JSON or ENVI .sli</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(no label path)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1
id %2, %3 spectrum(s)
%4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Colour of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Label path</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>instanceLabel path of %1 (e.g. landscape/vegetation/grass):</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>spectramap::gui::LiveDialog</name>
    <message>
        <source>Live Mapping</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording (flight, cube folder + telemetry, session file)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Live camera</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated camera (from a recording)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>At the recorded times</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>At a fixed rate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>As fast as possible</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loop the recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frames waiting for the pipeline; when it falls behind the oldest are dropped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Source:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Open:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Path:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Pace:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Rate:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Queue:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Go Live</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording folder</source>
        <translation type="unfinished"></translation>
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
        <source>Classifying...</source>
        <translation>Clasificando...</translation>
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
        <translation type="unfinished"></translation>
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
        <translation>Guardar biblioteca &amp;como...</translation>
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
        <translation type="unfinished"></translation>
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
        <source>%1: %2 x %3 px, %4 bands</source>
        <translation>%1: %2 x %3 px, %4 bandas</translation>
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
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open flight</source>
        <translation>No se puede abrir el vuelo</translation>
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
        <source>Save library</source>
        <translation>Guardar biblioteca</translation>
    </message>
    <message>
        <source>Unsaved library</source>
        <translation>Biblioteca sin guardar</translation>
    </message>
    <message>
        <source>The spectral library has unsaved changes. Save them?</source>
        <translation>La biblioteca espectral tiene cambios sin guardar. ¿Guardarlos?</translation>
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
        <source>Open or build a library to classify</source>
        <translation>Abra o cree una biblioteca para clasificar</translation>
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
        <source>Pixel x=%1 y=%2</source>
        <translation>Píxel x=%1 y=%2</translation>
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
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Map</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Processing frame %1 (%2 of %3)...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Processed %1 of %2 frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Live: %1 received, %2 processed, %3 dropped; last latency %4 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Import Classes...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import library</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Spectral libraries (*.json *.sli *.hdr *.txt *.csv);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Export Library...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export library</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Spectramap library (*.json);;ENVI spectral library (*.sli)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Map</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Process Flight</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Classify, vectorize, georeference and stitch every frame of the flight</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Export Map...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Go &amp;Live...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Map frames as a camera (or a replayed recording) delivers them</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Stop Live</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zoom Map to &amp;Fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Accuracy Assessment...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Accuracy assessment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a cube (with a classifier plugin loaded) first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot edit the library</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Attribute</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Value</source>
        <translation type="unfinished">Valor</translation>
    </message>
    <message>
        <source>Map Feature</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Imported %n class(es) from %1</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Cannot import library</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Library exported to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot export library</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Processing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A flight is being processed. Stop it and quit?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No area filter: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>; %1 regions (%2 absorbed), %3 vertices</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> -&gt; %1 after approximation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add class &quot;%1&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Process flight</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a flight first (File &gt; Open Flight)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The library has no classes: pick pixels or open a library first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Processing the flight...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Process Flight</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Processing %n frame(s)...</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Mapping needs one of the built-in measures (SAM, SID, SCM, Euclidean)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Live mapping</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Live: waiting for frames from %1...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Live mapping failed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Live run ended: %1 received, %2 processed, %3 dropped; latency median %4 ms, p95 %5 ms; %6 Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Processing failed</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Canceled after %n frame(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Processed %n frame(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>: %1 features, %2 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Some frames failed</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n frame(s) could not be processed:
</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Export map</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Process a flight first: there is no map to export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Map exported to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot export the map</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Feature id</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Class</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Class id</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>instanceLabel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Area</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 m²</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mean score</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>n/a</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Colour</source>
        <translation type="unfinished">Color</translation>
    </message>
    <message>
        <source>%1° %2, %3° %4  (E %5 m, N %6 m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>N</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>S</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>E</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>W</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot recover the library</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot recover the map</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recovered the session saved %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recover session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Spectramap did not close properly. Recover the session saved %1?

%2%3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>
with its processed map</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>spectramap::gui::MapCanvas</name>
    <message>
        <source>Process a flight to build the map (Map &gt; Process Flight)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>frame %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 km</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>N</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Classes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1  (%2 m²)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>WGS 84 / UTM zone %1%2 (EPSG:%3)</source>
        <translation type="unfinished"></translation>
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
        <source>Value</source>
        <translation>Valor</translation>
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
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the plot as a PNG image or an SVG drawing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Spectral plot exported by Spectramap</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PNG images (*.png);;SVG drawings (*.svg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot write %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>spectramap::gui::SweepPlot</name>
    <message>
        <source>Overall accuracy</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Kappa</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unknown fraction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Chosen threshold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Threshold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fraction (0 to 1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click to choose a threshold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Threshold (%1)</source>
        <translation type="unfinished">Umbral (%1)</translation>
    </message>
</context>
</TS>
