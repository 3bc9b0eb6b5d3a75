<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>spectramap::gui</name>
    <message>
        <source>No cube is shown.</source>
        <translation>Es wird kein Würfel angezeigt.</translation>
    </message>
    <message>
        <source>Choose a truth raster.</source>
        <translation>Wählen Sie ein Referenzraster.</translation>
    </message>
    <message>
        <source>Cannot read the truth raster %1: %2</source>
        <translation>Das Referenzraster %1 kann nicht gelesen werden: %2</translation>
    </message>
    <message>
        <source>The truth raster is %1 x %2 pixels but the cube is %3 x %4: they must be the same size.</source>
        <translation>Das Referenzraster hat %1 x %2 Pixel, der Würfel aber %3 x %4: Beide müssen gleich groß sein.</translation>
    </message>
    <message>
        <source>The library has no classes.</source>
        <translation>Die Bibliothek enthält keine Klassen.</translation>
    </message>
    <message>
        <source>The library&apos;s classes do not match the truth&apos;s: %1</source>
        <translation>Die Klassen der Bibliothek stimmen nicht mit denen des Referenzrasters überein: %1</translation>
    </message>
    <message>
        <source>%1 is a map-level truth: a georeferenced raster of %2 x %3 cells of %4 m, not a label image of this %5 x %6 pixel frame. Compare it with the stitched map in the Map tab.</source>
        <translation>%1 ist eine Referenz auf Kartenebene: ein georeferenziertes Raster aus %2 x %3 Zellen zu %4 m, kein Klassenraster dieses Bilds mit %5 x %6 Pixeln. Vergleichen Sie sie in der Registerkarte „Karte“ mit der zusammengefügten Karte.</translation>
    </message>
    <message>
        <source>%1 has no class names, so its values cannot be matched to the library&apos;s classes by name: choose the library class of each truth value in the class mapping table, then evaluate.</source>
        <translation>%1 hat keine Klassennamen, daher lassen sich seine Werte den Klassen der Bibliothek nicht über den Namen zuordnen: Wählen Sie in der Klassenzuordnungstabelle für jeden Referenzwert die Bibliotheksklasse und werten Sie dann aus.</translation>
    </message>
    <message>
        <source>&amp;Browse...</source>
        <translation>&amp;Durchsuchen...</translation>
    </message>
    <message>
        <source>Label rasters (*.tif *.tiff *.hdr *.img);;All files (*)</source>
        <translation>Klassenraster (*.tif *.tiff *.hdr *.img);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation>Abbre&amp;chen</translation>
    </message>
    <message>
        <source>E&amp;xport CSV...</source>
        <translation>CSV e&amp;xportieren...</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>Nothing to export yet: evaluate first.</source>
        <translation>Noch nichts zu exportieren: Werten Sie zuerst aus.</translation>
    </message>
    <message>
        <source>Cannot write the figures: %1</source>
        <translation>Die Kennzahlen können nicht geschrieben werden: %1</translation>
    </message>
    <message>
        <source>There is no map: process a flight first (Map &gt; Process Flight).</source>
        <translation>Es gibt keine Karte: Verarbeiten Sie zuerst einen Flug (Karte &gt; Flug verarbeiten).</translation>
    </message>
    <message>
        <source>Choose a georeferenced truth raster.</source>
        <translation>Wählen Sie ein georeferenziertes Referenzraster.</translation>
    </message>
    <message>
        <source>Cannot compare the map with %1: %2</source>
        <translation>Die Karte kann nicht mit %1 verglichen werden: %2</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::AccuracyDialog</name>
    <message>
        <source>Accuracy Assessment</source>
        <translation>Genauigkeitsbewertung</translation>
    </message>
    <message>
        <source>Label raster of the cube&apos;s size (0 = unlabelled)</source>
        <translation>Klassenraster in der Größe des Würfels (0 = ohne Klasse)</translation>
    </message>
    <message>
        <source>Truth raster</source>
        <translation>Referenzraster</translation>
    </message>
    <message numerus="yes">
        <source>Current library (%n class(es))</source>
        <translation>
            <numerusform>Aktuelle Bibliothek (%n Klasse)</numerusform>
            <numerusform>Aktuelle Bibliothek (%n Klassen)</numerusform>
        </translation>
    </message>
    <message>
        <source>Class means from the truth</source>
        <translation>Klassenmittel aus dem Referenzraster</translation>
    </message>
    <message>
        <source>from</source>
        <translation>von</translation>
    </message>
    <message>
        <source>to</source>
        <translation>bis</translation>
    </message>
    <message>
        <source>step</source>
        <translation>Schritt</translation>
    </message>
    <message>
        <source>%1, threshold %2</source>
        <translation>%1, Schwellenwert %2</translation>
    </message>
    <message>
        <source>&amp;Truth raster:</source>
        <translation>&amp;Referenzraster:</translation>
    </message>
    <message>
        <source>&amp;References:</source>
        <translation>Re&amp;ferenzen:</translation>
    </message>
    <message>
        <source>Classifier:</source>
        <translation>Klassifikator:</translation>
    </message>
    <message>
        <source>Threshold sweep:</source>
        <translation>Schwellenwertdurchlauf:</translation>
    </message>
    <message>
        <source>Evaluation</source>
        <translation>Auswertung</translation>
    </message>
    <message>
        <source>&amp;Evaluate</source>
        <translation>&amp;Auswerten</translation>
    </message>
    <message>
        <source>Confusion matrix (pixels)</source>
        <translation>Konfusionsmatrix (Pixel)</translation>
    </message>
    <message>
        <source>Overall accuracy</source>
        <translation>Gesamtgenauigkeit</translation>
    </message>
    <message>
        <source>Kappa</source>
        <translation>Kappa</translation>
    </message>
    <message>
        <source>Mean IoU</source>
        <translation>Mittlere IoU</translation>
    </message>
    <message>
        <source>Unknown</source>
        <translation>Unbekannt</translation>
    </message>
    <message>
        <source>Class</source>
        <translation>Klasse</translation>
    </message>
    <message>
        <source>Producer&apos;s</source>
        <translation>Herstellergenauigkeit</translation>
    </message>
    <message>
        <source>User&apos;s</source>
        <translation>Nutzergenauigkeit</translation>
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
        <translation>Referenzpixel</translation>
    </message>
    <message>
        <source>Export accuracy figures</source>
        <translation>Genauigkeitswerte exportieren</translation>
    </message>
    <message>
        <source>Figures</source>
        <translation>Kennzahlen</translation>
    </message>
    <message>
        <source>&amp;Use This Threshold</source>
        <translation>Diesen Schwellenwert &amp;übernehmen</translation>
    </message>
    <message>
        <source>Set the classification panel&apos;s threshold to the one chosen on the plot</source>
        <translation>Den Schwellenwert des Klassifikationsbereichs auf den im Diagramm gewählten setzen</translation>
    </message>
    <message>
        <source>Threshold sweep (click to choose a threshold)</source>
        <translation>Schwellenwertdurchlauf (klicken, um einen Schwellenwert zu wählen)</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>The sweep needs FROM &lt;= TO and a positive STEP.</source>
        <translation>Der Durchlauf erfordert VON &lt;= BIS und einen positiven SCHRITT.</translation>
    </message>
    <message>
        <source>The sweep would have %1 thresholds; choose a larger step (at most %2).</source>
        <translation>Der Durchlauf hätte %1 Schwellenwerte; wählen Sie einen größeren Schritt (höchstens %2).</translation>
    </message>
    <message>
        <source>Classifying and evaluating...</source>
        <translation>Klassifiziere und werte aus...</translation>
    </message>
    <message>
        <source>Canceled.</source>
        <translation>Abgebrochen.</translation>
    </message>
    <message numerus="yes">
        <source>Evaluated %n labelled pixel(s).</source>
        <translation>
            <numerusform>%n Referenzpixel ausgewertet.</numerusform>
            <numerusform>%n Referenzpixel ausgewertet.</numerusform>
        </translation>
    </message>
    <message>
        <source>No reference for the truth class(es) %1: their pixels count as errors.</source>
        <translation>Keine Referenz für die Klasse(n) %1 des Referenzrasters: Deren Pixel zählen als Fehler.</translation>
    </message>
    <message>
        <source>At threshold %1 (the classification panel&apos;s: %2)</source>
        <translation>Bei Schwellenwert %1 (Klassifikationsbereich: %2)</translation>
    </message>
    <message>
        <source>Accuracy assessment</source>
        <translation>Genauigkeitsbewertung</translation>
    </message>
    <message>
        <source>Wrote %1</source>
        <translation>%1 geschrieben</translation>
    </message>
    <message>
        <source>Truth value</source>
        <translation>Referenzwert</translation>
    </message>
    <message>
        <source>Library class</source>
        <translation>Bibliotheksklasse</translation>
    </message>
    <message>
        <source>The truth raster has no class names, and its values need not be the library&apos;s class ids: choose the library class of each truth value (or &quot;none&quot;: its pixels count as errors).</source>
        <translation>Das Referenzraster hat keine Klassennamen, und seine Werte müssen nicht den Klassen-IDs der Bibliothek entsprechen: Wählen Sie für jeden Referenzwert die Bibliotheksklasse (oder „keine“: Seine Pixel zählen als Fehler).</translation>
    </message>
    <message>
        <source>Class mapping</source>
        <translation>Klassenzuordnung</translation>
    </message>
    <message>
        <source>&amp;Frame</source>
        <translation>&amp;Bild</translation>
    </message>
    <message>
        <source>&amp;Map</source>
        <translation>&amp;Karte</translation>
    </message>
    <message>
        <source>Choose the library class of every truth value in the class mapping table.</source>
        <translation>Wählen Sie in der Klassenzuordnungstabelle für jeden Referenzwert die Bibliotheksklasse.</translation>
    </message>
    <message>
        <source>Classes matched by name (library class = truth class of that name).</source>
        <translation>Klassen über den Namen zugeordnet (Bibliotheksklasse = Referenzklasse gleichen Namens).</translation>
    </message>
    <message>
        <source>Classes matched by hand (the class mapping table).</source>
        <translation>Klassen von Hand zugeordnet (Klassenzuordnungstabelle).</translation>
    </message>
    <message>
        <source>References made from the truth&apos;s own classes.</source>
        <translation>Referenzen aus den eigenen Klassen des Referenzrasters gebildet.</translation>
    </message>
    <message>
        <source>Classes matched by id: neither side has class names.</source>
        <translation>Klassen über die ID zugeordnet: Keine der beiden Seiten hat Klassennamen.</translation>
    </message>
    <message>
        <source>(choose)</source>
        <translation>(auswählen)</translation>
    </message>
    <message>
        <source>none (its pixels count as errors)</source>
        <translation>keine (seine Pixel zählen als Fehler)</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::AddClassDialog</name>
    <message>
        <source>Add Class from Pixel</source>
        <translation>Klasse aus Pixel hinzufügen</translation>
    </message>
    <message>
        <source>landscape/water</source>
        <translation>landschaft/wasser</translation>
    </message>
    <message>
        <source>Class colour</source>
        <translation>Klassenfarbe</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Colour</source>
        <translation>Farbe</translation>
    </message>
    <message>
        <source>Instance label</source>
        <translation>Instanzbezeichnung</translation>
    </message>
    <message>
        <source>the pixel itself</source>
        <translation>nur das Pixel</translation>
    </message>
    <message>
        <source>mean of %1 x %1 pixels</source>
        <translation>Mittel aus %1 x %1 Pixeln</translation>
    </message>
    <message>
        <source>On calibrated frames the weak bands carry more noise: a 3 x 3 mean keeps most of it out of the class</source>
        <translation>In kalibrierten Bildern rauschen die schwachen Kanäle stärker: ein 3 x 3-Mittel hält das meiste davon aus der Klasse heraus</translation>
    </message>
    <message>
        <source>Spectrum</source>
        <translation>Spektrum</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::BandSelectionForm</name>
    <message>
        <source>bad in the header&apos;s band list (bbl)</source>
        <translation>im Kopf als schlecht markiert (bbl)</translation>
    </message>
    <message>
        <source>no data in any pixel</source>
        <translation>in keinem Pixel Daten</translation>
    </message>
    <message>
        <source>left out by the selection</source>
        <translation>durch die Auswahl ausgelassen</translation>
    </message>
    <message>
        <source>none; e.g. 1340-1460, 1790-1960</source>
        <translation>keine; z. B. 1340-1460, 1790-1960</translation>
    </message>
    <message>
        <source>all; e.g. 1-120, 135-218 (from 1)</source>
        <translation>alle; z. B. 1-120, 135-218 (ab 1)</translation>
    </message>
    <message>
        <source>No cube shown</source>
        <translation>Kein Würfel angezeigt</translation>
    </message>
    <message>
        <source>Band</source>
        <translation>Kanal</translation>
    </message>
    <message>
        <source>Wavelength (nm)</source>
        <translation>Wellenlänge (nm)</translation>
    </message>
    <message>
        <source>Why</source>
        <translation>Grund</translation>
    </message>
    <message>
        <source>Leave out (nm)</source>
        <translation>Auslassen (nm)</translation>
    </message>
    <message>
        <source>Use bands</source>
        <translation>Kanäle verwenden</translation>
    </message>
    <message>
        <source>Not used: %1</source>
        <translation>Nicht verwendet: %1</translation>
    </message>
    <message>
        <source>Cannot classify: %1</source>
        <translation>Klassifizieren nicht möglich: %1</translation>
    </message>
    <message>
        <source>All %1 bands compared</source>
        <translation>Alle %1 Kanäle verglichen</translation>
    </message>
    <message>
        <source>%1 of %2 bands compared, %3 left out:</source>
        <translation>%1 von %2 Kanälen verglichen, %3 ausgelassen:</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::CalibrationDialog</name>
    <message>
        <source>Calibration - %1</source>
        <translation>Kalibrierung - %1</translation>
    </message>
    <message>
        <source>Cubes (*.hdr *.img *.tif *.tiff *.mat);;All files (*)</source>
        <translation>Würfel (*.hdr *.img *.tif *.tiff *.mat);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Spectra (*.csv *.txt *.json *.sli *.hdr);;All files (*)</source>
        <translation>Spektren (*.csv *.txt *.json *.sli *.hdr);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Dark reference</source>
        <translation>Dunkelreferenz</translation>
    </message>
    <message>
        <source>None: no dark subtraction</source>
        <translation>Keine: kein Abzug der Dunkelreferenz</translation>
    </message>
    <message>
        <source>A dark cube (lens cap, or the camera&apos;s dark session): its mean per band is subtracted</source>
        <translation>Ein Dunkelwürfel (Objektivdeckel oder die Dunkelsitzung der Kamera): Sein Mittelwert je Kanal wird abgezogen</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>Durchsuchen...</translation>
    </message>
    <message>
        <source>&amp;Dark cube:</source>
        <translation>&amp;Dunkelwürfel:</translation>
    </message>
    <message>
        <source>White reference cube</source>
        <translation>Weißreferenzwürfel</translation>
    </message>
    <message>
        <source>None: panels in the frames only</source>
        <translation>Keiner: nur Referenztafeln in den Bildern</translation>
    </message>
    <message>
        <source>A cube recorded on a white panel before the flight (the Cubert workflow)</source>
        <translation>Ein vor dem Flug über einer weißen Referenztafel aufgenommener Würfel (der Cubert-Arbeitsablauf)</translation>
    </message>
    <message>
        <source>&amp;White cube:</source>
        <translation>&amp;Weißwürfel:</translation>
    </message>
    <message>
        <source> ms</source>
        <translation> ms</translation>
    </message>
    <message>
        <source>not known</source>
        <translation>unbekannt</translation>
    </message>
    <message>
        <source>The white cube&apos;s integration time: frames with other exposures are scaled by it</source>
        <translation>Belichtungszeit des Weißwürfels: Bilder mit anderer Belichtungszeit werden danach skaliert</translation>
    </message>
    <message>
        <source>&amp;Exposure:</source>
        <translation>&amp;Belichtungszeit:</translation>
    </message>
    <message>
        <source>Co&amp;nstant</source>
        <translation>&amp;Konstant</translation>
    </message>
    <message>
        <source>&amp;Spectrum file</source>
        <translation>&amp;Spektrumdatei</translation>
    </message>
    <message>
        <source>Panel reflectance:</source>
        <translation>Reflexionsgrad der Referenztafel:</translation>
    </message>
    <message>
        <source>Reference panels in the frames</source>
        <translation>Referenztafeln in den Bildern</translation>
    </message>
    <message>
        <source>Draw on &amp;Frame</source>
        <translation>Im Bild &amp;zeichnen</translation>
    </message>
    <message>
        <source>Drag a rectangle over a panel on the shown frame: it becomes a row</source>
        <translation>Ziehen Sie ein Rechteck über eine Referenztafel im angezeigten Bild: Es wird zu einer Zeile</translation>
    </message>
    <message>
        <source>&amp;Add</source>
        <translation>&amp;Hinzufügen</translation>
    </message>
    <message>
        <source>&amp;Remove</source>
        <translation>&amp;Entfernen</translation>
    </message>
    <message>
        <source>&amp;Load...</source>
        <translation>&amp;Laden...</translation>
    </message>
    <message>
        <source>Read the panels from a panels.json file</source>
        <translation>Referenztafeln aus einer panels.json-Datei lesen</translation>
    </message>
    <message>
        <source>Sa&amp;ve...</source>
        <translation>Spei&amp;chern...</translation>
    </message>
    <message>
        <source>Write the panels to a panels.json file</source>
        <translation>Referenztafeln in eine panels.json-Datei schreiben</translation>
    </message>
    <message>
        <source>One panel: a white reference; two or more of different reflectance: the empirical line (least squares per band).</source>
        <translation>Eine Referenztafel: Weißreferenz; zwei oder mehr mit unterschiedlichem Reflexionsgrad: Empirical Line (kleinste Quadrate je Kanal).</translation>
    </message>
    <message>
        <source>Choose the references, then Compute.</source>
        <translation>Wählen Sie die Referenzen und dann Berechnen.</translation>
    </message>
    <message>
        <source>Warnings and errors of the last Compute</source>
        <translation>Warnungen und Fehler der letzten Berechnung</translation>
    </message>
    <message>
        <source>C&amp;ompute</source>
        <translation>Be&amp;rechnen</translation>
    </message>
    <message>
        <source>A&amp;pply</source>
        <translation>&amp;Anwenden</translation>
    </message>
    <message>
        <source>Calibrate the flight with this and save it to the flight file</source>
        <translation>Den Flug damit kalibrieren und die Kalibrierung in der Flugdatei speichern</translation>
    </message>
    <message>
        <source>Dark cube</source>
        <translation>Dunkelwürfel</translation>
    </message>
    <message>
        <source>White-reference cube</source>
        <translation>Weißreferenzwürfel</translation>
    </message>
    <message>
        <source>White panel spectrum</source>
        <translation>Spektrum der weißen Referenztafel</translation>
    </message>
    <message>
        <source>Load panels</source>
        <translation>Referenztafeln laden</translation>
    </message>
    <message>
        <source>Panels (*.json);;All files (*)</source>
        <translation>Referenztafeln (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Save panels</source>
        <translation>Referenztafeln speichern</translation>
    </message>
    <message>
        <source>Panels (*.json)</source>
        <translation>Referenztafeln (*.json)</translation>
    </message>
    <message>
        <source>The session&apos;s calibration inputs do not read: %1</source>
        <translation>Die Kalibrierungseingaben der Sitzung lassen sich nicht lesen: %1</translation>
    </message>
    <message>
        <source>Give the white panel&apos;s spectrum file, or choose a constant reflectance</source>
        <translation>Geben Sie die Spektrumdatei der weißen Referenztafel an oder wählen Sie einen konstanten Reflexionsgrad</translation>
    </message>
    <message>
        <source>The inputs changed: Compute again to apply them.</source>
        <translation>Die Eingaben haben sich geändert: Klicken Sie erneut auf Berechnen, um sie zu übernehmen.</translation>
    </message>
    <message>
        <source>No calibration: see the error below.</source>
        <translation>Keine Kalibrierung: siehe Fehler unten.</translation>
    </message>
    <message>
        <source>Cannot compute the calibration</source>
        <translation>Kalibrierung kann nicht berechnet werden</translation>
    </message>
    <message>
        <source>Computing...</source>
        <translation>Berechne...</translation>
    </message>
    <message numerus="yes">
        <source>&lt;b&gt;Empirical line&lt;/b&gt; over %n panel(s)</source>
        <translation>
            <numerusform>&lt;b&gt;Empirical Line&lt;/b&gt; über %n Referenztafel</numerusform>
            <numerusform>&lt;b&gt;Empirical Line&lt;/b&gt; über %n Referenztafeln</numerusform>
        </translation>
    </message>
    <message>
        <source>&lt;b&gt;White reference&lt;/b&gt;</source>
        <translation>&lt;b&gt;Weißreferenz&lt;/b&gt;</translation>
    </message>
    <message>
        <source>white-reference cube</source>
        <translation>Weißreferenzwürfel</translation>
    </message>
    <message>
        <source>frame %1</source>
        <translation>Bild %1</translation>
    </message>
    <message numerus="yes">
        <source>%1 (%2): %n pixel(s)</source>
        <translation>
            <numerusform>%1 (%2): %n Pixel</numerusform>
            <numerusform>%1 (%2): %n Pixel</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>, %n saturated left out</source>
        <translation>
            <numerusform>, %n gesättigtes ausgelassen</numerusform>
            <numerusform>, %n gesättigte ausgelassen</numerusform>
        </translation>
    </message>
    <message>
        <source>Reference exposure %1 ms: frames are scaled by their own</source>
        <translation>Referenz-Belichtungszeit %1 ms: Bilder werden nach ihrer eigenen skaliert</translation>
    </message>
    <message>
        <source>No exposure scaling</source>
        <translation>Keine Skalierung nach Belichtungszeit</translation>
    </message>
    <message>
        <source>RMS residual: median %1, largest %2 (band %3)</source>
        <translation>RMS-Residuum: Median %1, größtes %2 (Kanal %3)</translation>
    </message>
    <message>
        <source>&lt;b&gt;Applied&lt;/b&gt;: saved to %1</source>
        <translation>&lt;b&gt;Angewendet&lt;/b&gt;: gespeichert unter %1</translation>
    </message>
    <message>
        <source>Cannot load the panels</source>
        <translation>Referenztafeln können nicht geladen werden</translation>
    </message>
    <message>
        <source>Cannot save the panels</source>
        <translation>Referenztafeln können nicht gespeichert werden</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::CalibrationPlot</name>
    <message>
        <source>Compute a calibration to see its gain per band</source>
        <translation>Berechnen Sie eine Kalibrierung, um ihre Verstärkung je Kanal zu sehen</translation>
    </message>
    <message>
        <source>Wavelength (nm)</source>
        <translation>Wellenlänge (nm)</translation>
    </message>
    <message>
        <source>Band</source>
        <translation>Kanal</translation>
    </message>
    <message>
        <source>Gain (reflectance per DN)</source>
        <translation>Verstärkung (Reflexionsgrad je DN)</translation>
    </message>
    <message>
        <source>Gain</source>
        <translation>Verstärkung</translation>
    </message>
    <message>
        <source>Offset, RMS residual (reflectance)</source>
        <translation>Offset, RMS-Residuum (Reflexionsgrad)</translation>
    </message>
    <message>
        <source>Offset</source>
        <translation>Offset</translation>
    </message>
    <message>
        <source>RMS residual</source>
        <translation>RMS-Residuum</translation>
    </message>
    <message>
        <source>Empirical line: gain, offset and residual per band</source>
        <translation>Empirical Line: Verstärkung, Offset und Residuum je Kanal</translation>
    </message>
    <message>
        <source>White reference: gain per band</source>
        <translation>Weißreferenz: Verstärkung je Kanal</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::ClassThresholdTable</name>
    <message>
        <source>Class</source>
        <translation>Klasse</translation>
    </message>
    <message>
        <source>Own threshold</source>
        <translation>Eigener Schwellenwert</translation>
    </message>
    <message>
        <source>Check a class to give it its own threshold instead of the global one</source>
        <translation>Markieren Sie eine Klasse, um ihr statt des globalen einen eigenen Schwellenwert zu geben</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::ClassificationPanel</name>
    <message>
        <source>Show edge image</source>
        <translation>Kantenbild anzeigen</translation>
    </message>
    <message>
        <source>No classification yet</source>
        <translation>Noch keine Klassifikation</translation>
    </message>
    <message>
        <source>Classifier</source>
        <translation>Klassifikator</translation>
    </message>
    <message>
        <source>Overlay opacity</source>
        <translation>Deckkraft der Überlagerung</translation>
    </message>
    <message>
        <source>Legend</source>
        <translation>Legende</translation>
    </message>
    <message>
        <source>No classifier plugins are loaded (see Help &gt; About Plugins)</source>
        <translation>Keine Klassifikator-Plugins geladen (siehe Hilfe &gt; Über Plugins)</translation>
    </message>
    <message>
        <source>Threshold (%1)</source>
        <translation>Schwellenwert (%1)</translation>
    </message>
    <message>
        <source>Unknown</source>
        <translation>Unbekannt</translation>
    </message>
    <message>
        <source> m²</source>
        <translation> m²</translation>
    </message>
    <message>
        <source>off</source>
        <translation>aus</translation>
    </message>
    <message>
        <source>Regions smaller than this on the ground are absorbed by their neighbour (the paper&apos;s size filter, Eq. 1)</source>
        <translation>Regionen, die am Boden kleiner sind, gehen in ihrer Nachbarregion auf (Größenfilter der Publikation, Gl. 1)</translation>
    </message>
    <message>
        <source>Thickness (paper)</source>
        <translation>Dicke (Publikation)</translation>
    </message>
    <message>
        <source>Douglas-Peucker</source>
        <translation>Douglas-Peucker</translation>
    </message>
    <message>
        <source>Exact pixel boundaries</source>
        <translation>Exakte Pixelgrenzen</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>The largest distance of a dropped vertex from the simplified boundary</source>
        <translation>Größter Abstand eines entfernten Stützpunkts von der vereinfachten Grenze</translation>
    </message>
    <message>
        <source>Polygons before approximation</source>
        <translation>Polygone vor der Vereinfachung</translation>
    </message>
    <message>
        <source>Polygons after approximation</source>
        <translation>Polygone nach der Vereinfachung</translation>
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
        <translation>Mindestfläche</translation>
    </message>
    <message>
        <source>Approximation</source>
        <translation>Vereinfachung</translation>
    </message>
    <message>
        <source>Thickness</source>
        <translation>Dicke</translation>
    </message>
    <message>
        <source>Camera height</source>
        <translation>Kamerahöhe</translation>
    </message>
    <message>
        <source>Field of view</source>
        <translation>Sichtfeld</translation>
    </message>
    <message>
        <source>Per-class thresholds</source>
        <translation>Schwellenwerte je Klasse</translation>
    </message>
    <message>
        <source>Polygons</source>
        <translation>Polygone</translation>
    </message>
    <message>
        <source>From the flight&apos;s telemetry</source>
        <translation>Aus der Telemetrie des Flugs</translation>
    </message>
    <message>
        <source>Camera height above ground, for the area filter</source>
        <translation>Kamerahöhe über Grund, für den Mindestflächenfilter</translation>
    </message>
    <message>
        <source>Camera field of view, for the area filter</source>
        <translation>Sichtfeld der Kamera, für den Mindestflächenfilter</translation>
    </message>
    <message>
        <source>Before the size filter, each pixel takes the most frequent class of the window around it</source>
        <translation>Vor dem Mindestflächenfilter erhält jedes Pixel die häufigste Klasse des Fensters um es herum</translation>
    </message>
    <message>
        <source>Majority filter</source>
        <translation>Mehrheitsfilter</translation>
    </message>
    <message>
        <source>Bands</source>
        <translation>Kanäle</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::ConfusionHeatMap</name>
    <message>
        <source>unknown</source>
        <translation>unbekannt</translation>
    </message>
    <message>
        <source>Truth: %1
Predicted: %2
Pixels: %3
%4 % of the truth row</source>
        <translation>Referenz: %1
Vorhergesagt: %2
Pixel: %3
%4 % der Referenzzeile</translation>
    </message>
    <message>
        <source>Evaluate to see the confusion matrix</source>
        <translation>Werten Sie aus, um die Konfusionsmatrix zu sehen</translation>
    </message>
    <message>
        <source>Predicted class</source>
        <translation>Vorhergesagte Klasse</translation>
    </message>
    <message>
        <source>Truth class</source>
        <translation>Referenzklasse</translation>
    </message>
    <message>
        <source>Share of truth row</source>
        <translation>Anteil an der Referenzzeile</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::ExportDialog</name>
    <message>
        <source>Export Map</source>
        <translation>Karte exportieren</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>Durchsuchen...</translation>
    </message>
    <message>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <source>Ground size of one mosaic cell</source>
        <translation>Größe einer Mosaikzelle am Boden</translation>
    </message>
    <message>
        <source>GeoPackage and Shapefile are in the map&apos;s UTM zone; GeoJSON and KML in WGS 84 longitude/latitude. Files are written to a temporary name and renamed, so an existing file is only replaced by a complete one.</source>
        <translation>GeoPackage und Shapefile liegen in der UTM-Zone der Karte, GeoJSON und KML in WGS 84 (Länge/Breite). Dateien werden unter einem temporären Namen geschrieben und dann umbenannt, sodass eine vorhandene Datei nur durch eine vollständige ersetzt wird.</translation>
    </message>
    <message>
        <source>&amp;Format:</source>
        <translation>&amp;Format:</translation>
    </message>
    <message>
        <source>&amp;Path:</source>
        <translation>&amp;Pfad:</translation>
    </message>
    <message>
        <source>Mosaic &amp;cell:</source>
        <translation>Mosaik&amp;zelle:</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Exportieren</translation>
    </message>
    <message>
        <source>Export folder</source>
        <translation>Exportordner</translation>
    </message>
    <message>
        <source>%1 (*%2)</source>
        <translation>%1 (*%2)</translation>
    </message>
    <message>
        <source>Export map</source>
        <translation>Karte exportieren</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::FileOpener</name>
    <message>
        <source>Opening %1...</source>
        <translation>%1 wird geöffnet...</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>Öffnen</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::FrameView</name>
    <message>
        <source>Classifying...</source>
        <translation>Klassifiziere...</translation>
    </message>
    <message>
        <source>Live: frame %1</source>
        <translation>Live: Bild %1</translation>
    </message>
    <message>
        <source>%1 nm</source>
        <translation>%1 nm</translation>
    </message>
    <message>
        <source>no wavelength</source>
        <translation>keine Wellenlänge</translation>
    </message>
    <message>
        <source>Nearest band: %1 (%2)</source>
        <translation>Nächster Kanal: %1 (%2)</translation>
    </message>
    <message>
        <source>%1: %2 x %3 px, %4 bands</source>
        <translation>%1: %2 x %3 px, %4 Kanäle</translation>
    </message>
    <message>
        <source>Open or build a library to classify</source>
        <translation>Öffnen oder erstellen Sie eine Bibliothek zum Klassifizieren</translation>
    </message>
    <message>
        <source>No area filter: %1</source>
        <translation>Kein Mindestflächenfilter: %1</translation>
    </message>
    <message>
        <source>Classification failed: %1</source>
        <translation>Klassifikation fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Mean %1 (%2 px)</source>
        <translation>Mittel %1 (%2 px)</translation>
    </message>
    <message>
        <source>%1: %2 of %3 pixels unknown</source>
        <translation>%1: %2 von %3 Pixeln unbekannt</translation>
    </message>
    <message>
        <source>; %1 regions (%2 absorbed), %3 vertices</source>
        <translation>; %1 Regionen (%2 zusammengeführt), %3 Stützpunkte</translation>
    </message>
    <message>
        <source> -&gt; %1 after approximation</source>
        <translation> -&gt; %1 nach der Vereinfachung</translation>
    </message>
    <message>
        <source>Pixel x=%1 y=%2</source>
        <translation>Pixel x=%1 y=%2</translation>
    </message>
    <message>
        <source>Not calibrated: %1</source>
        <translation>Nicht kalibriert: %1</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::ImportFlightDialog</name>
    <message>
        <source>Time (UTC):</source>
        <translation>Zeit (UTC):</translation>
    </message>
    <message>
        <source>Latitude:</source>
        <translation>Breite:</translation>
    </message>
    <message>
        <source>Longitude:</source>
        <translation>Länge:</translation>
    </message>
    <message>
        <source>Altitude MSL:</source>
        <translation>Höhe MSL:</translation>
    </message>
    <message>
        <source>Heading:</source>
        <translation>Kurs:</translation>
    </message>
    <message>
        <source>Height above take-off:</source>
        <translation>Höhe über Startpunkt:</translation>
    </message>
    <message>
        <source>Gimbal heading:</source>
        <translation>Gimbal-Kurs:</translation>
    </message>
    <message>
        <source>Gimbal pitch:</source>
        <translation>Gimbal-Nickwinkel:</translation>
    </message>
    <message>
        <source>Gimbal roll:</source>
        <translation>Gimbal-Rollwinkel:</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>Durchsuchen...</translation>
    </message>
    <message>
        <source>Import Flight</source>
        <translation>Flug importieren</translation>
    </message>
    <message>
        <source>Preview</source>
        <translation>Vorschau</translation>
    </message>
    <message>
        <source>Log:</source>
        <translation>Protokoll:</translation>
    </message>
    <message>
        <source>Time offset:</source>
        <translation>Zeitversatz:</translation>
    </message>
    <message>
        <source>Track:</source>
        <translation>Flugspur:</translation>
    </message>
    <message>
        <source>Frames:</source>
        <translation>Bilder:</translation>
    </message>
    <message>
        <source>Height above ground:</source>
        <translation>Höhe über Grund:</translation>
    </message>
    <message>
        <source>Frame left out</source>
        <translation>Ausgelassenes Bild</translation>
    </message>
    <message>
        <source>Reason</source>
        <translation>Grund</translation>
    </message>
    <message>
        <source>Preview shows the log&apos;s track and each kept frame&apos;s footprint here, before any processing.</source>
        <translation>Die Vorschau zeigt hier die Flugspur des Protokolls und den Footprint jedes übernommenen Bilds, noch vor jeder Verarbeitung.</translation>
    </message>
    <message>
        <source>&amp;Preview</source>
        <translation>&amp;Vorschau</translation>
    </message>
    <message>
        <source>&amp;Save Flight...</source>
        <translation>Flug spei&amp;chern...</translation>
    </message>
    <message>
        <source>Write the previewed flight file and open it (then Map &gt; Process Flight)</source>
        <translation>Die Flugdatei aus der Vorschau schreiben und öffnen (danach Karte &gt; Flug verarbeiten)</translation>
    </message>
    <message>
        <source>Inputs</source>
        <translation>Eingaben</translation>
    </message>
    <message>
        <source>Flight &amp;log:</source>
        <translation>Flug&amp;protokoll:</translation>
    </message>
    <message>
        <source>The drone&apos;s log: PX4 ULog (.ulg), ArduPilot DataFlash (.bin) or a CSV flight record</source>
        <translation>Das Protokoll der Drohne: PX4 ULog (.ulg), ArduPilot DataFlash (.bin) oder eine CSV-Flugaufzeichnung</translation>
    </message>
    <message>
        <source>Detect: PX4 ULog, ArduPilot DataFlash or DJI flight record CSV</source>
        <translation>Erkennen: PX4 ULog, ArduPilot DataFlash oder DJI-Flugaufzeichnung (CSV)</translation>
    </message>
    <message>
        <source>CSV with the columns below</source>
        <translation>CSV mit den Spalten unten</translation>
    </message>
    <message>
        <source>Log &amp;columns:</source>
        <translation>Protokoll&amp;spalten:</translation>
    </message>
    <message>
        <source>&amp;DEM (optional):</source>
        <translation>&amp;DEM (optional):</translation>
    </message>
    <message>
        <source>none: flat ground at the take-off elevation</source>
        <translation>keines: ebener Boden auf der Höhe des Startpunkts</translation>
    </message>
    <message>
        <source>The terrain (DEM/DSM, any GDAL raster in any CRS): heights above ground from the log&apos;s altitude minus the terrain, and footprints on it</source>
        <translation>Das Gelände (DEM/DSM, ein beliebiges GDAL-Raster in einem beliebigen Koordinatenbezugssystem): Höhen über Grund aus der Höhe im Protokoll minus Gelände, und Footprints darauf</translation>
    </message>
    <message>
        <source>&amp;Estimate from the camera&apos;s GPS within</source>
        <translation>&amp;Aus dem GPS der Kamera schätzen, innerhalb von</translation>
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
        <translation>Vor&amp;gegeben:</translation>
    </message>
    <message>
        <source>Camera clock + offset = GPS time</source>
        <translation>Kamerauhr + Versatz = GPS-Zeit</translation>
    </message>
    <message>
        <source>Clock &amp;offset:</source>
        <translation>&amp;Uhrversatz:</translation>
    </message>
    <message>
        <source>A frame in a longer gap of the log is left out</source>
        <translation>Ein Bild in einer längeren Lücke des Protokolls wird ausgelassen</translation>
    </message>
    <message>
        <source>Longest log &amp;gap:</source>
        <translation>Längste Protokoll&amp;lücke:</translation>
    </message>
    <message>
        <source>yaw </source>
        <translation>Gieren </translation>
    </message>
    <message>
        <source>pitch </source>
        <translation>Nicken </translation>
    </message>
    <message>
        <source>roll </source>
        <translation>Rollen </translation>
    </message>
    <message>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <source>&amp;Boresight:</source>
        <translation>&amp;Boresight-Winkel:</translation>
    </message>
    <message>
        <source>Use the log&apos;s gimbal angles</source>
        <translation>Gimbal-Winkel des Protokolls verwenden</translation>
    </message>
    <message>
        <source>For frames without fov_deg:</source>
        <translation>Für Bilder ohne fov_deg:</translation>
    </message>
    <message>
        <source>Field of &amp;view:</source>
        <translation>Sicht&amp;feld:</translation>
    </message>
    <message>
        <source>Strict: a frame the log does not cover is an error</source>
        <translation>Streng: Ein Bild, das das Protokoll nicht abdeckt, ist ein Fehler</translation>
    </message>
    <message>
        <source>Frames folder</source>
        <translation>Bildordner</translation>
    </message>
    <message>
        <source>Flight log</source>
        <translation>Flugprotokoll</translation>
    </message>
    <message>
        <source>Flight logs (*.ulg *.bin *.csv);;All files (*)</source>
        <translation>Flugprotokolle (*.ulg *.bin *.csv);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>DEM</source>
        <translation>DEM</translation>
    </message>
    <message>
        <source>Rasters (*.tif *.tiff *.img *.vrt *.asc);;All files (*)</source>
        <translation>Raster (*.tif *.tiff *.img *.vrt *.asc);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Choose the drone&apos;s flight log.</source>
        <translation>Wählen Sie das Flugprotokoll der Drohne.</translation>
    </message>
    <message>
        <source>Name the CSV log&apos;s time, latitude and longitude columns (or let the log&apos;s format be detected).</source>
        <translation>Geben Sie die Spalten für Zeit, Breite und Länge des CSV-Protokolls an (oder lassen Sie das Format des Protokolls erkennen).</translation>
    </message>
    <message>
        <source>Cannot import the flight</source>
        <translation>Flug kann nicht importiert werden</translation>
    </message>
    <message>
        <source>Importing...</source>
        <translation>Importiere...</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>%1 s, estimated from %2 of %3 camera GPS fixes (± %4 s, residual RMS %5 m)</source>
        <translation>%1 s, geschätzt aus %2 von %3 GPS-Fixes der Kamera (± %4 s, RMS-Residuum %5 m)</translation>
    </message>
    <message>
        <source>%1 s, given</source>
        <translation>%1 s, vorgegeben</translation>
    </message>
    <message numerus="yes">
        <source>%1 to %2 (%3 s), %4 m long, %n position(s)</source>
        <translation>
            <numerusform>%1 bis %2 (%3 s), %4 m lang, %n Position</numerusform>
            <numerusform>%1 bis %2 (%3 s), %4 m lang, %n Positionen</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n kept</source>
        <translation>
            <numerusform>%n übernommen</numerusform>
            <numerusform>%n übernommen</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n left out</source>
        <translation>
            <numerusform>%n ausgelassen</numerusform>
            <numerusform>%n ausgelassen</numerusform>
        </translation>
    </message>
    <message>
        <source>flat ground at the take-off elevation (no DEM)</source>
        <translation>ebener Boden auf der Höhe des Startpunkts (kein DEM)</translation>
    </message>
    <message>
        <source>the DEM %1: the log&apos;s altitude minus the terrain under the camera</source>
        <translation>das DEM %1: Höhe im Protokoll minus Gelände unter der Kamera</translation>
    </message>
    <message>
        <source>Warning: %1</source>
        <translation>Warnung: %1</translation>
    </message>
    <message>
        <source>Note: %1</source>
        <translation>Hinweis: %1</translation>
    </message>
    <message>
        <source>Footprint not drawn: %1</source>
        <translation>Footprint nicht gezeichnet: %1</translation>
    </message>
    <message>
        <source>No warnings from the log or the track.</source>
        <translation>Keine Warnungen aus dem Protokoll oder der Flugspur.</translation>
    </message>
    <message>
        <source>Preview of the import: Save Flight... writes it and opens it for Map &gt; Process Flight.</source>
        <translation>Vorschau des Imports: Flug speichern... schreibt den Flug und öffnet ihn für Karte &gt; Flug verarbeiten.</translation>
    </message>
    <message>
        <source>Save flight</source>
        <translation>Flug speichern</translation>
    </message>
    <message>
        <source>Flight (*.json)</source>
        <translation>Flug (*.json)</translation>
    </message>
    <message>
        <source>Saving %1...</source>
        <translation>%1 wird gespeichert...</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <source>Cannot save the flight</source>
        <translation>Flug kann nicht gespeichert werden</translation>
    </message>
    <message>
        <source>The inputs changed since the preview: Preview again before saving.</source>
        <translation>Die Eingaben haben sich seit der Vorschau geändert: Klicken Sie vor dem Speichern erneut auf Vorschau.</translation>
    </message>
    <message>
        <source>Choose the frames (a folder or a camera session file) and the flight log, then Preview.</source>
        <translation>Wählen Sie die Bilder (einen Ordner oder eine Sitzungsdatei der Kamera) und das Flugprotokoll, dann Vorschau.</translation>
    </message>
    <message>
        <source>&amp;Frames:</source>
        <translation>Bild&amp;er:</translation>
    </message>
    <message>
        <source>a folder with telemetry.csv, or a session file (%1)</source>
        <translation>ein Ordner mit telemetry.csv oder eine Sitzungsdatei (%1)</translation>
    </message>
    <message>
        <source>A folder of cubes with telemetry.csv (the camera&apos;s time and, if it has one, its GPS), or a camera session file (%1: the camera&apos;s own record, read through its source plugin; the flight&apos;s frames then name the session&apos;s measurements)</source>
        <translation>Ein Ordner mit Cubes und telemetry.csv (die Zeit der Kamera und, falls vorhanden, ihr GPS) oder eine Sitzungsdatei der Kamera (%1: die eigene Aufzeichnung der Kamera, gelesen über ihr Quell-Plugin; die Bilder des Flugs verweisen dann auf die Messungen der Sitzung)</translation>
    </message>
    <message>
        <source>Folder...</source>
        <translation>Ordner...</translation>
    </message>
    <message>
        <source>Choose a frames folder (cubes and telemetry.csv)</source>
        <translation>Einen Bilderordner wählen (Cubes und telemetry.csv)</translation>
    </message>
    <message>
        <source>Session...</source>
        <translation>Sitzung...</translation>
    </message>
    <message>
        <source>Choose a camera session file (%1)</source>
        <translation>Eine Sitzungsdatei der Kamera wählen (%1)</translation>
    </message>
    <message>
        <source>Camera session</source>
        <translation>Kamerasitzung</translation>
    </message>
    <message>
        <source>Camera sessions (*%1);;All files (*)</source>
        <translation>Kamerasitzungen (*%1);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Session settings (%1)</source>
        <translation>Sitzungseinstellungen (%1)</translation>
    </message>
    <message>
        <source>Session settings</source>
        <translation>Sitzungseinstellungen</translation>
    </message>
    <message>
        <source>The source plugin %1 reads the session with these settings; processing the flight uses the same.</source>
        <translation>Das Quell-Plugin %1 liest die Sitzung mit diesen Einstellungen; die Verarbeitung des Flugs verwendet dieselben.</translation>
    </message>
    <message>
        <source>The source plugin %1 that reads camera sessions is not loaded (Help &gt; About Plugins): a session cannot be imported without it.</source>
        <translation>Das Quell-Plugin %1, das Kamerasitzungen liest, ist nicht geladen (Hilfe &gt; Über Plugins): ohne es kann keine Sitzung importiert werden.</translation>
    </message>
    <message>
        <source>Choose the frames: a folder (the cubes and telemetry.csv) or a camera session file (%1).</source>
        <translation>Wählen Sie die Bilder: einen Ordner (die Cubes und telemetry.csv) oder eine Sitzungsdatei der Kamera (%1).</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::LibraryDocument</name>
    <message>
        <source>Recovered changes</source>
        <translation>Wiederhergestellte Änderungen</translation>
    </message>
    <message>
        <source>Rename &quot;%1&quot; to &quot;%2&quot;</source>
        <translation>„%1“ in „%2“ umbenennen</translation>
    </message>
    <message>
        <source>Recolour &quot;%1&quot;</source>
        <translation>Farbe von „%1“ ändern</translation>
    </message>
    <message>
        <source>Change the label path of &quot;%1&quot;</source>
        <translation>Bezeichnungspfad von „%1“ ändern</translation>
    </message>
    <message>
        <source>Delete &quot;%1&quot;</source>
        <translation>„%1“ löschen</translation>
    </message>
    <message numerus="yes">
        <source>Import %n class(es) from %1</source>
        <translation>
            <numerusform>%n Klasse aus %1 importieren</numerusform>
            <numerusform>%n Klassen aus %1 importieren</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>spectramap::gui::LibraryFiles</name>
    <message>
        <source>New, empty library: pick pixels to add classes</source>
        <translation>Neue, leere Bibliothek: Pixel auswählen, um Klassen hinzuzufügen</translation>
    </message>
    <message>
        <source>Open flight</source>
        <translation>Flug öffnen</translation>
    </message>
    <message>
        <source>The flight comes with its library %1. Open it in place of the current library?</source>
        <translation>Der Flug bringt seine Bibliothek %1 mit. Anstelle der aktuellen Bibliothek öffnen?</translation>
    </message>
    <message>
        <source>Cannot open library</source>
        <translation>Bibliothek kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>Library saved to %1</source>
        <translation>Bibliothek gespeichert unter %1</translation>
    </message>
    <message>
        <source>Cannot save library</source>
        <translation>Bibliothek kann nicht gespeichert werden</translation>
    </message>
    <message>
        <source>Import library</source>
        <translation>Bibliothek importieren</translation>
    </message>
    <message>
        <source>Spectral libraries (*.json *.sli *.hdr *.txt *.csv);;All files (*)</source>
        <translation>Spektralbibliotheken (*.json *.sli *.hdr *.txt *.csv);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Export library</source>
        <translation>Bibliothek exportieren</translation>
    </message>
    <message>
        <source>Spectramap library (*.json);;ENVI spectral library (*.sli)</source>
        <translation>Spectramap-Bibliothek (*.json);;ENVI-Spektralbibliothek (*.sli)</translation>
    </message>
    <message>
        <source>Cannot import library</source>
        <translation>Bibliothek kann nicht importiert werden</translation>
    </message>
    <message numerus="yes">
        <source>Imported %n class(es) from %1</source>
        <translation>
            <numerusform>%n Klasse aus %1 importiert</numerusform>
            <numerusform>%n Klassen aus %1 importiert</numerusform>
        </translation>
    </message>
    <message>
        <source>Library exported to %1</source>
        <translation>Bibliothek exportiert nach %1</translation>
    </message>
    <message>
        <source>Cannot export library</source>
        <translation>Bibliothek kann nicht exportiert werden</translation>
    </message>
    <message>
        <source>Save library</source>
        <translation>Bibliothek speichern</translation>
    </message>
    <message>
        <source>Library (*.json)</source>
        <translation>Bibliothek (*.json)</translation>
    </message>
    <message>
        <source>Unsaved library</source>
        <translation>Ungespeicherte Bibliothek</translation>
    </message>
    <message>
        <source>The spectral library has unsaved changes. Save them?</source>
        <translation>Die Spektralbibliothek hat ungespeicherte Änderungen. Speichern?</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::LibraryPanel</name>
    <message>
        <source>Colour</source>
        <translation>Farbe</translation>
    </message>
    <message>
        <source>Change the class colour</source>
        <translation>Klassenfarbe ändern</translation>
    </message>
    <message>
        <source>Label</source>
        <translation>Bezeichnung</translation>
    </message>
    <message>
        <source>Change the instanceLabel path (e.g. landscape/water)</source>
        <translation>instanceLabel-Pfad ändern (z. B. landschaft/wasser)</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Löschen</translation>
    </message>
    <message>
        <source>Delete the class (undo with Edit &gt; Undo)</source>
        <translation>Klasse löschen (rückgängig mit Bearbeiten &gt; Rückgängig)</translation>
    </message>
    <message>
        <source>Import...</source>
        <translation>Importieren...</translation>
    </message>
    <message>
        <source>Add classes from a library file (JSON, ENVI .sli, USGS, ECOSTRESS, CSV)</source>
        <translation>Klassen aus einer Bibliotheksdatei hinzufügen (JSON, ENVI .sli, USGS, ECOSTRESS, CSV)</translation>
    </message>
    <message>
        <source>Export...</source>
        <translation>Exportieren...</translation>
    </message>
    <message>
        <source>Write the library as JSON or ENVI .sli</source>
        <translation>Bibliothek als JSON oder ENVI .sli schreiben</translation>
    </message>
    <message>
        <source>(no label path)</source>
        <translation>(kein Bezeichnungspfad)</translation>
    </message>
    <message>
        <source>%1
id %2, %3 spectrum(s)
%4</source>
        <translation>%1
ID %2, Spektren: %3
%4</translation>
    </message>
    <message>
        <source>Colour of %1</source>
        <translation>Farbe von %1</translation>
    </message>
    <message>
        <source>Label path</source>
        <translation>Bezeichnungspfad</translation>
    </message>
    <message>
        <source>instanceLabel path of %1 (e.g. landscape/vegetation/grass):</source>
        <translation>instanceLabel-Pfad von %1 (z. B. landschaft/vegetation/gras):</translation>
    </message>
    <message>
        <source>Delete Class</source>
        <translation>Klasse löschen</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::LiveDialog</name>
    <message>
        <source>Live Mapping</source>
        <translation>Live-Kartierung</translation>
    </message>
    <message>
        <source>Recording (flight, cube folder + telemetry, session file)</source>
        <translation>Aufzeichnung (Flug, Würfelordner + Telemetrie, Sitzungsdatei)</translation>
    </message>
    <message>
        <source>Live camera</source>
        <translation>Live-Kamera</translation>
    </message>
    <message>
        <source>Simulated camera (from a recording)</source>
        <translation>Simulierte Kamera (aus einer Aufzeichnung)</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>Durchsuchen...</translation>
    </message>
    <message>
        <source>At the recorded times</source>
        <translation>Zu den aufgezeichneten Zeitpunkten</translation>
    </message>
    <message>
        <source>At a fixed rate</source>
        <translation>Mit fester Rate</translation>
    </message>
    <message>
        <source>As fast as possible</source>
        <translation>So schnell wie möglich</translation>
    </message>
    <message>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <source>Loop the recording</source>
        <translation>Aufzeichnung in Schleife abspielen</translation>
    </message>
    <message>
        <source>Frames waiting for the pipeline; when it falls behind the oldest are dropped</source>
        <translation>Bilder, die auf die Verarbeitung warten; kommt sie nicht nach, werden die ältesten verworfen</translation>
    </message>
    <message>
        <source>&amp;Source:</source>
        <translation>&amp;Quelle:</translation>
    </message>
    <message>
        <source>&amp;Open:</source>
        <translation>Ö&amp;ffnen:</translation>
    </message>
    <message>
        <source>&amp;Path:</source>
        <translation>&amp;Pfad:</translation>
    </message>
    <message>
        <source>Pa&amp;ce:</source>
        <translation>&amp;Tempo:</translation>
    </message>
    <message>
        <source>&amp;Rate:</source>
        <translation>&amp;Rate:</translation>
    </message>
    <message>
        <source>&amp;Queue:</source>
        <translation>&amp;Warteschlange:</translation>
    </message>
    <message>
        <source>Go Live</source>
        <translation>Live starten</translation>
    </message>
    <message>
        <source>Recording folder</source>
        <translation>Aufzeichnungsordner</translation>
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
        <translation>Öffnen Sie einen Würfel oder einen Flug</translation>
    </message>
    <message>
        <source>%1 nm</source>
        <translation>%1 nm</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>Open &amp;Cube...</source>
        <translation>&amp;Würfel öffnen...</translation>
    </message>
    <message>
        <source>Open cube</source>
        <translation>Würfel öffnen</translation>
    </message>
    <message>
        <source>Cubes (*.hdr *.img *.tif *.tiff *.mat);;All files (*)</source>
        <translation>Würfel (*.hdr *.img *.tif *.tiff *.mat);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Open &amp;Flight...</source>
        <translation>&amp;Flug öffnen...</translation>
    </message>
    <message>
        <source>Open flight</source>
        <translation>Flug öffnen</translation>
    </message>
    <message>
        <source>Flight (*.json)</source>
        <translation>Flug (*.json)</translation>
    </message>
    <message>
        <source>Open &amp;Library...</source>
        <translation>B&amp;ibliothek öffnen...</translation>
    </message>
    <message>
        <source>Open library</source>
        <translation>Bibliothek öffnen</translation>
    </message>
    <message>
        <source>Library (*.json)</source>
        <translation>Bibliothek (*.json)</translation>
    </message>
    <message>
        <source>&amp;Save Library</source>
        <translation>Bibliothek &amp;speichern</translation>
    </message>
    <message>
        <source>Save Library &amp;As...</source>
        <translation>Bibliothek speichern &amp;unter...</translation>
    </message>
    <message>
        <source>&amp;Recent Files</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;Library</source>
        <translation>&amp;Bibliothek</translation>
    </message>
    <message>
        <source>&amp;Add Class from Pixel...</source>
        <translation>Klasse aus &amp;Pixel hinzufügen...</translation>
    </message>
    <message>
        <source>Make a class of the picked pixel&apos;s spectrum and classify again</source>
        <translation>Aus dem Spektrum des gewählten Pixels eine Klasse machen und neu klassifizieren</translation>
    </message>
    <message>
        <source>&amp;Pin Pixel Spectrum</source>
        <translation>Pixelspektrum &amp;anheften</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>Zoom to &amp;Fit</source>
        <translation>&amp;Einpassen</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;About Spectramap</source>
        <translation>&amp;Über Spectramap</translation>
    </message>
    <message>
        <source>About Spectramap</source>
        <translation>Über Spectramap</translation>
    </message>
    <message>
        <source>&lt;b&gt;Spectramap %1&lt;/b&gt;&lt;p&gt;Hyperspectral frames to georeferenced semantic maps, with no training data.&lt;/p&gt;</source>
        <translation>&lt;b&gt;Spectramap %1&lt;/b&gt;&lt;p&gt;Von hyperspektralen Bildern zu georeferenzierten semantischen Karten, ohne Trainingsdaten.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>About &amp;Plugins...</source>
        <translation>Über &amp;Plugins...</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>Über &amp;Qt</translation>
    </message>
    <message>
        <source>Main</source>
        <translation>Haupt</translation>
    </message>
    <message>
        <source>Frames</source>
        <translation>Bilder</translation>
    </message>
    <message>
        <source>Library</source>
        <translation>Bibliothek</translation>
    </message>
    <message>
        <source>Classification</source>
        <translation>Klassifikation</translation>
    </message>
    <message>
        <source>Spectral Plot</source>
        <translation>Spektrendiagramm</translation>
    </message>
    <message>
        <source>Spectramap - %1[*]</source>
        <translation>Spectramap - %1[*]</translation>
    </message>
    <message>
        <source>Cannot open cube</source>
        <translation>Würfel kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>Frame %1  (%2 m AGL, heading %3°)</source>
        <translation>Bild %1  (%2 m AGL, Kurs %3°)</translation>
    </message>
    <message>
        <source>Cannot open flight</source>
        <translation>Flug kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>Frame %1</source>
        <translation>Bild %1</translation>
    </message>
    <message>
        <source>Cannot open frame</source>
        <translation>Bild kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>Add class</source>
        <translation>Klasse hinzufügen</translation>
    </message>
    <message>
        <source>Click a pixel first</source>
        <translation>Klicken Sie zuerst auf ein Pixel</translation>
    </message>
    <message>
        <source>Class %1</source>
        <translation>Klasse %1</translation>
    </message>
    <message>
        <source>Added class &quot;%1&quot; from pixel (%2, %3)</source>
        <translation>Klasse „%1“ aus Pixel (%2, %3) hinzugefügt</translation>
    </message>
    <message>
        <source>Cannot add class</source>
        <translation>Klasse kann nicht hinzugefügt werden</translation>
    </message>
    <message>
        <source>x %1, y %2</source>
        <translation>x %1, y %2</translation>
    </message>
    <message>
        <source>Frame</source>
        <translation>Bild</translation>
    </message>
    <message>
        <source>Map</source>
        <translation>Karte</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>B&amp;earbeiten</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederholen</translation>
    </message>
    <message>
        <source>&amp;Import Classes...</source>
        <translation>Klassen &amp;importieren...</translation>
    </message>
    <message>
        <source>&amp;Export Library...</source>
        <translation>Bibliothek &amp;exportieren...</translation>
    </message>
    <message>
        <source>&amp;Map</source>
        <translation>&amp;Karte</translation>
    </message>
    <message>
        <source>&amp;Process Flight</source>
        <translation>Flug &amp;verarbeiten</translation>
    </message>
    <message>
        <source>Classify, vectorize, georeference and stitch every frame of the flight</source>
        <translation>Jedes Bild des Flugs klassifizieren, vektorisieren, georeferenzieren und zusammenfügen</translation>
    </message>
    <message>
        <source>&amp;Export Map...</source>
        <translation>Karte e&amp;xportieren...</translation>
    </message>
    <message>
        <source>Go &amp;Live...</source>
        <translation>&amp;Live-Modus starten...</translation>
    </message>
    <message>
        <source>Map frames as a camera (or a replayed recording) delivers them</source>
        <translation>Bilder kartieren, sobald eine Kamera (oder eine abgespielte Aufzeichnung) sie liefert</translation>
    </message>
    <message>
        <source>&amp;Stop Live</source>
        <translation>Live-Modus &amp;beenden</translation>
    </message>
    <message>
        <source>Zoom Map to &amp;Fit</source>
        <translation>Karte &amp;einpassen</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>&amp;Werkzeuge</translation>
    </message>
    <message>
        <source>&amp;Accuracy Assessment...</source>
        <translation>&amp;Genauigkeitsbewertung...</translation>
    </message>
    <message>
        <source>Accuracy assessment</source>
        <translation>Genauigkeitsbewertung</translation>
    </message>
    <message>
        <source>Open a cube (with a classifier plugin loaded) first.</source>
        <translation>Öffnen Sie zuerst einen Würfel (mit geladenem Klassifikator-Plugin).</translation>
    </message>
    <message>
        <source>Cannot edit the library</source>
        <translation>Bibliothek kann nicht bearbeitet werden</translation>
    </message>
    <message>
        <source>Attribute</source>
        <translation>Attribut</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <source>Map Feature</source>
        <translation>Kartenobjekt</translation>
    </message>
    <message>
        <source>Processing</source>
        <translation>Verarbeitung</translation>
    </message>
    <message>
        <source>A flight is being processed. Stop it and quit?</source>
        <translation>Ein Flug wird gerade verarbeitet. Abbrechen und beenden?</translation>
    </message>
    <message>
        <source>Add class &quot;%1&quot;</source>
        <translation>Klasse „%1“ hinzufügen</translation>
    </message>
    <message>
        <source>Process flight</source>
        <translation>Flug verarbeiten</translation>
    </message>
    <message>
        <source>Open a flight first (File &gt; Open Flight)</source>
        <translation>Öffnen Sie zuerst einen Flug (Datei &gt; Flug öffnen)</translation>
    </message>
    <message>
        <source>The library has no classes: pick pixels or open a library first</source>
        <translation>Die Bibliothek enthält keine Klassen: Wählen Sie zuerst Pixel aus oder öffnen Sie eine Bibliothek</translation>
    </message>
    <message>
        <source>Live mapping</source>
        <translation>Live-Kartierung</translation>
    </message>
    <message>
        <source>Cannot recover the library</source>
        <translation>Bibliothek kann nicht wiederhergestellt werden</translation>
    </message>
    <message>
        <source>Cannot recover the map</source>
        <translation>Karte kann nicht wiederhergestellt werden</translation>
    </message>
    <message>
        <source>Recovered the session saved %1</source>
        <translation>Sitzung vom %1 wiederhergestellt</translation>
    </message>
    <message>
        <source>Recover session</source>
        <translation>Sitzung wiederherstellen</translation>
    </message>
    <message>
        <source>Spectramap did not close properly. Recover the session saved %1?

%2%3</source>
        <translation>Spectramap wurde nicht ordnungsgemäß beendet. Die Sitzung vom %1 wiederherstellen?

%2%3</translation>
    </message>
    <message>
        <source>
with its processed map</source>
        <translation>
mit der verarbeiteten Karte</translation>
    </message>
    <message>
        <source>False RGB</source>
        <translation>Falschfarben-RGB</translation>
    </message>
    <message>
        <source> False RGB: </source>
        <translation> Falschfarben-RGB: </translation>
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
        <translation>Einen Flug öffnen (flight.json): seine Frames, Posen und Bibliothek</translation>
    </message>
    <message>
        <source>&amp;New Library</source>
        <translation>&amp;Neue Bibliothek</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>Rückgängig</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>Wiederholen</translation>
    </message>
    <message>
        <source>Undo %1</source>
        <translation>%1 rückgängig machen</translation>
    </message>
    <message>
        <source>Nothing to undo</source>
        <translation>Nichts rückgängig zu machen</translation>
    </message>
    <message>
        <source>Redo %1</source>
        <translation>%1 wiederholen</translation>
    </message>
    <message>
        <source>Nothing to redo</source>
        <translation>Nichts zu wiederholen</translation>
    </message>
    <message>
        <source>Cannot open</source>
        <translation>Öffnen nicht möglich</translation>
    </message>
    <message>
        <source>Stop the running flight processing or live run first.</source>
        <translation>Beenden Sie zuerst die laufende Flugverarbeitung oder den Live-Modus.</translation>
    </message>
    <message>
        <source>the spectral library&apos;s changes (%1)</source>
        <translation>die Änderungen der Spektralbibliothek (%1)</translation>
    </message>
    <message>
        <source>never saved</source>
        <translation>nie gespeichert</translation>
    </message>
    <message numerus="yes">
        <source>the processed map (%n feature(s)), not exported</source>
        <translation>
            <numerusform>die verarbeitete Karte (%n Objekt), nicht exportiert</numerusform>
            <numerusform>die verarbeitete Karte (%n Objekte), nicht exportiert</numerusform>
        </translation>
    </message>
    <message>
        <source>Map &amp;Accuracy...</source>
        <translation>Karten&amp;genauigkeit...</translation>
    </message>
    <message>
        <source>Compare the stitched map with a georeferenced truth raster</source>
        <translation>Die zusammengefügte Karte mit einem georeferenzierten Referenzraster vergleichen</translation>
    </message>
    <message>
        <source>Map accuracy</source>
        <translation>Kartengenauigkeit</translation>
    </message>
    <message>
        <source>Process a flight first (Map &gt; Process Flight): there is no map to assess.</source>
        <translation>Verarbeiten Sie zuerst einen Flug (Karte &gt; Flug verarbeiten): Es gibt keine Karte zu bewerten.</translation>
    </message>
    <message>
        <source>&amp;Calibration...</source>
        <translation>&amp;Kalibrierung...</translation>
    </message>
    <message>
        <source>Calibrate the flight&apos;s raw counts to reflectance: dark and white references, panels in the frames</source>
        <translation>Die Rohwerte des Flugs in Reflexionsgrad umrechnen: Dunkel- und Weißreferenz, Referenztafeln in den Bildern</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>Kalibrierung</translation>
    </message>
    <message>
        <source>Open a flight first (File &gt; Open Flight): a calibration belongs to the flight whose frames it calibrates.</source>
        <translation>Öffnen Sie zuerst einen Flug (Datei &gt; Flug öffnen): Eine Kalibrierung gehört zu dem Flug, dessen Bilder sie kalibriert.</translation>
    </message>
    <message>
        <source>Draw a panel</source>
        <translation>Referenztafel zeichnen</translation>
    </message>
    <message>
        <source>Show a frame of the flight first: panels are drawn on its frames.</source>
        <translation>Zeigen Sie zuerst ein Bild des Flugs an: Referenztafeln werden in seinen Bildern gezeichnet.</translation>
    </message>
    <message>
        <source>Drag a rectangle over the panel on frame %1 (Esc cancels)</source>
        <translation>Ziehen Sie ein Rechteck über die Referenztafel in Bild %1 (Esc bricht ab)</translation>
    </message>
    <message>
        <source>Cannot apply the calibration</source>
        <translation>Kalibrierung kann nicht angewendet werden</translation>
    </message>
    <message>
        <source>the flight has no file to save it to</source>
        <translation>der Flug hat keine Datei, in der sie gespeichert werden könnte</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Calibration applied and saved to %1</source>
        <translation>Kalibrierung angewendet und gespeichert unter %1</translation>
    </message>
    <message>
        <source>I&amp;mport Flight...</source>
        <translation>Flug i&amp;mportieren...</translation>
    </message>
    <message>
        <source>Pose a folder of frames from the drone&apos;s flight log (PX4, ArduPilot, DJI CSV) and write its flight file</source>
        <translation>Einem Bildordner Posen aus dem Flugprotokoll der Drohne zuweisen (PX4, ArduPilot, DJI CSV) und seine Flugdatei schreiben</translation>
    </message>
    <message>
        <source>Open &amp;Team Map...</source>
        <translation>&amp;Teamkarte öffnen...</translation>
    </message>
    <message>
        <source>Show the flights of a team map store (a GeoPackage or PostGIS)</source>
        <translation>Die Flüge eines Teamkarten-Speichers anzeigen (GeoPackage oder PostGIS)</translation>
    </message>
    <message>
        <source>P&amp;ublish Flight...</source>
        <translation>Flug ve&amp;röffentlichen...</translation>
    </message>
    <message>
        <source>Publish the processed flight into a team map store</source>
        <translation>Den verarbeiteten Flug in einem Teamkarten-Speicher veröffentlichen</translation>
    </message>
    <message>
        <source>Team Map</source>
        <translation>Teamkarte</translation>
    </message>
    <message>
        <source>Flight published</source>
        <translation>Flug veröffentlicht</translation>
    </message>
    <message>
        <source>Open team map</source>
        <translation>Teamkarte öffnen</translation>
    </message>
    <message>
        <source>Give a store: a .gpkg file or PG:service=NAME</source>
        <translation>Geben Sie einen Speicher an: eine .gpkg-Datei oder PG:service=NAME</translation>
    </message>
    <message>
        <source>Publish flight</source>
        <translation>Flug veröffentlichen</translation>
    </message>
    <message>
        <source>Process a flight first (Map &gt; Process Flight): there is no map to publish.</source>
        <translation>Verarbeiten Sie zuerst einen Flug (Karte &gt; Flug verarbeiten): Es gibt keine Karte zu veröffentlichen.</translation>
    </message>
    <message>
        <source>Wait for the running flight processing or live run to end.</source>
        <translation>Warten Sie, bis die laufende Flugverarbeitung oder der Live-Modus beendet ist.</translation>
    </message>
    <message>
        <source>A flight is being published: wait for it to land.</source>
        <translation>Ein Flug wird gerade veröffentlicht: Warten Sie, bis er gelandet ist.</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::MapAccuracyPanel</name>
    <message>
        <source>Georeferenced label raster in the map&apos;s CRS (0 = unlabelled)</source>
        <translation>Georeferenziertes Klassenraster im Koordinatenbezugssystem der Karte (0 = ohne Klasse)</translation>
    </message>
    <message>
        <source>Map truth raster</source>
        <translation>Referenzraster der Karte</translation>
    </message>
    <message>
        <source>Map:</source>
        <translation>Karte:</translation>
    </message>
    <message>
        <source>&amp;Truth raster:</source>
        <translation>&amp;Referenzraster:</translation>
    </message>
    <message>
        <source>Stitched map against a georeferenced truth</source>
        <translation>Zusammengefügte Karte im Vergleich mit einer georeferenzierten Referenz</translation>
    </message>
    <message>
        <source>&amp;Evaluate Map</source>
        <translation>Karte &amp;auswerten</translation>
    </message>
    <message>
        <source>Overall accuracy</source>
        <translation>Gesamtgenauigkeit</translation>
    </message>
    <message>
        <source>Evaluated area (m²)</source>
        <translation>Ausgewertete Fläche (m²)</translation>
    </message>
    <message>
        <source>Edge error mean (m)</source>
        <translation>Kantenfehler Mittelwert (m)</translation>
    </message>
    <message>
        <source>Edge error median (m)</source>
        <translation>Kantenfehler Median (m)</translation>
    </message>
    <message>
        <source>Edge error p90 (m)</source>
        <translation>Kantenfehler p90 (m)</translation>
    </message>
    <message>
        <source>Inside the frames&apos; footprints, on the truth&apos;s grid; classes matched by name. Edge error: the distance from each class boundary to the nearest boundary of the other raster.</source>
        <translation>Innerhalb der Footprints der Bilder, auf dem Gitter der Referenz; Klassen über den Namen zugeordnet. Kantenfehler: der Abstand jeder Klassengrenze zur nächstgelegenen Grenze des anderen Rasters.</translation>
    </message>
    <message>
        <source>Class</source>
        <translation>Klasse</translation>
    </message>
    <message>
        <source>IoU</source>
        <translation>IoU</translation>
    </message>
    <message>
        <source>Truth m²</source>
        <translation>Referenz (m²)</translation>
    </message>
    <message>
        <source>Map m²</source>
        <translation>Karte (m²)</translation>
    </message>
    <message>
        <source>Export map accuracy</source>
        <translation>Kartengenauigkeit exportieren</translation>
    </message>
    <message>
        <source>Figures</source>
        <translation>Kennzahlen</translation>
    </message>
    <message>
        <source>none yet: process a flight first (Map &gt; Process Flight)</source>
        <translation>noch keine: Verarbeiten Sie zuerst einen Flug (Karte &gt; Flug verarbeiten)</translation>
    </message>
    <message numerus="yes">
        <source>%n frame(s), </source>
        <translation>
            <numerusform>%n Bild, </numerusform>
            <numerusform>%n Bilder, </numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n feature(s) in %1</source>
        <translation>
            <numerusform>%n Objekt in %1</numerusform>
            <numerusform>%n Objekte in %1</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 is a map-level truth: compare the stitched map with it here (Evaluate Map).</source>
        <translation>%1 ist eine Referenz auf Kartenebene: Vergleichen Sie hier die zusammengefügte Karte mit ihr (Karte auswerten).</translation>
    </message>
    <message>
        <source>%1 is a map-level truth: process a flight first (Map &gt; Process Flight), then compare its stitched map with it here.</source>
        <translation>%1 ist eine Referenz auf Kartenebene: Verarbeiten Sie zuerst einen Flug (Karte &gt; Flug verarbeiten) und vergleichen Sie dann hier dessen zusammengefügte Karte mit ihr.</translation>
    </message>
    <message>
        <source>There is no map: process a flight first (Map &gt; Process Flight).</source>
        <translation>Es gibt keine Karte: Verarbeiten Sie zuerst einen Flug (Karte &gt; Flug verarbeiten).</translation>
    </message>
    <message>
        <source>Comparing the map with the truth...</source>
        <translation>Vergleiche die Karte mit der Referenz...</translation>
    </message>
    <message>
        <source>Canceled.</source>
        <translation>Abgebrochen.</translation>
    </message>
    <message numerus="yes">
        <source>Evaluated %1 m² inside %n footprint(s).</source>
        <translation>
            <numerusform>%1 m² in %n Footprint ausgewertet.</numerusform>
            <numerusform>%1 m² in %n Footprints ausgewertet.</numerusform>
        </translation>
    </message>
    <message>
        <source>Map accuracy</source>
        <translation>Kartengenauigkeit</translation>
    </message>
    <message>
        <source>Wrote %1</source>
        <translation>%1 geschrieben</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::MapCanvas</name>
    <message>
        <source>Process a flight to build the map (Map &gt; Process Flight)</source>
        <translation>Verarbeiten Sie einen Flug, um die Karte zu erstellen (Karte &gt; Flug verarbeiten)</translation>
    </message>
    <message>
        <source>frame %1</source>
        <translation>Bild %1</translation>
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
        <translation>Klassen</translation>
    </message>
    <message>
        <source>%1  (%2 m²)</source>
        <translation>%1  (%2 m²)</translation>
    </message>
    <message>
        <source>WGS 84 / UTM zone %1%2 (EPSG:%3)</source>
        <translation>WGS 84 / UTM-Zone %1%2 (EPSG:%3)</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::MapView</name>
    <message>
        <source>Live: %1 received, %2 processed, %3 dropped; last latency %4 ms</source>
        <translation>Live: %1 empfangen, %2 verarbeitet, %3 verworfen; letzte Latenz %4 ms</translation>
    </message>
    <message>
        <source>Processing the flight...</source>
        <translation>Verarbeite den Flug...</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Process Flight</source>
        <translation>Flug verarbeiten</translation>
    </message>
    <message>
        <source>Processing frame %1 (%2 of %3)...</source>
        <translation>Verarbeite Bild %1 (%2 von %3)...</translation>
    </message>
    <message>
        <source>Processed %1 of %2 frames</source>
        <translation>%1 von %2 Bildern verarbeitet</translation>
    </message>
    <message numerus="yes">
        <source>Processing %n frame(s)...</source>
        <translation>
            <numerusform>Verarbeite %n Bild...</numerusform>
            <numerusform>Verarbeite %n Bilder...</numerusform>
        </translation>
    </message>
    <message>
        <source>Canceling: the frames done so far stay in the map...</source>
        <translation>Abbruch: Die bereits verarbeiteten Frames bleiben in der Karte...</translation>
    </message>
    <message>
        <source>Canceling...</source>
        <translation>Wird abgebrochen...</translation>
    </message>
    <message>
        <source>Processing failed</source>
        <translation>Verarbeitung fehlgeschlagen</translation>
    </message>
    <message numerus="yes">
        <source>Canceled after %n frame(s)</source>
        <translation>
            <numerusform>Abgebrochen nach %n Bild</numerusform>
            <numerusform>Abgebrochen nach %n Bildern</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Processed %n frame(s)</source>
        <translation>
            <numerusform>%n Bild verarbeitet</numerusform>
            <numerusform>%n Bilder verarbeitet</numerusform>
        </translation>
    </message>
    <message>
        <source>: %1 features, %2 ms</source>
        <translation>: %1 Objekte, %2 ms</translation>
    </message>
    <message>
        <source>Some frames failed</source>
        <translation>Einige Bilder sind fehlgeschlagen</translation>
    </message>
    <message numerus="yes">
        <source>%n frame(s) could not be processed:
</source>
        <translation>
            <numerusform>%n Bild konnte nicht verarbeitet werden:
</numerusform>
            <numerusform>%n Bilder konnten nicht verarbeitet werden:
</numerusform>
        </translation>
    </message>
    <message>
        <source>Live: waiting for frames from %1...</source>
        <translation>Live: warte auf Bilder von %1...</translation>
    </message>
    <message>
        <source>Live mapping failed</source>
        <translation>Live-Kartierung fehlgeschlagen</translation>
    </message>
    <message>
        <source>Live run ended: %1 received, %2 processed, %3 dropped, %7 failed; latency median %4 ms, p95 %5 ms; %6 Hz</source>
        <translation>Live-Lauf beendet: %1 empfangen, %2 verarbeitet, %3 verworfen, %7 fehlgeschlagen; Latenz Median %4 ms, p95 %5 ms; %6 Hz</translation>
    </message>
    <message>
        <source>Unexported map</source>
        <translation>Nicht exportierte Karte</translation>
    </message>
    <message numerus="yes">
        <source>The processed map (%n feature(s)) has not been exported. Export it first?</source>
        <translation>
            <numerusform>Die verarbeitete Karte (%n Objekt) wurde nicht exportiert. Zuerst exportieren?</numerusform>
            <numerusform>Die verarbeitete Karte (%n Objekte) wurde nicht exportiert. Zuerst exportieren?</numerusform>
        </translation>
    </message>
    <message>
        <source>&amp;Export...</source>
        <translation>&amp;Exportieren...</translation>
    </message>
    <message>
        <source>An autosave keeps it only until Spectramap closes cleanly.</source>
        <translation>Eine automatische Sicherung hält sie nur, bis Spectramap ordnungsgemäß beendet wird.</translation>
    </message>
    <message>
        <source>Export map</source>
        <translation>Karte exportieren</translation>
    </message>
    <message>
        <source>Process a flight first: there is no map to export</source>
        <translation>Verarbeiten Sie zuerst einen Flug: Es gibt keine Karte zum Exportieren</translation>
    </message>
    <message>
        <source>Map exported to %1</source>
        <translation>Karte exportiert nach %1</translation>
    </message>
    <message>
        <source>Cannot export the map</source>
        <translation>Karte kann nicht exportiert werden</translation>
    </message>
    <message>
        <source>Feature id</source>
        <translation>Objekt-ID</translation>
    </message>
    <message>
        <source>Class</source>
        <translation>Klasse</translation>
    </message>
    <message>
        <source>Class id</source>
        <translation>Klassen-ID</translation>
    </message>
    <message>
        <source>instanceLabel</source>
        <translation>instanceLabel</translation>
    </message>
    <message>
        <source>Area</source>
        <translation>Fläche</translation>
    </message>
    <message>
        <source>%1 m²</source>
        <translation>%1 m²</translation>
    </message>
    <message>
        <source>Frames</source>
        <translation>Bilder</translation>
    </message>
    <message>
        <source>Mean score</source>
        <translation>Mittlerer Score</translation>
    </message>
    <message>
        <source>Colour</source>
        <translation>Farbe</translation>
    </message>
    <message>
        <source>n/a</source>
        <translation>k. A.</translation>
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
        <translation>%1° %2, %3° %4  (O %5 m, N %6 m)</translation>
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
        <translation>O</translation>
    </message>
    <message>
        <source>W</source>
        <translation>W</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::PanelTable</name>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Frame</source>
        <translation>Bild</translation>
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
        <translation>Breite</translation>
    </message>
    <message>
        <source>Height</source>
        <translation>Höhe</translation>
    </message>
    <message>
        <source>Reflectance</source>
        <translation>Reflexionsgrad</translation>
    </message>
    <message>
        <source>Spectrum file</source>
        <translation>Spektrumdatei</translation>
    </message>
    <message>
        <source>The panel&apos;s reflectance as a fraction (0.99), or leave it empty and give a spectrum file</source>
        <translation>Reflexionsgrad der Referenztafel als Anteil (0.99); oder leer lassen und eine Spektrumdatei angeben</translation>
    </message>
    <message>
        <source>The panel&apos;s reflectance spectrum (CSV or any library format), resampled to the bands</source>
        <translation>Reflexionsspektrum der Referenztafel (CSV oder ein beliebiges Bibliotheksformat), auf die Kanäle neu abgetastet</translation>
    </message>
    <message>
        <source>Panel row %1: %2 &quot;%3&quot; is not a whole number</source>
        <translation>Referenztafel-Zeile %1: %2 „%3“ ist keine ganze Zahl</translation>
    </message>
    <message>
        <source>Panel row %1: give the reflectance (a fraction such as 0.99) or a spectrum file; &quot;%2&quot; is not a number</source>
        <translation>Referenztafel-Zeile %1: Geben Sie den Reflexionsgrad (einen Anteil wie 0.99) oder eine Spektrumdatei an; „%2“ ist keine Zahl</translation>
    </message>
    <message>
        <source>panel %1</source>
        <translation>Tafel %1</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::PlotExportDialog</name>
    <message>
        <source>Plot Image Size</source>
        <translation>Bildgröße des Diagramms</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source> dpi</source>
        <translation> dpi</translation>
    </message>
    <message>
        <source>&amp;Width:</source>
        <translation>&amp;Breite:</translation>
    </message>
    <message>
        <source>&amp;Height:</source>
        <translation>&amp;Höhe:</translation>
    </message>
    <message>
        <source>&amp;Resolution:</source>
        <translation>&amp;Auflösung:</translation>
    </message>
    <message>
        <source>Print size:</source>
        <translation>Druckgröße:</translation>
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
        <translation>Über Plugins</translation>
    </message>
    <message>
        <source>Id</source>
        <translation>Id</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Version</source>
        <translation>Version</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>Reason</source>
        <translation>Grund</translation>
    </message>
    <message>
        <source>File</source>
        <translation>Datei</translation>
    </message>
    <message>
        <source>Search path: %1</source>
        <translation>Suchpfad: %1</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::SourceOptionsForm</name>
    <message>
        <source>not set</source>
        <translation>nicht gesetzt</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>Durchsuchen...</translation>
    </message>
    <message>
        <source>Choose a folder</source>
        <translation>Einen Ordner wählen</translation>
    </message>
    <message>
        <source>Choose a file</source>
        <translation>Eine Datei wählen</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::SpectrumPlot</name>
    <message>
        <source>Spectra</source>
        <translation>Spektren</translation>
    </message>
    <message>
        <source>Wavelength (nm)</source>
        <translation>Wellenlänge (nm)</translation>
    </message>
    <message>
        <source>Pin Pixel</source>
        <translation>Pixel anheften</translation>
    </message>
    <message>
        <source>Keep the picked pixel&apos;s spectrum in the plot</source>
        <translation>Das Spektrum des gewählten Pixels im Diagramm behalten</translation>
    </message>
    <message>
        <source>Clear Pins</source>
        <translation>Angeheftete entfernen</translation>
    </message>
    <message>
        <source>Library references</source>
        <translation>Bibliotheksreferenzen</translation>
    </message>
    <message>
        <source>Class means</source>
        <translation>Klassenmittel</translation>
    </message>
    <message>
        <source>Mean spectrum of the pixels classified as each class</source>
        <translation>Mittleres Spektrum der Pixel jeder Klasse</translation>
    </message>
    <message>
        <source>Export CSV...</source>
        <translation>CSV exportieren...</translation>
    </message>
    <message>
        <source>Pin %1: %2</source>
        <translation>Angeheftet %1: %2</translation>
    </message>
    <message>
        <source>Band</source>
        <translation>Kanal</translation>
    </message>
    <message>
        <source>Cannot write %1: %2</source>
        <translation>%1 kann nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <source>Export plot</source>
        <translation>Diagramm exportieren</translation>
    </message>
    <message>
        <source>Export spectra</source>
        <translation>Spektren exportieren</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV-Dateien (*.csv)</translation>
    </message>
    <message>
        <source>Export Plot...</source>
        <translation>Diagramm exportieren...</translation>
    </message>
    <message>
        <source>Save the plot as a PNG image or an SVG drawing</source>
        <translation>Diagramm als PNG-Bild oder SVG-Zeichnung speichern</translation>
    </message>
    <message>
        <source>Spectral plot exported by Spectramap</source>
        <translation>Von Spectramap exportiertes Spektrendiagramm</translation>
    </message>
    <message>
        <source>PNG images (*.png);;SVG drawings (*.svg)</source>
        <translation>PNG-Bilder (*.png);;SVG-Zeichnungen (*.svg)</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>Export fehlgeschlagen</translation>
    </message>
    <message>
        <source>Cannot write %1</source>
        <translation>%1 kann nicht geschrieben werden</translation>
    </message>
    <message>
        <source>Curves in the plot</source>
        <translation>Kurven im Diagramm</translation>
    </message>
    <message>
        <source>Reflectance</source>
        <translation>Reflexionsgrad</translation>
    </message>
    <message>
        <source>Reflectance x %1</source>
        <translation>Reflexionsgrad x %1</translation>
    </message>
    <message>
        <source>Radiance (%1)</source>
        <translation>Strahldichte (%1)</translation>
    </message>
    <message>
        <source>Digital number (DN)</source>
        <translation>Digitalwert (DN)</translation>
    </message>
    <message>
        <source>Value (%1)</source>
        <translation>Wert (%1)</translation>
    </message>
    <message>
        <source>Value (no unit)</source>
        <translation>Wert (ohne Einheit)</translation>
    </message>
    <message>
        <source>Pin %1: %2 (%3)</source>
        <translation>Angeheftet %1: %2 (%3)</translation>
    </message>
    <message>
        <source>Calibration gain</source>
        <translation>Verstärkung der Kalibrierung</translation>
    </message>
    <message>
        <source>The calibration&apos;s gain per band (reflectance per DN), on an axis of its own</source>
        <translation>Verstärkung der Kalibrierung je Kanal (Reflexionsgrad je DN), auf einer eigenen Achse</translation>
    </message>
    <message>
        <source>Gain (per DN)</source>
        <translation>Verstärkung (je DN)</translation>
    </message>
    <message>
        <source>Raw (%1)</source>
        <translation>Rohwert (%1)</translation>
    </message>
    <message>
        <source>DN</source>
        <translation>DN</translation>
    </message>
    <message>
        <source>%1 reflectance</source>
        <translation>%1 Reflexionsgrad</translation>
    </message>
    <message>
        <source>%1 raw (DN, right axis)</source>
        <translation>%1 Rohwert (DN, rechte Achse)</translation>
    </message>
    <message>
        <source>Calibration gain (per DN, far right axis)</source>
        <translation>Verstärkung der Kalibrierung (je DN, äußerste rechte Achse)</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::StoreDialog</name>
    <message>
        <source>Open Team Map</source>
        <translation>Teamkarte öffnen</translation>
    </message>
    <message>
        <source>Publish Flight</source>
        <translation>Flug veröffentlichen</translation>
    </message>
    <message>
        <source>team.gpkg or PG:service=team</source>
        <translation>team.gpkg oder PG:service=team</translation>
    </message>
    <message>
        <source>&amp;Browse...</source>
        <translation>&amp;Durchsuchen...</translation>
    </message>
    <message>
        <source>&amp;Store:</source>
        <translation>&amp;Speicher:</translation>
    </message>
    <message>
        <source>A GeoPackage file, or a PostGIS database as PG:service=NAME or PG:dbname=... host=...; put the password in the service or password file, not here.</source>
        <translation>Eine GeoPackage-Datei oder eine PostGIS-Datenbank als PG:service=NAME oder PG:dbname=... host=...; das Passwort gehört in die Service- oder Passwortdatei, nicht hierher.</translation>
    </message>
    <message>
        <source>GeoPackage (*.gpkg)</source>
        <translation>GeoPackage (*.gpkg)</translation>
    </message>
    <message>
        <source>Team map store</source>
        <translation>Teamkarten-Speicher</translation>
    </message>
    <message>
        <source>Flight &amp;id:</source>
        <translation>Flug-&amp;ID:</translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation>&amp;Name:</translation>
    </message>
    <message>
        <source>&amp;Open</source>
        <translation>Ö&amp;ffnen</translation>
    </message>
    <message>
        <source>&amp;Publish</source>
        <translation>&amp;Veröffentlichen</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::SweepPlot</name>
    <message>
        <source>Overall accuracy</source>
        <translation>Gesamtgenauigkeit</translation>
    </message>
    <message>
        <source>Kappa</source>
        <translation>Kappa</translation>
    </message>
    <message>
        <source>Unknown fraction</source>
        <translation>Anteil unbekannt</translation>
    </message>
    <message>
        <source>Chosen threshold</source>
        <translation>Gewählter Schwellenwert</translation>
    </message>
    <message>
        <source>Threshold</source>
        <translation>Schwellenwert</translation>
    </message>
    <message>
        <source>Fraction (0 to 1)</source>
        <translation>Anteil (0 bis 1)</translation>
    </message>
    <message>
        <source>Click to choose a threshold</source>
        <translation>Klicken, um einen Schwellenwert zu wählen</translation>
    </message>
    <message>
        <source>Threshold (%1)</source>
        <translation>Schwellenwert (%1)</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::TeamMapPanel</name>
    <message>
        <source>No team map open (Map &gt; Open Team Map...)</source>
        <translation>Keine Teamkarte geöffnet (Karte &gt; Teamkarte öffnen...)</translation>
    </message>
    <message>
        <source>Show</source>
        <translation>Anzeigen</translation>
    </message>
    <message>
        <source>Flight</source>
        <translation>Flug</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Time (UTC)</source>
        <translation>Zeit (UTC)</translation>
    </message>
    <message>
        <source>Frames</source>
        <translation>Bilder</translation>
    </message>
    <message>
        <source>Classifier</source>
        <translation>Klassifikator</translation>
    </message>
    <message>
        <source>Area per class (m²)</source>
        <translation>Fläche je Klasse (m²)</translation>
    </message>
    <message>
        <source>Foot&amp;prints</source>
        <translation>&amp;Footprints</translation>
    </message>
    <message>
        <source>Late&amp;st (the newest flight at each point)</source>
        <translation>&amp;Neueste (der jüngste Flug an jedem Punkt)</translation>
    </message>
    <message>
        <source>&amp;Changes (class transitions between flights)</source>
        <translation>Änderun&amp;gen (Klassenwechsel zwischen Flügen)</translation>
    </message>
    <message>
        <source>Flights</source>
        <translation>Flüge</translation>
    </message>
    <message>
        <source>Change</source>
        <translation>Änderung</translation>
    </message>
    <message>
        <source>Area (m²)</source>
        <translation>Fläche (m²)</translation>
    </message>
    <message>
        <source>Open a team map (Map &gt; Open Team Map...) and check its flights</source>
        <translation>Öffnen Sie eine Teamkarte (Karte &gt; Teamkarte öffnen...) und markieren Sie ihre Flüge</translation>
    </message>
    <message numerus="yes">
        <source>%1: %n flight(s)</source>
        <translation>
            <numerusform>%1: %n Flug</numerusform>
            <numerusform>%1: %n Flüge</numerusform>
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
        <translation>Änderung %1 (Flüge %2): %3 m²</translation>
    </message>
    <message>
        <source>%1, flight %2: %3 m²</source>
        <translation>%1, Flug %2: %3 m²</translation>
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
        <translation>Lese die Teamkarte %1...</translation>
    </message>
    <message numerus="yes">
        <source>Team map %1: %n flight(s)</source>
        <translation>
            <numerusform>Teamkarte %1: %n Flug</numerusform>
            <numerusform>Teamkarte %1: %n Flüge</numerusform>
        </translation>
    </message>
    <message>
        <source>Cannot open the team map</source>
        <translation>Teamkarte kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>Publishing flight %1 to %2...</source>
        <translation>Veröffentliche Flug %1 in %2...</translation>
    </message>
    <message numerus="yes">
        <source>Published flight %1 (%n feature(s), %2 frames) to %3</source>
        <translation>
            <numerusform>Flug %1 (%n Objekt, %2 Bilder) in %3 veröffentlicht</numerusform>
            <numerusform>Flug %1 (%n Objekte, %2 Bilder) in %3 veröffentlicht</numerusform>
        </translation>
    </message>
    <message>
        <source>Cannot publish the flight</source>
        <translation>Flug kann nicht veröffentlicht werden</translation>
    </message>
</context>
<context>
    <name>spectramap::gui::Workspace</name>
    <message>
        <source>%1: frame %2: %3</source>
        <translation>%1: Bild %2: %3</translation>
    </message>
</context>
</TS>
