<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de" sourcelanguage="en">
<context>
    <name>QObject</name>
    <message>
        <source>Could not open the data</source>
        <translation>Die Daten konnten nicht geöffnet werden</translation>
    </message>
    <message>
        <source>

Showing the torso phantom instead.</source>
        <translation>

Stattdessen wird das Torso-Phantom gezeigt.</translation>
    </message>
    <message>
        <source>Could not open the phantom</source>
        <translation>Das Phantom konnte nicht geöffnet werden</translation>
    </message>
    <message>
        <source>Warnings while loading</source>
        <translation>Warnungen beim Laden</translation>
    </message>
    <message>
        <source>&amp;Axial</source>
        <translation>&amp;Axial</translation>
    </message>
    <message>
        <source>&amp;Coronal</source>
        <translation>&amp;Koronal</translation>
    </message>
    <message>
        <source>&amp;Sagittal</source>
        <translation>&amp;Sagittal</translation>
    </message>
</context>
<context>
    <name>ves::AboutDialog</name>
    <message>
        <source>Installed in %1.</source>
        <translation>Installiert in %1.</translation>
    </message>
    <message>
        <source>Not installed with this copy of Vesalius (File &amp;gt; Open sample says where it was looked for).</source>
        <translation>Nicht mit dieser Kopie von Vesalius installiert (Datei &amp;gt; Beispiel öffnen sagt, wo danach gesucht wurde).</translation>
    </message>
    <message>
        <source>&lt;p&gt;Illustrative anatomy from segmented CT, for students of anatomy: a real, segmented human body rendered straight from CT data by a GPU ray caster, with an organ tree grouped by body system, labels with leader lines, a focus lens, sessions and a quiz. &lt;code&gt;vesalius-render&lt;/code&gt; renders the same images without a window.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Illustrative Anatomie aus segmentiertem CT, für Studierende der Anatomie: ein echter, segmentierter menschlicher Körper, von einem GPU-Raycaster direkt aus CT-Daten dargestellt, mit einem nach Körpersystemen gegliederten Organbaum, Beschriftungen mit Hinweislinien, einer Fokuslinse, Sitzungen und einem Quiz. &lt;code&gt;vesalius-render&lt;/code&gt; erzeugt dieselben Bilder ohne Fenster.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Sample data&lt;/h3&gt;</source>
        <translation>&lt;h3&gt;Beispieldaten&lt;/h3&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Torso phantom&lt;/b&gt; (File &amp;gt; Open sample &amp;gt; Torso phantom)&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Torso-Phantom&lt;/b&gt; (Datei &amp;gt; Beispiel öffnen &amp;gt; Torso-Phantom)&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Abdominal CT (TotalSegmentator)&lt;/b&gt; (File &amp;gt; Open sample &amp;gt; Abdominal CT). %1&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Abdomen-CT (TotalSegmentator)&lt;/b&gt; (Datei &amp;gt; Beispiel öffnen &amp;gt; Abdomen-CT). %1&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Libraries&lt;/h3&gt;&lt;p&gt;Vesalius is built with these libraries, each under its own licence (Qt&apos;s version is the one running, the others&apos; the one Vesalius was compiled against):&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Bibliotheken&lt;/h3&gt;&lt;p&gt;Vesalius verwendet diese Bibliotheken, jede unter ihrer eigenen Lizenz (bei Qt ist die laufende Version angegeben, bei den anderen die, gegen die Vesalius kompiliert wurde):&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;table cellspacing=&quot;0&quot; cellpadding=&quot;3&quot;&gt;&lt;tr&gt;&lt;th align=&quot;left&quot;&gt;Library&lt;/th&gt;&lt;th align=&quot;left&quot;&gt;Version&lt;/th&gt;&lt;th align=&quot;left&quot;&gt;Licence&lt;/th&gt;&lt;th align=&quot;left&quot;&gt;Home&lt;/th&gt;&lt;/tr&gt;</source>
        <translation>&lt;table cellspacing=&quot;0&quot; cellpadding=&quot;3&quot;&gt;&lt;tr&gt;&lt;th align=&quot;left&quot;&gt;Bibliothek&lt;/th&gt;&lt;th align=&quot;left&quot;&gt;Version&lt;/th&gt;&lt;th align=&quot;left&quot;&gt;Lizenz&lt;/th&gt;&lt;th align=&quot;left&quot;&gt;Website&lt;/th&gt;&lt;/tr&gt;</translation>
    </message>
    <message>
        <source>About Vesalius</source>
        <translation>Über Vesalius</translation>
    </message>
</context>
<context>
    <name>ves::AnatomyTreeModel</name>
    <message>
        <source>Structure</source>
        <translation>Struktur</translation>
    </message>
    <message>
        <source>Not in this scan: the description names it, but the label map has no voxel of it</source>
        <translation>Nicht in diesem Scan: Die Beschreibung nennt die Struktur, aber die Label-Map enthält kein Voxel davon</translation>
    </message>
    <message>
        <source>Unlabelled tissue</source>
        <translation>Nicht segmentiertes Gewebe</translation>
    </message>
    <message>
        <source>Tissue without a label in the segmentation: skin, fat, muscle and bone the label map does not name. Shown faintly (ghosted) as context for the labelled organs.</source>
        <translation>Gewebe ohne Label in der Segmentierung: Haut, Fett, Muskeln und Knochen, die die Label-Map nicht benennt. Blass (abgeblendet) als Kontext für die segmentierten Organe dargestellt.</translation>
    </message>
    <message>
        <source>Ghosted (faint context)</source>
        <translation>Abgeblendet (blasser Kontext)</translation>
    </message>
    <message>
        <source>Hidden</source>
        <translation>Ausgeblendet</translation>
    </message>
    <message>
        <source>Visible</source>
        <translation>Sichtbar</translation>
    </message>
</context>
<context>
    <name>ves::CutPanel</name>
    <message>
        <source>Cut plane</source>
        <translation>Schnittebene</translation>
    </message>
    <message>
        <source>&amp;Cut the body open</source>
        <translation>Körper &amp;aufschneiden</translation>
    </message>
    <message>
        <source>Removes everything on one side of a slice plane; the cut face shows the CT</source>
        <translation>Entfernt alles auf einer Seite einer Schnittebene; die Schnittfläche zeigt das CT</translation>
    </message>
    <message>
        <source>Axial (across the body)</source>
        <translation>Axial (quer durch den Körper)</translation>
    </message>
    <message>
        <source>Coronal (front to back)</source>
        <translation>Koronal (von vorn nach hinten)</translation>
    </message>
    <message>
        <source>Sagittal (left to right)</source>
        <translation>Sagittal (von links nach rechts)</translation>
    </message>
    <message>
        <source>The slice plane to cut along</source>
        <translation>Die Ebene, entlang der geschnitten wird</translation>
    </message>
    <message>
        <source>&amp;Plane:</source>
        <translation>&amp;Ebene:</translation>
    </message>
    <message>
        <source>Where the plane lies, one voxel a step (mm along the plane&apos;s world axis, RAS)</source>
        <translation>Wo die Ebene liegt, ein Voxel pro Schritt (mm entlang der Weltachse der Ebene, RAS)</translation>
    </message>
    <message>
        <source>Position:</source>
        <translation>Position:</translation>
    </message>
    <message>
        <source>The side facing the camera</source>
        <translation>Die Seite zur Kamera</translation>
    </message>
    <message>
        <source>Superior / anterior / right side</source>
        <translation>Obere / vordere / rechte Seite</translation>
    </message>
    <message>
        <source>Inferior / posterior / left side</source>
        <translation>Untere / hintere / linke Seite</translation>
    </message>
    <message>
        <source>Which half goes: the one towards the camera (orbit to open the body from elsewhere), or always the same one (flip)</source>
        <translation>Welche Hälfte entfernt wird: die zur Kamera hin (die Ansicht drehen, um den Körper von anderswo zu öffnen) oder immer dieselbe (umschaltbar)</translation>
    </message>
    <message>
        <source>&amp;Remove:</source>
        <translation>Ent&amp;fernen:</translation>
    </message>
    <message>
        <source>Cut faces</source>
        <translation>Schnittflächen</translation>
    </message>
    <message>
        <source>CT grey values</source>
        <translation>CT-Grauwerte</translation>
    </message>
    <message>
        <source>Structure colours</source>
        <translation>Strukturfarben</translation>
    </message>
    <message>
        <source>What the cut faces show: the CT under the window, or the colours of the structures cut (CT grey where none is shown)</source>
        <translation>Was die Schnittflächen zeigen: das CT im gewählten Fenster oder die Farben der angeschnittenen Strukturen (CT-Grau, wo keine gezeigt wird)</translation>
    </message>
    <message>
        <source>&amp;Show:</source>
        <translation>&amp;Zeigen:</translation>
    </message>
    <message>
        <source>Soft tissue (W400 L40)</source>
        <translation>Weichteile (W400 L40)</translation>
    </message>
    <message>
        <source>Lung (W1500 L-600)</source>
        <translation>Lunge (W1500 L-600)</translation>
    </message>
    <message>
        <source>Bone (W1800 L400)</source>
        <translation>Knochen (W1800 L400)</translation>
    </message>
    <message>
        <source>The CT window of the cut faces (width and level in HU)</source>
        <translation>Das CT-Fenster der Schnittflächen (Breite und Lage in HU)</translation>
    </message>
    <message>
        <source>&amp;Window:</source>
        <translation>Fen&amp;ster:</translation>
    </message>
    <message>
        <source>Crop box</source>
        <translation>Quader-Ausschnitt</translation>
    </message>
    <message>
        <source>&amp;Keep only a box</source>
        <translation>Nur &amp;Quader behalten</translation>
    </message>
    <message>
        <source>Removes everything outside a box; its faces show the CT like cuts</source>
        <translation>Entfernt alles außerhalb eines Quaders; seine Flächen zeigen das CT wie Schnittflächen</translation>
    </message>
    <message>
        <source>Right from:</source>
        <translation>Rechts ab:</translation>
    </message>
    <message>
        <source>Right to:</source>
        <translation>Rechts bis:</translation>
    </message>
    <message>
        <source>Anterior from:</source>
        <translation>Anterior ab:</translation>
    </message>
    <message>
        <source>Anterior to:</source>
        <translation>Anterior bis:</translation>
    </message>
    <message>
        <source>Superior from:</source>
        <translation>Superior ab:</translation>
    </message>
    <message>
        <source>Superior to:</source>
        <translation>Superior bis:</translation>
    </message>
    <message>
        <source>A face of the crop box, in whole mm along world %1 (RAS)</source>
        <translation>Eine Fläche des Quaders, in ganzen mm entlang der Weltachse %1 (RAS)</translation>
    </message>
</context>
<context>
    <name>ves::LessonPanel</name>
    <message>
        <source>Choose a lesson: its steps guide you through the body, with the view set for each.</source>
        <translation>Wähle eine Lektion: Ihre Schritte führen dich durch den Körper und stellen jeweils die Ansicht ein.</translation>
    </message>
    <message>
        <source>&amp;Open...</source>
        <translation>Ö&amp;ffnen...</translation>
    </message>
    <message>
        <source>Open a lesson file (.json) that a teacher wrote</source>
        <translation>Eine Lektionsdatei (.json) öffnen, die eine Lehrkraft geschrieben hat</translation>
    </message>
    <message>
        <source>Open lesson</source>
        <translation>Lektion öffnen</translation>
    </message>
    <message>
        <source>Lessons (*.json)</source>
        <translation>Lektionen (*.json)</translation>
    </message>
    <message>
        <source>Save &amp;as...</source>
        <translation>Speichern &amp;unter...</translation>
    </message>
    <message>
        <source>Save the lesson shown as a file, to share it or open it later</source>
        <translation>Die angezeigte Lektion als Datei speichern, um sie weiterzugeben oder später zu öffnen</translation>
    </message>
    <message>
        <source>Save lesson</source>
        <translation>Lektion speichern</translation>
    </message>
    <message>
        <source>Click an underlined name to select that structure in the view and the tree.</source>
        <translation>Klicke auf einen unterstrichenen Namen, um die Struktur in der Ansicht und im Baum auszuwählen.</translation>
    </message>
    <message>
        <source>Show &amp;answer</source>
        <translation>Lösun&amp;g zeigen</translation>
    </message>
    <message>
        <source>Give up and see the answer selected in the view.</source>
        <translation>Aufgeben und die Antwort in der Ansicht ausgewählt sehen.</translation>
    </message>
    <message>
        <source>&lt; &amp;Back</source>
        <translation>&lt; &amp;Zurück</translation>
    </message>
    <message>
        <source>The step before (Alt+B)</source>
        <translation>Der vorige Schritt (Alt+Z)</translation>
    </message>
    <message>
        <source>&amp;Next &gt;</source>
        <translation>&amp;Weiter &gt;</translation>
    </message>
    <message>
        <source>The next step (Alt+N)</source>
        <translation>Der nächste Schritt (Alt+W)</translation>
    </message>
    <message>
        <source>&amp;Write a lesson</source>
        <translation>Lektion &amp;schreiben</translation>
    </message>
    <message>
        <source>Make your own lesson: set up the view, write what the student should read, then Record step. Repeat for every step, then Save as...</source>
        <translation>Erstelle deine eigene Lektion: Richte die Ansicht ein, schreibe, was die Lernenden lesen sollen, dann Schritt aufnehmen. Wiederhole das für jeden Schritt, dann Speichern unter...</translation>
    </message>
    <message>
        <source>My lesson</source>
        <translation>Meine Lektion</translation>
    </message>
    <message>
        <source>The title of your lesson, as the list of lessons shows it</source>
        <translation>Der Titel deiner Lektion, wie ihn die Lektionsliste zeigt</translation>
    </message>
    <message>
        <source>The heading of the step</source>
        <translation>Die Überschrift des Schritts</translation>
    </message>
    <message>
        <source>What the student reads. Write [[Liver]] to link a structure.</source>
        <translation>Was die Lernenden lesen. Schreibe [[Leber]], um eine Struktur zu verlinken.</translation>
    </message>
    <message>
        <source>What the student reads beside the view. A name in double brackets, [[Liver]], becomes a link that selects it; [[Liver|the liver]] shows other words.</source>
        <translation>Was die Lernenden neben der Ansicht lesen. Ein Name in doppelten eckigen Klammern, [[Leber]], wird zu einem Link, der die Struktur auswählt; [[Leber|die Leber]] zeigt andere Wörter an.</translation>
    </message>
    <message>
        <source>optional, e.g. Click the organ that stores bile.</source>
        <translation>optional, z. B. Klicke auf das Organ, das die Galle speichert.</translation>
    </message>
    <message>
        <source>A question the student answers by clicking a structure in the view (optional)</source>
        <translation>Eine Frage, die die Lernenden durch Klick auf eine Struktur in der Ansicht beantworten (optional)</translation>
    </message>
    <message>
        <source>structure name, e.g. Gallbladder</source>
        <translation>Name der Struktur, z. B. Gallenblase</translation>
    </message>
    <message>
        <source>The structure (or body system) that answers the question</source>
        <translation>Die Struktur (oder das Körpersystem), die die Frage beantwortet</translation>
    </message>
    <message>
        <source>&amp;Lesson title:</source>
        <translation>Lektions&amp;titel:</translation>
    </message>
    <message>
        <source>Step &amp;heading:</source>
        <translation>Ü&amp;berschrift:</translation>
    </message>
    <message>
        <source>Step &amp;text:</source>
        <translation>Te&amp;xt:</translation>
    </message>
    <message>
        <source>&amp;Question:</source>
        <translation>F&amp;rage:</translation>
    </message>
    <message>
        <source>A&amp;nswer:</source>
        <translation>&amp;Antwort:</translation>
    </message>
    <message>
        <source>&amp;Record step</source>
        <translation>Schritt auf&amp;nehmen</translation>
    </message>
    <message>
        <source>Add the view as it is now (camera, shown and hidden structures, selection, lens, cuts, slices) as a new step after this one, with the text above</source>
        <translation>Die Ansicht, wie sie jetzt ist (Kamera, ein- und ausgeblendete Strukturen, Auswahl, Linse, Aufschneiden, Schnitte), mit dem Text oben als neuen Schritt nach diesem hinzufügen</translation>
    </message>
    <message>
        <source>Re&amp;place step</source>
        <translation>&amp;Ersetzen</translation>
    </message>
    <message>
        <source>Replace this step of your lesson with the view as it is now and the text above</source>
        <translation>Diesen Schritt deiner Lektion durch die Ansicht, wie sie jetzt ist, und den Text oben ersetzen</translation>
    </message>
    <message>
        <source>&amp;Delete step</source>
        <translation>&amp;Löschen</translation>
    </message>
    <message>
        <source>Remove this step from your lesson</source>
        <translation>Diesen Schritt aus deiner Lektion entfernen</translation>
    </message>
    <message>
        <source>Choose a lesson...</source>
        <translation>Lektion wählen...</translation>
    </message>
    <message>
        <source>%1 (yours)</source>
        <translation>%1 (deine)</translation>
    </message>
    <message>
        <source>Choose a lesson above. Each step sets the view and tells you what you see.</source>
        <translation>Wähle oben eine Lektion. Jeder Schritt stellt die Ansicht ein und erklärt dir, was du siehst.</translation>
    </message>
    <message>
        <source>Step %1 of %2</source>
        <translation>Schritt %1 von %2</translation>
    </message>
    <message>
        <source>Question: %1</source>
        <translation>Frage: %1</translation>
    </message>
    <message>
        <source>Click your answer in the view.</source>
        <translation>Klicke deine Antwort in der Ansicht an.</translation>
    </message>
    <message>
        <source>Right: %1.</source>
        <translation>Richtig: %1.</translation>
    </message>
    <message>
        <source>Nothing there. Click a structure, or press Show answer.</source>
        <translation>Dort ist nichts. Klicke auf eine Struktur oder drücke Lösung zeigen.</translation>
    </message>
    <message>
        <source>That is the %1. Try again, or press Show answer.</source>
        <translation>Das ist: %1. Versuch es noch einmal oder drücke Lösung zeigen.</translation>
    </message>
    <message>
        <source>The answer: %1.</source>
        <translation>Die Antwort: %1.</translation>
    </message>
    <message>
        <source>(No text yet.)</source>
        <translation>(Noch kein Text.)</translation>
    </message>
    <message>
        <source>Could not open the lesson: %1</source>
        <translation>Die Lektion konnte nicht geöffnet werden: %1</translation>
    </message>
    <message>
        <source>Choose or record a lesson first.</source>
        <translation>Wähle zuerst eine Lektion oder nimm eine auf.</translation>
    </message>
    <message>
        <source>Saved %1.</source>
        <translation>%1 gespeichert.</translation>
    </message>
    <message>
        <source>Could not save the lesson: %1</source>
        <translation>Die Lektion konnte nicht gespeichert werden: %1</translation>
    </message>
</context>
<context>
    <name>ves::MainWindow</name>
    <message>
        <source>Torso phantom</source>
        <translation>Torso-Phantom</translation>
    </message>
    <message>
        <source>Vesalius</source>
        <translation>Vesalius</translation>
    </message>
    <message>
        <source>Rendering</source>
        <translation>Darstellung</translation>
    </message>
    <message>
        <source>Quiz</source>
        <translation>Quiz</translation>
    </message>
    <message>
        <source>Remembered quiz progress ignored: %1</source>
        <translation>Gespeicherter Quiz-Fortschritt ignoriert: %1</translation>
    </message>
    <message>
        <source>Cuts</source>
        <translation>Aufschneiden</translation>
    </message>
    <message>
        <source>C&amp;uts</source>
        <translation>Aufsch&amp;neiden</translation>
    </message>
    <message>
        <source>Ctrl+Shift+X</source>
        <translation>Ctrl+Shift+X</translation>
    </message>
    <message>
        <source>Cut the body open along a slice plane or crop it to a box (Ctrl+Shift+X)</source>
        <translation>Den Körper entlang einer Schnittebene aufschneiden oder auf einen Quader zuschneiden (Strg+Umschalt+X)</translation>
    </message>
    <message>
        <source>&amp;Rendering settings</source>
        <translation>&amp;Darstellungseinstellungen</translation>
    </message>
    <message>
        <source>Ctrl+R</source>
        <translation>Ctrl+R</translation>
    </message>
    <message>
        <source>Shading, composition, importance weights and quality (Ctrl+R)</source>
        <translation>Schattierung, Komposition, Wichtigkeitsgewichte und Qualität (Strg+R)</translation>
    </message>
    <message>
        <source>&amp;Quiz</source>
        <translation>&amp;Quiz</translation>
    </message>
    <message>
        <source>Ctrl+K</source>
        <translation>Ctrl+K</translation>
    </message>
    <message>
        <source>Test yourself: name the highlighted structure, or find a named one (Ctrl+K)</source>
        <translation>Teste dich selbst: Benenne die hervorgehobene Struktur oder finde eine genannte (Strg+K)</translation>
    </message>
    <message>
        <source>Rendering failed</source>
        <translation>Darstellung fehlgeschlagen</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;i&gt;Select a structure to read about it.&lt;/i&gt;&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;i&gt;Wähle eine Struktur aus, um etwas über sie zu lesen.&lt;/i&gt;&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Vesalius - %1</source>
        <translation>Vesalius - %1</translation>
    </message>
    <message>
        <source>Still loading</source>
        <translation>Lädt noch</translation>
    </message>
    <message>
        <source>Another data set is being loaded; wait until it is done.</source>
        <translation>Ein anderer Datensatz wird gerade geladen; warte, bis er fertig ist.</translation>
    </message>
    <message>
        <source>Loading %1...</source>
        <translation>%1 wird geladen...</translation>
    </message>
    <message>
        <source>Loading failed</source>
        <translation>Laden fehlgeschlagen</translation>
    </message>
    <message>
        <source>Could not open the data</source>
        <translation>Die Daten konnten nicht geöffnet werden</translation>
    </message>
    <message>
        <source>

The current data set is still open.</source>
        <translation>

Der aktuelle Datensatz bleibt geöffnet.</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>%1 geöffnet</translation>
    </message>
    <message>
        <source>Warnings while loading</source>
        <translation>Warnungen beim Laden</translation>
    </message>
    <message>
        <source>Remembered render settings ignored: %1</source>
        <translation>Gespeicherte Darstellungseinstellungen ignoriert: %1</translation>
    </message>
    <message>
        <source>Saved session %1</source>
        <translation>Sitzung %1 gespeichert</translation>
    </message>
    <message>
        <source>Could not save the session</source>
        <translation>Die Sitzung konnte nicht gespeichert werden</translation>
    </message>
    <message>
        <source>Opened session %1</source>
        <translation>Sitzung %1 geöffnet</translation>
    </message>
    <message>
        <source>Warnings in the session</source>
        <translation>Warnungen in der Sitzung</translation>
    </message>
    <message>
        <source>Could not open the session</source>
        <translation>Die Sitzung konnte nicht geöffnet werden</translation>
    </message>
    <message>
        <source>

Nothing was changed.</source>
        <translation>

Es wurde nichts geändert.</translation>
    </message>
    <message>
        <source>Tick to show, untick to hide; right-click for ghosting, importance, colour and opacity</source>
        <translation>Anhaken zum Einblenden, abhaken zum Ausblenden; Rechtsklick für Abblenden, Wichtigkeit, Farbe und Deckkraft</translation>
    </message>
    <message>
        <source>Search structures (name, synonym, Latin...)</source>
        <translation>Strukturen suchen (Name, Synonym, Latein...)</translation>
    </message>
    <message>
        <source>Filter the tree by caption, synonym or localized name (Ctrl+F)</source>
        <translation>Den Baum nach Beschriftung, Synonym oder übersetztem Namen filtern (Strg+F)</translation>
    </message>
    <message>
        <source>&amp;Show</source>
        <translation>&amp;Zeigen</translation>
    </message>
    <message>
        <source>Show the selected structure or system (S)</source>
        <translation>Die ausgewählte Struktur oder das System zeigen (S)</translation>
    </message>
    <message>
        <source>&amp;Hide</source>
        <translation>A&amp;usblenden</translation>
    </message>
    <message>
        <source>Hide the selected structure or system (H)</source>
        <translation>Die ausgewählte Struktur oder das System ausblenden (H)</translation>
    </message>
    <message>
        <source>Hide &amp;others</source>
        <translation>&amp;Nur diese</translation>
    </message>
    <message>
        <source>Show only the selected structure or system (O)</source>
        <translation>Nur die ausgewählte Struktur oder das System zeigen (O)</translation>
    </message>
    <message>
        <source>Show &amp;all</source>
        <translation>A&amp;lle zeigen</translation>
    </message>
    <message>
        <source>Show every structure (A)</source>
        <translation>Alle Strukturen zeigen (A)</translation>
    </message>
    <message>
        <source>Peel the body from the outside in: skin, fat, muscles, skeleton, then the organs, each layer ghosted before it goes</source>
        <translation>Den Körper von außen nach innen schälen: Haut, Fett, Muskeln, Skelett, dann die Organe; jede Schicht wird abgeblendet, bevor sie verschwindet</translation>
    </message>
    <message>
        <source>Skeleton removed</source>
        <translation>Skelett entfernt</translation>
    </message>
    <message>
        <source>&amp;Peel:</source>
        <translation>&amp;Schälen:</translation>
    </message>
    <message>
        <source>Anatomy</source>
        <translation>Anatomie</translation>
    </message>
    <message>
        <source>Nothing of this is in the scan to show.</source>
        <translation>Davon ist im Scan nichts zu sehen.</translation>
    </message>
    <message>
        <source>&amp;Visible</source>
        <translation>&amp;Sichtbar</translation>
    </message>
    <message>
        <source>&amp;Ghosted</source>
        <translation>A&amp;bgeblendet</translation>
    </message>
    <message>
        <source>&amp;Hidden</source>
        <translation>&amp;Ausgeblendet</translation>
    </message>
    <message>
        <source>Show &amp;me (F)</source>
        <translation>&amp;Fokussieren (F)</translation>
    </message>
    <message>
        <source>&amp;Importance...</source>
        <translation>&amp;Wichtigkeit...</translation>
    </message>
    <message>
        <source>&amp;Colour...</source>
        <translation>Fa&amp;rbe...</translation>
    </message>
    <message>
        <source>O&amp;pacity...</source>
        <translation>&amp;Deckkraft...</translation>
    </message>
    <message>
        <source>Importance</source>
        <translation>Wichtigkeit</translation>
    </message>
    <message>
        <source>Importance (used by importance-aware composition and the lens, 0..1000):</source>
        <translation>Wichtigkeit (für die wichtigkeitsbasierte Komposition und die Linse, 0..1000):</translation>
    </message>
    <message>
        <source>Colour</source>
        <translation>Farbe</translation>
    </message>
    <message>
        <source>Opacity</source>
        <translation>Deckkraft</translation>
    </message>
    <message>
        <source>Opacity per millimetre of path (0..1):</source>
        <translation>Deckkraft pro Millimeter Weg (0..1):</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;i&gt;Quiz running: the names come back afterwards.&lt;/i&gt;&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;i&gt;Quiz läuft: Die Namen erscheinen danach wieder.&lt;/i&gt;&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Also: %1</source>
        <translation>Auch: %1</translation>
    </message>
    <message>
        <source>Open &amp;sample</source>
        <translation>Beis&amp;piel öffnen</translation>
    </message>
    <message>
        <source>A procedural torso built into Vesalius: skin, muscle, skeleton and the main organs</source>
        <translation>Ein in Vesalius eingebauter, prozedural erzeugter Torso: Haut, Muskeln, Skelett und die wichtigsten Organe</translation>
    </message>
    <message>
        <source>TotalSegmentator&apos;s example abdominal CT, 3 mm voxels, with 58 labelled structures (CC BY 4.0; Help &gt; About Vesalius has the attribution)</source>
        <translation>Das Beispiel-Abdomen-CT von TotalSegmentator, 3-mm-Voxel, mit 58 segmentierten Strukturen (CC BY 4.0; die Quellenangabe steht unter Hilfe &gt; Über Vesalius)</translation>
    </message>
    <message>
        <source>Sample not available</source>
        <translation>Beispiel nicht verfügbar</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;About Vesalius</source>
        <translation>Ü&amp;ber Vesalius</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>Über &amp;Qt</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <source>Ctrl+Z</source>
        <translation>Ctrl+Z</translation>
    </message>
    <message>
        <source>Undo the last change of what is shown, ghosted or hidden (Ctrl+Z)</source>
        <translation>Die letzte Änderung daran rückgängig machen, was eingeblendet, abgeblendet oder ausgeblendet ist (Strg+Z)</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederholen</translation>
    </message>
    <message>
        <source>Ctrl+Shift+Z</source>
        <translation>Ctrl+Shift+Z</translation>
    </message>
    <message>
        <source>Redo what Undo took back (Ctrl+Shift+Z)</source>
        <translation>Wiederherstellen, was Rückgängig zurückgenommen hat (Strg+Umschalt+Z)</translation>
    </message>
    <message>
        <source>Undone (Ctrl+Shift+Z redoes it)</source>
        <translation>Rückgängig gemacht (Strg+Umschalt+Z stellt es wieder her)</translation>
    </message>
    <message>
        <source>Whole body</source>
        <translation>Ganzer Körper</translation>
    </message>
    <message>
        <source>Skin</source>
        <translation>Haut</translation>
    </message>
    <message>
        <source>Fat</source>
        <translation>Fett</translation>
    </message>
    <message>
        <source>Muscles</source>
        <translation>Muskeln</translation>
    </message>
    <message>
        <source>Skeleton</source>
        <translation>Skelett</translation>
    </message>
    <message>
        <source>Organs</source>
        <translation>Organe</translation>
    </message>
    <message>
        <source>%1 ghosted</source>
        <translation>%1 abgeblendet</translation>
    </message>
    <message>
        <source>%1 removed</source>
        <translation>%1 entfernt</translation>
    </message>
    <message>
        <source>Hid %1 (Ctrl+Z brings it back)</source>
        <translation>%1 ausgeblendet (Strg+Z holt es zurück)</translation>
    </message>
    <message>
        <source>Lessons</source>
        <translation>Lektionen</translation>
    </message>
    <message>
        <source>L&amp;essons</source>
        <translation>L&amp;ektionen</translation>
    </message>
    <message>
        <source>Ctrl+Shift+L</source>
        <translation>Ctrl+Shift+L</translation>
    </message>
    <message>
        <source>Follow a lesson step by step, or write your own (Ctrl+Shift+L)</source>
        <translation>Einer Lektion Schritt für Schritt folgen oder eine eigene schreiben (Strg+Umschalt+L)</translation>
    </message>
    <message>
        <source>Could not show the lesson step</source>
        <translation>Der Lektionsschritt konnte nicht gezeigt werden</translation>
    </message>
    <message>
        <source>Pins</source>
        <translation>Stecknadeln</translation>
    </message>
    <message>
        <source>&amp;Pins</source>
        <translation>S&amp;tecknadeln</translation>
    </message>
    <message>
        <source>Ctrl+Shift+P</source>
        <translation>Ctrl+Shift+P</translation>
    </message>
    <message>
        <source>Your numbered pins with their notes; Shift + click places one (Ctrl+Shift+P)</source>
        <translation>Deine nummerierten Stecknadeln mit ihren Notizen; Umschalt + Klick setzt eine (Strg+Umschalt+P)</translation>
    </message>
    <message>
        <source>%1 pins is the most; remove one in the Pins dock first.</source>
        <translation>Mehr als %1 Stecknadeln gehen nicht; entferne zuerst eine im Bereich Stecknadeln.</translation>
    </message>
    <message>
        <source>No surface there: Shift + click on the body to place a pin.</source>
        <translation>Dort ist keine Oberfläche: Umschalt + Klick auf den Körper setzt eine Stecknadel.</translation>
    </message>
    <message>
        <source>Pin %1 placed: type its note in the Pins dock.</source>
        <translation>Stecknadel %1 gesetzt: Schreibe ihre Notiz im Bereich Stecknadeln.</translation>
    </message>
    <message>
        <source>Pin %1 placed on the %2: type its note in the Pins dock.</source>
        <translation>Stecknadel %1 gesetzt (%2): Schreibe ihre Notiz im Bereich Stecknadeln.</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not in this data set.</source>
        <translation>„%1“ ist nicht in diesem Datensatz.</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;Open data set...</source>
        <translation>&amp;Datensatz öffnen...</translation>
    </message>
    <message>
        <source>Open a CT (file or DICOM folder) with its label map and description</source>
        <translation>Ein CT (Datei oder DICOM-Ordner) mit seiner Label-Map und Beschreibung öffnen</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <source>Open &amp;session...</source>
        <translation>&amp;Sitzung öffnen...</translation>
    </message>
    <message>
        <source>Ctrl+Shift+O</source>
        <translation>Ctrl+Shift+O</translation>
    </message>
    <message>
        <source>Open session</source>
        <translation>Sitzung öffnen</translation>
    </message>
    <message>
        <source>Sessions (*.json)</source>
        <translation>Sitzungen (*.json)</translation>
    </message>
    <message>
        <source>Save session &amp;as...</source>
        <translation>Sitzung speichern &amp;unter...</translation>
    </message>
    <message>
        <source>Save session</source>
        <translation>Sitzung speichern</translation>
    </message>
    <message>
        <source>&amp;Export image...</source>
        <translation>Bild &amp;exportieren...</translation>
    </message>
    <message>
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <source>View size</source>
        <translation>Größe der Ansicht</translation>
    </message>
    <message>
        <source>Export image</source>
        <translation>Bild exportieren</translation>
    </message>
    <message>
        <source>Size:</source>
        <translation>Größe:</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>PNG-Bilder (*.png)</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>Export fehlgeschlagen</translation>
    </message>
    <message>
        <source>Could not write %1.</source>
        <translation>%1 konnte nicht geschrieben werden.</translation>
    </message>
    <message>
        <source>Saved %1 (%2 x %3)</source>
        <translation>%1 gespeichert (%2 x %3)</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>View</source>
        <translation>Ansicht</translation>
    </message>
    <message>
        <source>&amp;Front</source>
        <translation>Von &amp;vorn</translation>
    </message>
    <message>
        <source>&amp;Back</source>
        <translation>Von &amp;hinten</translation>
    </message>
    <message>
        <source>&amp;Left side</source>
        <translation>Von &amp;links</translation>
    </message>
    <message>
        <source>&amp;Right side</source>
        <translation>Von &amp;rechts</translation>
    </message>
    <message>
        <source>&amp;Top</source>
        <translation>Von &amp;oben</translation>
    </message>
    <message>
        <source>B&amp;ottom</source>
        <translation>Von &amp;unten</translation>
    </message>
    <message>
        <source>Look at the body from this side (%1)</source>
        <translation>Den Körper von dieser Seite betrachten (%1)</translation>
    </message>
    <message>
        <source>Reset &amp;view</source>
        <translation>Ansicht &amp;zurücksetzen</translation>
    </message>
    <message>
        <source>Home</source>
        <translation>Home</translation>
    </message>
    <message>
        <source>Back to the front view, centred (Home)</source>
        <translation>Zurück zur Vorderansicht, zentriert (Pos1)</translation>
    </message>
    <message>
        <source>Focus &amp;lens</source>
        <translation>&amp;Fokuslinse</translation>
    </message>
    <message>
        <source>Ctrl+L</source>
        <translation>Ctrl+L</translation>
    </message>
    <message>
        <source>A lens that shows important structures through what covers them; drag inside to move it, drag its rim or Ctrl+wheel to resize (Ctrl+L)</source>
        <translation>Eine Linse, die wichtige Strukturen durch das Verdeckende hindurch zeigt; innen ziehen verschiebt sie, am Rand ziehen oder Strg+Mausrad ändert die Größe (Strg+L)</translation>
    </message>
    <message>
        <source>&amp;Labels</source>
        <translation>&amp;Beschriftungen</translation>
    </message>
    <message>
        <source>Ctrl+T</source>
        <translation>Ctrl+T</translation>
    </message>
    <message>
        <source>Show names with leader lines (Ctrl+T)</source>
        <translation>Namen mit Hinweislinien zeigen (Strg+T)</translation>
    </message>
    <message>
        <source>Caption &amp;language</source>
        <translation>Beschriftungs&amp;sprache</translation>
    </message>
    <message>
        <source>Show &amp;absent structures</source>
        <translation>Fehlende Strukturen &amp;anzeigen</translation>
    </message>
    <message>
        <source>Also list, greyed out, the structures the description names but this scan does not contain (e.g. the brain in an abdominal CT)</source>
        <translation>Auch die Strukturen ausgegraut auflisten, die die Beschreibung nennt, die dieser Scan aber nicht enthält (z. B. das Gehirn in einem Abdomen-CT)</translation>
    </message>
    <message>
        <source>English (default)</source>
        <translation>Englisch (Standard)</translation>
    </message>
    <message>
        <source>Latin</source>
        <translation>Latein</translation>
    </message>
    <message>
        <source>Swedish (Svenska)</source>
        <translation>Schwedisch (Svenska)</translation>
    </message>
    <message>
        <source>German (Deutsch)</source>
        <translation>Deutsch</translation>
    </message>
    <message>
        <source>La&amp;yout</source>
        <translation>La&amp;yout</translation>
    </message>
    <message>
        <source>S&amp;lices</source>
        <translation>Schn&amp;itte</translation>
    </message>
    <message>
        <source>Slices</source>
        <translation>Schnitte</translation>
    </message>
    <message>
        <source>&amp;3D only</source>
        <translation>Nur &amp;3D</translation>
    </message>
    <message>
        <source>The 3D view alone</source>
        <translation>Nur die 3D-Ansicht</translation>
    </message>
    <message>
        <source>&amp;Four-up</source>
        <translation>&amp;Vierfach</translation>
    </message>
    <message>
        <source>The 3D view with the axial, coronal and sagittal slices</source>
        <translation>Die 3D-Ansicht mit dem axialen, koronalen und sagittalen Schnitt</translation>
    </message>
    <message>
        <source>%1 slice large</source>
        <translation>%1er Schnitt groß</translation>
    </message>
    <message>
        <source>One slice filling the view</source>
        <translation>Ein Schnitt füllt die Ansicht</translation>
    </message>
    <message>
        <source>One slice</source>
        <translation>Ein Schnitt</translation>
    </message>
    <message>
        <source>One slice filling the view: axial, coronal or sagittal</source>
        <translation>Ein Schnitt füllt die Ansicht: axial, koronal oder sagittal</translation>
    </message>
    <message>
        <source>&amp;Soft tissue (W 400, L 40)</source>
        <translation>&amp;Weichteile (W 400, L 40)</translation>
    </message>
    <message>
        <source>L&amp;ung (W 1500, L -600)</source>
        <translation>L&amp;unge (W 1500, L -600)</translation>
    </message>
    <message>
        <source>&amp;Bone (W 1800, L 400)</source>
        <translation>&amp;Knochen (W 1800, L 400)</translation>
    </message>
    <message>
        <source>&amp;Window</source>
        <translation>&amp;Fenster</translation>
    </message>
    <message>
        <source>CT window for the slices; drag with the right button in a slice for any other</source>
        <translation>CT-Fenster für die Schnitte; für jedes andere mit der rechten Maustaste in einem Schnitt ziehen</translation>
    </message>
    <message>
        <source>&amp;Filled</source>
        <translation>&amp;Gefüllt</translation>
    </message>
    <message>
        <source>&amp;Outlines</source>
        <translation>&amp;Konturen</translation>
    </message>
    <message>
        <source>O&amp;ff</source>
        <translation>&amp;Aus</translation>
    </message>
    <message>
        <source>&amp;Structures</source>
        <translation>&amp;Strukturen</translation>
    </message>
    <message>
        <source>How the segmented structures are drawn over the CT in the slices</source>
        <translation>Wie die segmentierten Strukturen in den Schnitten über das CT gezeichnet werden</translation>
    </message>
    <message>
        <source>&amp;Labels with leader lines</source>
        <translation>&amp;Beschriftungen mit Hinweislinien</translation>
    </message>
    <message>
        <source>Name the structures of every slice with labels around the body (one view: its right-click menu)</source>
        <translation>Die Strukturen jedes Schnitts mit Beschriftungen rund um den Körper benennen (einzelne Ansicht: über ihr Kontextmenü)</translation>
    </message>
    <message>
        <source>Slice &amp;planes in 3D</source>
        <translation>Schnitt&amp;ebenen in 3D</translation>
    </message>
    <message>
        <source>Outline the three slice planes in the 3D view</source>
        <translation>Die drei Schnittebenen in der 3D-Ansicht umranden</translation>
    </message>
    <message>
        <source>Window</source>
        <translation>Fenster</translation>
    </message>
    <message>
        <source>CT window of the slices (right-drag in a slice: any window)</source>
        <translation>CT-Fenster der Schnitte (mit rechter Maustaste in einem Schnitt ziehen: beliebiges Fenster)</translation>
    </message>
    <message>
        <source>Structures</source>
        <translation>Strukturen</translation>
    </message>
    <message>
        <source>Structures in the slices: filled, outlines or off</source>
        <translation>Strukturen in den Schnitten: gefüllt, Konturen oder aus</translation>
    </message>
    <message>
        <source>&amp;Interface language</source>
        <translation>S&amp;prache der Oberfläche</translation>
    </message>
    <message>
        <source>System language (%1)</source>
        <translation>Systemsprache (%1)</translation>
    </message>
    <message>
        <source>Interface language: %1</source>
        <translation>Sprache der Oberfläche: %1</translation>
    </message>
    <message>
        <source>System language</source>
        <translation>Systemsprache</translation>
    </message>
    <message>
        <source>Focus lens: %1 shows through what covers it. Drag inside the lens to move it, its rim to resize it.</source>
        <translation>Fokuslinse: %1 ist durch das Verdeckende hindurch zu sehen. Innen ziehen verschiebt die Linse, am Rand ziehen ändert ihre Größe.</translation>
    </message>
    <message>
        <source>Focus lens: organs and vessels show through skin, muscle and bone. Select a structure (click it or its label) to see it through the organs in front.</source>
        <translation>Fokuslinse: Organe und Gefäße sind durch Haut, Muskeln und Knochen hindurch zu sehen. Wählen Sie eine Struktur (klicken Sie sie oder ihre Beschriftung an), um sie durch die davor liegenden Organe zu sehen.</translation>
    </message>
</context>
<context>
    <name>ves::OpenDatasetDialog</name>
    <message>
        <source>Open data set</source>
        <translation>Datensatz öffnen</translation>
    </message>
    <message>
        <source>Volumes (*.nii *.nii.gz *.hdr *.img *.mha *.mhd *.nrrd *.nhdr *.vti);;All files (*)</source>
        <translation>Volumen (*.nii *.nii.gz *.hdr *.img *.mha *.mhd *.nrrd *.nhdr *.vti);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Volumes (*.nii *.nii.gz *.hdr *.img *.mha *.mhd *.nrrd *.nhdr *.vti *.dcm DICOMDIR);;All files (*)</source>
        <translation>Volumen (*.nii *.nii.gz *.hdr *.img *.mha *.mhd *.nrrd *.nhdr *.vti *.dcm DICOMDIR);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>&amp;CT:</source>
        <translation>&amp;CT:</translation>
    </message>
    <message>
        <source>A CT file, a DICOM folder, slice or DICOMDIR, or a TotalSegmentator folder holding ct.nii.gz</source>
        <translation>Eine CT-Datei, ein DICOM-Ordner, -Schnittbild oder DICOMDIR, oder ein TotalSegmentator-Ordner mit ct.nii.gz</translation>
    </message>
    <message>
        <source>&amp;Label map:</source>
        <translation>&amp;Label-Map:</translation>
    </message>
    <message>
        <source>A label map, or a folder of one-structure masks (optional)</source>
        <translation>Eine Label-Map oder ein Ordner mit Masken für je eine Struktur (optional)</translation>
    </message>
    <message>
        <source>&amp;Names:</source>
        <translation>&amp;Namen:</translation>
    </message>
    <message>
        <source>An anatomy description (.xml) or a TotalSegmentator class list (optional)</source>
        <translation>Eine Anatomiebeschreibung (.xml) oder eine TotalSegmentator-Klassenliste (optional)</translation>
    </message>
    <message>
        <source>Descriptions (*.xml *.tsv *.txt);;All files (*)</source>
        <translation>Beschreibungen (*.xml *.tsv *.txt);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>File...</source>
        <translation>Datei...</translation>
    </message>
    <message>
        <source>Folder...</source>
        <translation>Ordner...</translation>
    </message>
</context>
<context>
    <name>ves::PinPanel</name>
    <message>
        <source>Shift + click a surface in the view to place a numbered pin, then type its note here. Pins are saved with the session and shown in exported images.</source>
        <translation>Umschalt + Klick auf eine Oberfläche in der Ansicht setzt eine nummerierte Stecknadel; schreibe dann hier ihre Notiz. Stecknadeln werden mit der Sitzung gespeichert und in exportierten Bildern gezeigt.</translation>
    </message>
    <message>
        <source>Pin</source>
        <translation>Nadel</translation>
    </message>
    <message>
        <source>On</source>
        <translation>Auf</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>Notiz</translation>
    </message>
    <message>
        <source>Double-click a note to edit it</source>
        <translation>Doppelklick auf eine Notiz, um sie zu bearbeiten</translation>
    </message>
    <message>
        <source>&amp;Remove</source>
        <translation>&amp;Entfernen</translation>
    </message>
    <message>
        <source>Remove the selected pins (Delete)</source>
        <translation>Die ausgewählten Stecknadeln entfernen (Entf)</translation>
    </message>
    <message>
        <source>Remove &amp;all</source>
        <translation>&amp;Alle entfernen</translation>
    </message>
    <message>
        <source>Remove every pin</source>
        <translation>Alle Stecknadeln entfernen</translation>
    </message>
</context>
<context>
    <name>ves::QuizPanel</name>
    <message>
        <source>How many questions the quiz asks. With fewer structures in view, they come up again once every one was asked.</source>
        <translation>Wie viele Fragen das Quiz stellt. Sind weniger Strukturen in der Ansicht, kommen sie erneut dran, sobald jede einmal gefragt wurde.</translation>
    </message>
    <message>
        <source>Names</source>
        <translation>Namen</translation>
    </message>
    <message>
        <source>Clicks</source>
        <translation>Klicks</translation>
    </message>
    <message>
        <source>Mixed</source>
        <translation>Gemischt</translation>
    </message>
    <message>
        <source>Names: a structure is highlighted, pick its name. Clicks: a structure is named, click it in the view. Mixed: both.</source>
        <translation>Namen: Eine Struktur wird hervorgehoben, wähle ihren Namen. Klicks: Eine Struktur wird genannt, klicke sie in der Ansicht an. Gemischt: beides.</translation>
    </message>
    <message>
        <source>3D view</source>
        <translation>3D-Ansicht</translation>
    </message>
    <message>
        <source>Slices</source>
        <translation>Schnitte</translation>
    </message>
    <message>
        <source>3D view and slices</source>
        <translation>3D-Ansicht und Schnitte</translation>
    </message>
    <message>
        <source>Where the questions are asked: in the 3D view, on CT slices through the structure (the slice is shown large), or half of each.</source>
        <translation>Wo die Fragen gestellt werden: in der 3D-Ansicht, auf CT-Schnitten durch die Struktur (der Schnitt wird groß gezeigt) oder je zur Hälfte.</translation>
    </message>
    <message>
        <source>All structures in view</source>
        <translation>Alle Strukturen in der Ansicht</translation>
    </message>
    <message>
        <source>&amp;Open...</source>
        <translation>Ö&amp;ffnen...</translation>
    </message>
    <message>
        <source>Open a question set a teacher wrote: the structures to ask about, and how</source>
        <translation>Einen Fragensatz öffnen, den eine Lehrkraft geschrieben hat: welche Strukturen abgefragt werden und wie</translation>
    </message>
    <message>
        <source>C&amp;lear</source>
        <translation>&amp;Entfernen</translation>
    </message>
    <message>
        <source>Ask about every structure in view again</source>
        <translation>Wieder nach allen Strukturen in der Ansicht fragen</translation>
    </message>
    <message>
        <source>Open question set</source>
        <translation>Fragensatz öffnen</translation>
    </message>
    <message>
        <source>Question sets (*.json)</source>
        <translation>Fragensätze (*.json)</translation>
    </message>
    <message>
        <source>Question set:</source>
        <translation>Fragensatz:</translation>
    </message>
    <message>
        <source>&amp;Questions:</source>
        <translation>Fra&amp;gen:</translation>
    </message>
    <message>
        <source>&amp;Ask for:</source>
        <translation>&amp;Abfrage:</translation>
    </message>
    <message>
        <source>&amp;Where:</source>
        <translation>&amp;Wo:</translation>
    </message>
    <message>
        <source>&amp;Start quiz</source>
        <translation>Quiz &amp;starten</translation>
    </message>
    <message>
        <source>Start a quiz on the structures visible in the view. Labels are hidden while it runs.</source>
        <translation>Ein Quiz über die in der Ansicht sichtbaren Strukturen starten. Solange es läuft, sind die Beschriftungen ausgeblendet.</translation>
    </message>
    <message>
        <source>S&amp;top</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>End the quiz now and review the answers given so far.</source>
        <translation>Das Quiz jetzt beenden und die bisherigen Antworten durchsehen.</translation>
    </message>
    <message>
        <source>Answer with this name (key %1).</source>
        <translation>Mit diesem Namen antworten (Taste %1).</translation>
    </message>
    <message>
        <source>Click the structure in the view.</source>
        <translation>Klicke die Struktur in der Ansicht an.</translation>
    </message>
    <message>
        <source>I don&apos;t &amp;know</source>
        <translation>Weiß &amp;ich nicht</translation>
    </message>
    <message>
        <source>Give up on this question and see the answer (counts as a mistake).</source>
        <translation>Diese Frage aufgeben und die Antwort sehen (zählt als Fehler).</translation>
    </message>
    <message>
        <source>Next question</source>
        <translation>Nächste Frage</translation>
    </message>
    <message>
        <source>Go on to the next question (Enter).</source>
        <translation>Weiter zur nächsten Frage (Enter).</translation>
    </message>
    <message>
        <source>&amp;Forget my progress</source>
        <translation>Fortschritt &amp;vergessen</translation>
    </message>
    <message>
        <source>Start afresh: forget which structures you knew and which you missed</source>
        <translation>Neu anfangen: vergessen, welche Strukturen du wusstest und welche nicht</translation>
    </message>
    <message>
        <source>Your mistakes. Select one to highlight the right structure in the view.</source>
        <translation>Deine Fehler. Wähle einen aus, um die richtige Struktur in der Ansicht hervorzuheben.</translation>
    </message>
    <message>
        <source>Test yourself on the structures in the view.</source>
        <translation>Teste dein Wissen über die Strukturen in der Ansicht.</translation>
    </message>
    <message>
        <source>Structures you miss come back sooner, in this quiz and the next ones.</source>
        <translation>Strukturen, die du nicht weißt, kommen früher wieder dran, in diesem Quiz und in den nächsten.</translation>
    </message>
    <message>
        <source>You have practised 1 structure</source>
        <translation>Du hast 1 Struktur geübt</translation>
    </message>
    <message>
        <source>You have practised %1 structures</source>
        <translation>Du hast %1 Strukturen geübt</translation>
    </message>
    <message>
        <source>none is due for review.</source>
        <translation>keine ist zur Wiederholung fällig.</translation>
    </message>
    <message>
        <source>1 is due for review and asked first.</source>
        <translation>eine ist zur Wiederholung fällig und wird zuerst gefragt.</translation>
    </message>
    <message>
        <source>%1 are due for review and asked first.</source>
        <translation>%1 sind zur Wiederholung fällig und werden zuerst gefragt.</translation>
    </message>
    <message>
        <source>Could not open the question set: %1</source>
        <translation>Der Fragensatz konnte nicht geöffnet werden: %1</translation>
    </message>
    <message>
        <source>None of the structures of &quot;%1&quot; is in this data set.</source>
        <translation>Keine der Strukturen von „%1“ ist in diesem Datensatz.</translation>
    </message>
    <message>
        <source>There is no labelled structure large enough on a slice to ask about. Show some structures and start again.</source>
        <translation>Keine segmentierte Struktur ist auf einem Schnitt groß genug, um danach zu fragen. Blende einige Strukturen ein und starte neu.</translation>
    </message>
    <message>
        <source>There is no labelled structure in the view to ask about. Show some structures and start again.</source>
        <translation>In der Ansicht ist keine segmentierte Struktur, nach der gefragt werden kann. Blende einige Strukturen ein und starte neu.</translation>
    </message>
    <message>
        <source>Not in this data set, so not asked: %1.</source>
        <translation>Nicht in diesem Datensatz, daher nicht gefragt: %1.</translation>
    </message>
    <message>
        <source>Question %1 of %2</source>
        <translation>Frage %1 von %2</translation>
    </message>
    <message>
        <source>axial</source>
        <translation>axialen</translation>
    </message>
    <message>
        <source>coronal</source>
        <translation>koronalen</translation>
    </message>
    <message>
        <source>sagittal</source>
        <translation>sagittalen</translation>
    </message>
    <message>
        <source>What is the structure outlined in this %1 slice?</source>
        <translation>Welche Struktur ist in diesem %1 Schnitt umrandet?</translation>
    </message>
    <message>
        <source>What is the highlighted structure?</source>
        <translation>Welche Struktur ist hervorgehoben?</translation>
    </message>
    <message>
        <source>Find in this %1 slice: %2</source>
        <translation>Finde in diesem %1 Schnitt: %2</translation>
    </message>
    <message>
        <source>Find: %1</source>
        <translation>Finde: %1</translation>
    </message>
    <message>
        <source>Correct: %1.</source>
        <translation>Richtig: %1.</translation>
    </message>
    <message>
        <source>The answer: %1.</source>
        <translation>Die Antwort: %1.</translation>
    </message>
    <message>
        <source>Not quite: this is %1, not %2.</source>
        <translation>Nicht ganz: Das ist %1, nicht %2.</translation>
    </message>
    <message>
        <source>Not quite: the click hit no structure. %1 is highlighted now.</source>
        <translation>Nicht ganz: Der Klick hat keine Struktur getroffen. %1 ist jetzt hervorgehoben.</translation>
    </message>
    <message>
        <source>Not quite: you clicked %1. %2 is highlighted now.</source>
        <translation>Nicht ganz: Du hast %1 angeklickt. %2 ist jetzt hervorgehoben.</translation>
    </message>
    <message>
        <source>Quiz finished.</source>
        <translation>Quiz beendet.</translation>
    </message>
    <message>
        <source>Quiz stopped.</source>
        <translation>Quiz abgebrochen.</translation>
    </message>
    <message>
        <source>Start again for a new set of questions.</source>
        <translation>Starte neu für eine neue Runde Fragen.</translation>
    </message>
    <message>
        <source>Final score: %1 of %2 right (%3%)</source>
        <translation>Endergebnis: %1 von %2 richtig (%3 %)</translation>
    </message>
    <message>
        <source>Score: %1 of %2 right</source>
        <translation>Stand: %1 von %2 richtig</translation>
    </message>
    <message>
        <source>No question was answered.</source>
        <translation>Keine Frage wurde beantwortet.</translation>
    </message>
    <message>
        <source>No mistakes: well done.</source>
        <translation>Keine Fehler: gut gemacht.</translation>
    </message>
    <message>
        <source>Mistakes to review:</source>
        <translation>Fehler zum Durchsehen:</translation>
    </message>
    <message>
        <source>no answer</source>
        <translation>keine Antwort</translation>
    </message>
    <message>
        <source>nothing</source>
        <translation>nichts</translation>
    </message>
    <message>
        <source>%1. Highlighted: %2. Your answer: %3.</source>
        <translation>%1. Hervorgehoben: %2. Deine Antwort: %3.</translation>
    </message>
    <message>
        <source>%1. Find: %2. You clicked: %3.</source>
        <translation>%1. Finde: %2. Dein Klick: %3.</translation>
    </message>
</context>
<context>
    <name>ves::RenderSettings</name>
    <message>
        <source>on</source>
        <translation>ein</translation>
    </message>
    <message>
        <source>off</source>
        <translation>aus</translation>
    </message>
    <message>
        <source>smooth</source>
        <translation>glatt</translation>
    </message>
    <message>
        <source>voxel</source>
        <translation>Voxel</translation>
    </message>
    <message>
        <source>None (flat)</source>
        <translation>Keine (flach)</translation>
    </message>
    <message>
        <source>Blinn-Phong</source>
        <translation>Blinn-Phong</translation>
    </message>
    <message>
        <source>Tone (textbook)</source>
        <translation>Ton (Lehrbuch)</translation>
    </message>
    <message>
        <source>Front to back</source>
        <translation>Von vorn nach hinten</translation>
    </message>
    <message>
        <source>Importance-aware</source>
        <translation>Nach Wichtigkeit</translation>
    </message>
    <message>
        <source>Overall st&amp;rength</source>
        <translation>Gesamtstä&amp;rke</translation>
    </message>
    <message>
        <source>How strongly importance decides what shows through; 0 looks exactly like front to back (global weight).</source>
        <translation>Wie stark die Wichtigkeit bestimmt, was durchscheint; 0 sieht genau aus wie von vorn nach hinten (globales Gewicht).</translation>
    </message>
    <message>
        <source>By de&amp;nsity</source>
        <translation>Nach &amp;Dichte</translation>
    </message>
    <message>
        <source>Dense tissue (bone, contrast-filled vessels) counts as important and shows through (intensity weight).</source>
        <translation>Dichtes Gewebe (Knochen, kontrastmittelgefüllte Gefäße) gilt als wichtig und scheint durch (Intensitätsgewicht).</translation>
    </message>
    <message>
        <source>By &amp;edges</source>
        <translation>Nach &amp;Kanten</translation>
    </message>
    <message>
        <source>Places where the tissue changes abruptly, such as organ boundaries, count as important (gradient weight).</source>
        <translation>Stellen, an denen sich das Gewebe abrupt ändert, etwa Organgrenzen, gelten als wichtig (Gradientengewicht).</translation>
    </message>
    <message>
        <source>&amp;By outline</source>
        <translation>Nach K&amp;ontur</translation>
    </message>
    <message>
        <source>Outlines, surfaces seen edge-on, count as important, so contours show through (silhouette weight; see Outlines).</source>
        <translation>Konturen, also von der Kante her gesehene Oberflächen, gelten als wichtig, sodass Umrisse durchscheinen (Silhouettengewicht; siehe Konturen).</translation>
    </message>
    <message>
        <source>By &amp;structure</source>
        <translation>Nach &amp;Struktur</translation>
    </message>
    <message>
        <source>Each structure&apos;s own importance counts: right-click a structure in the tree to set it (segment weight; needs a label map).</source>
        <translation>Die eigene Wichtigkeit jeder Struktur zählt: Rechtsklick auf eine Struktur im Baum legt sie fest (Segmentgewicht; braucht eine Label-Map).</translation>
    </message>
    <message>
        <source>Bac&amp;kground</source>
        <translation>&amp;Hintergrund</translation>
    </message>
    <message>
        <source>How important the background behind the body is: above 0 it shows through unimportant tissue (background weight).</source>
        <translation>Wie wichtig der Hintergrund hinter dem Körper ist: Über 0 scheint er durch unwichtiges Gewebe durch (Hintergrundgewicht).</translation>
    </message>
    <message>
        <source>Outline s&amp;tarts at</source>
        <translation>Kontur &amp;beginnt bei</translation>
    </message>
    <message>
        <source>How far a surface must turn away from you before it counts as outline: 0 counts every surface, 1 only those seen exactly edge-on (s1, of 1 - |V.N|).</source>
        <translation>Wie weit sich eine Oberfläche von dir wegdrehen muss, bevor sie als Kontur zählt: 0 zählt jede Oberfläche, 1 nur die genau von der Kante her gesehenen (s1, von 1 - |V.N|).</translation>
    </message>
    <message>
        <source>Outline &amp;full at</source>
        <translation>Kontur &amp;voll bei</translation>
    </message>
    <message>
        <source>How far a surface must turn away before its outline is at full strength; above 1 it never is, which keeps outlines faint (s2, of 1 - |V.N|).</source>
        <translation>Wie weit sich eine Oberfläche wegdrehen muss, bevor ihre Kontur volle Stärke hat; über 1 nie, was die Konturen blass hält (s2, von 1 - |V.N|).</translation>
    </message>
    <message>
        <source>Edge &amp;selectivity</source>
        <translation>Kanten&amp;selektivität</translation>
    </message>
    <message>
        <source>How much weaker boundaries count in outlines: near 0 soft boundaries are outlined as strongly as sharp ones, higher values outline only sharp ones such as bone (p, the exponent of the gradient).</source>
        <translation>Wie viel weniger schwache Grenzen in Konturen zählen: Nahe 0 werden weiche Grenzen so stark umrandet wie scharfe, höhere Werte umranden nur scharfe wie Knochen (p, der Exponent des Gradienten).</translation>
    </message>
    <message>
        <source>&amp;Lighting</source>
        <translation>&amp;Beleuchtung</translation>
    </message>
    <message>
        <source>How surfaces are lit. None: flat colours, no light or shadow. Blinn-Phong: lit by a lamp at your eye, with glossy highlights, like a photograph. Tone shading: warm colours where the light falls and cool ones where it does not, like a textbook illustration.</source>
        <translation>Wie Oberflächen beleuchtet werden. Keine: flache Farben, weder Licht noch Schatten. Blinn-Phong: beleuchtet von einer Lampe an deinem Auge, mit glänzenden Glanzlichtern, wie ein Foto. Tonschattierung: warme Farben, wo das Licht hinfällt, und kalte, wo nicht, wie eine Lehrbuchillustration.</translation>
    </message>
    <message>
        <source>&amp;Ambient light</source>
        <translation>&amp;Umgebungslicht</translation>
    </message>
    <message>
        <source>Light that reaches every surface, even those facing away from the lamp: higher values flatten the image, lower ones deepen the shadows (ambient term, a factor).</source>
        <translation>Licht, das jede Oberfläche erreicht, auch die von der Lampe abgewandten: Höhere Werte machen das Bild flacher, niedrigere vertiefen die Schatten (ambienter Term, ein Faktor).</translation>
    </message>
    <message>
        <source>&amp;Direct light</source>
        <translation>&amp;Direktes Licht</translation>
    </message>
    <message>
        <source>How much brighter surfaces facing the lamp are than those turned away; with tone shading, how strongly the warm and cool tones show (diffuse term, a factor).</source>
        <translation>Wie viel heller der Lampe zugewandte Oberflächen sind als abgewandte; bei Tonschattierung, wie stark die warmen und kalten Töne hervortreten (diffuser Term, ein Faktor).</translation>
    </message>
    <message>
        <source>&amp;Highlights</source>
        <translation>&amp;Glanzlichter</translation>
    </message>
    <message>
        <source>Brightness of the white glossy highlights that make surfaces look wet; 0 gives matt surfaces (specular term, a factor).</source>
        <translation>Helligkeit der weißen Glanzlichter, die Oberflächen feucht aussehen lassen; 0 ergibt matte Oberflächen (spekularer Term, ein Faktor).</translation>
    </message>
    <message>
        <source>Highlight &amp;focus</source>
        <translation>Glanz&amp;schärfe</translation>
    </message>
    <message>
        <source>Small values spread the highlights into broad soft sheens, large values shrink them to small sharp spots (shininess, the Blinn-Phong exponent).</source>
        <translation>Kleine Werte verteilen die Glanzlichter zu breitem, weichem Schimmer, große Werte ziehen sie zu kleinen, scharfen Punkten zusammen (Shininess, der Blinn-Phong-Exponent).</translation>
    </message>
    <message>
        <source>&amp;Warm tone</source>
        <translation>&amp;Warmer Ton</translation>
    </message>
    <message>
        <source>Tone shading: the colour mixed into surfaces facing the light (an orange by default).</source>
        <translation>Tonschattierung: die Farbe, die dem Licht zugewandten Oberflächen beigemischt wird (standardmäßig ein Orange).</translation>
    </message>
    <message>
        <source>Warm: own &amp;colour</source>
        <translation>Warm: &amp;Eigenfarbe</translation>
    </message>
    <message>
        <source>Tone shading: how much of the structure&apos;s own colour shows on the side facing the light; 0 shows only the warm tone there (beta).</source>
        <translation>Tonschattierung: wie viel von der eigenen Farbe der Struktur auf der dem Licht zugewandten Seite zu sehen ist; 0 zeigt dort nur den warmen Ton (beta).</translation>
    </message>
    <message>
        <source>C&amp;ool tone</source>
        <translation>&amp;Kalter Ton</translation>
    </message>
    <message>
        <source>Tone shading: the colour mixed into surfaces turned away from the light (a blue by default).</source>
        <translation>Tonschattierung: die Farbe, die vom Licht abgewandten Oberflächen beigemischt wird (standardmäßig ein Blau).</translation>
    </message>
    <message>
        <source>Cool: own colo&amp;ur</source>
        <translation>Kalt: Eigen&amp;farbe</translation>
    </message>
    <message>
        <source>Tone shading: how much of the structure&apos;s own colour shows on the side turned away from the light; 0 shows only the cool tone there (alpha).</source>
        <translation>Tonschattierung: wie viel von der eigenen Farbe der Struktur auf der vom Licht abgewandten Seite zu sehen ist; 0 zeigt dort nur den kalten Ton (alpha).</translation>
    </message>
    <message>
        <source>La&amp;yering</source>
        <translation>Schichtun&amp;g</translation>
    </message>
    <message>
        <source>Front to back (dvr): what is nearer hides what lies behind it, as in a photograph. Importance-aware: important structures show through less important ones in front of them (inside the focus lens when it is on), as in the thesis; the weights say what counts as important.</source>
        <translation>Von vorn nach hinten (dvr): Was näher ist, verdeckt, was dahinter liegt, wie auf einem Foto. Nach Wichtigkeit: Wichtige Strukturen scheinen durch weniger wichtige vor ihnen hindurch (innerhalb der Fokuslinse, wenn sie an ist), wie in der Thesis; die Gewichte legen fest, was als wichtig gilt.</translation>
    </message>
    <message>
        <source>Outline &amp;darkness</source>
        <translation>Kontur&amp;dunkelheit</translation>
    </message>
    <message>
        <source>How dark outlines are drawn, with either layering; 0 draws none, about 8 draws them nearly black (rho).</source>
        <translation>Wie dunkel Konturen gezeichnet werden, bei beiden Schichtungen; 0 zeichnet keine, etwa 8 zeichnet sie fast schwarz (rho).</translation>
    </message>
    <message>
        <source>S&amp;harp edge at</source>
        <translation>Scharfe &amp;Kante bei</translation>
    </message>
    <message>
        <source>How abrupt a change of CT value counts as a fully sharp edge, in HU per millimetre: lower values make more boundaries count as sharp, for outlines and for importance by edges.</source>
        <translation>Wie abrupt sich der CT-Wert ändern muss, um als voll scharfe Kante zu zählen, in HU pro Millimeter: Niedrigere Werte lassen mehr Grenzen als scharf zählen, für Konturen und für Wichtigkeit nach Kanten.</translation>
    </message>
    <message>
        <source>Samples per &amp;voxel</source>
        <translation>Abtastungen pro &amp;Voxel</translation>
    </message>
    <message>
        <source>How finely each ray samples the scan: more gives smoother surfaces without rings or banding, fewer is faster.</source>
        <translation>Wie fein jeder Strahl den Scan abtastet: Mehr ergibt glattere Oberflächen ohne Ringe oder Streifen, weniger ist schneller.</translation>
    </message>
    <message>
        <source>Stop rays at &amp;opacity</source>
        <translation>Strahlabbruch bei &amp;Deckkraft</translation>
    </message>
    <message>
        <source>A ray stops once what it passed is this opaque (1: only when it lets nothing through). Lower is faster, but may lose faint detail behind (early ray termination).</source>
        <translation>Ein Strahl stoppt, sobald das Durchlaufene so undurchsichtig ist (1: erst, wenn es nichts mehr durchlässt). Niedriger ist schneller, kann aber blasse Details dahinter verlieren (Early Ray Termination).</translation>
    </message>
    <message>
        <source>&amp;Jitter ray starts</source>
        <translation>&amp;Zufälliger Strahlstart</translation>
    </message>
    <message>
        <source>Starts each pixel&apos;s ray at a slightly different depth, which turns wood-grain rings on surfaces into fine, barely visible noise.</source>
        <translation>Startet den Strahl jedes Pixels in leicht unterschiedlicher Tiefe, was Ringe wie Holzmaserung auf Oberflächen in feines, kaum sichtbares Rauschen verwandelt.</translation>
    </message>
    <message>
        <source>Skip empty s&amp;pace</source>
        <translation>&amp;Leerraum überspringen</translation>
    </message>
    <message>
        <source>Jumps over empty or hidden regions: faster, and changes no pixel.</source>
        <translation>Springt über leere oder ausgeblendete Bereiche: schneller, und kein Pixel ändert sich.</translation>
    </message>
    <message>
        <source>Smooth structure &amp;boundaries</source>
        <translation>Strukturgrenzen &amp;glätten</translation>
    </message>
    <message>
        <source>Rounds off the blocky voxel steps on the surfaces of structures (smooth), which otherwise look terraced (voxel); needs a label map.</source>
        <translation>Rundet die kantigen Voxelstufen an den Oberflächen der Strukturen ab (glatt), die sonst terrassiert aussehen (Voxel); braucht eine Label-Map.</translation>
    </message>
    <message>
        <source>Drag resol&amp;ution</source>
        <translation>A&amp;uflösung beim Ziehen</translation>
    </message>
    <message>
        <source>Share of the window&apos;s resolution drawn while you rotate, pan or zoom: lower keeps the view moving smoothly, the full image follows when you stop.</source>
        <translation>Anteil der Fensterauflösung, der beim Drehen, Verschieben oder Zoomen gezeichnet wird: Niedriger hält die Ansicht flüssig, das volle Bild folgt, wenn du aufhörst.</translation>
    </message>
    <message>
        <source>Drag sa&amp;mples</source>
        <translation>Abtas&amp;tung beim Ziehen</translation>
    </message>
    <message>
        <source>Share of the samples per voxel used while you rotate, pan or zoom: lower is faster and coarser.</source>
        <translation>Anteil der Abtastungen pro Voxel beim Drehen, Verschieben oder Zoomen: Niedriger ist schneller und gröber.</translation>
    </message>
    <message>
        <source>Back&amp;ground</source>
        <translation>&amp;Hintergrund</translation>
    </message>
    <message>
        <source>The colour behind the body.</source>
        <translation>Die Farbe hinter dem Körper.</translation>
    </message>
    <message>
        <source>Importance weights for importance-aware composition: what counts as important.</source>
        <translation>Wichtigkeitsgewichte für die wichtigkeitsbasierte Komposition: was als wichtig gilt.</translation>
    </message>
    <message>
        <source>Silhouetteness |g|^p * smoothstep(s1, s2, 1 - |V.N|): where outlines start, where they are full, and how selective they are for sharp edges.</source>
        <translation>Silhouettenstärke |g|^p * smoothstep(s1, s2, 1 - |V.N|): wo Konturen beginnen, wo sie voll sind und wie selektiv sie für scharfe Kanten sind.</translation>
    </message>
</context>
<context>
    <name>ves::RenderSettingsPanel</name>
    <message>
        <source>&amp;Textbook: tone-shaded, outlined</source>
        <translation>&amp;Lehrbuch: tonschattiert, mit Konturen</translation>
    </message>
    <message>
        <source>Like a textbook illustration: warm and cool tones instead of light and shadow, and dark outlines along the edges of structures. Quality settings and the background are kept.</source>
        <translation>Wie eine Lehrbuchillustration: warme und kalte Töne statt Licht und Schatten, und dunkle Konturen an den Rändern der Strukturen. Qualitätseinstellungen und Hintergrund bleiben erhalten.</translation>
    </message>
    <message>
        <source>&amp;Photographic: lit, glossy (Blinn-Phong)</source>
        <translation>&amp;Fotografisch: beleuchtet, glänzend (Blinn-Phong)</translation>
    </message>
    <message>
        <source>Like a photograph: a lamp at your eye with glossy highlights, nearer structures hiding those behind. Quality settings and the background are kept.</source>
        <translation>Wie ein Foto: eine Lampe an deinem Auge mit Glanzlichtern, nähere Strukturen verdecken die dahinter. Qualitätseinstellungen und Hintergrund bleiben erhalten.</translation>
    </message>
    <message>
        <source>&amp;Importance: organs show through (thesis)</source>
        <translation>&amp;Wichtigkeit: Organe scheinen durch (Thesis)</translation>
    </message>
    <message>
        <source>The thesis look: tone shading, and important structures showing through less important ones in front of them (set a structure&apos;s importance by right-clicking it in the tree). Quality settings and the background are kept.</source>
        <translation>Der Look der Thesis: Tonschattierung, und wichtige Strukturen scheinen durch weniger wichtige vor ihnen hindurch (die Wichtigkeit einer Struktur per Rechtsklick im Baum festlegen). Qualitätseinstellungen und Hintergrund bleiben erhalten.</translation>
    </message>
    <message>
        <source>R&amp;eset to defaults</source>
        <translation>Auf Standard &amp;zurücksetzen</translation>
    </message>
    <message>
        <source>Every render setting back to its default, quality and background included.</source>
        <translation>Alle Darstellungseinstellungen zurück auf ihre Standardwerte, Qualität und Hintergrund eingeschlossen.</translation>
    </message>
    <message>
        <source>Lighting</source>
        <translation>Beleuchtung</translation>
    </message>
    <message>
        <source>Seeing through</source>
        <translation>Durchsicht</translation>
    </message>
    <message>
        <source>Nothing counts as important (overall strength 0 or every weight 0): this looks like front to back.</source>
        <translation>Nichts gilt als wichtig (Gesamtstärke 0 oder jedes Gewicht 0): Das sieht aus wie von vorn nach hinten.</translation>
    </message>
    <message>
        <source>Outlines</source>
        <translation>Konturen</translation>
    </message>
    <message>
        <source>Quality and speed</source>
        <translation>Qualität und Tempo</translation>
    </message>
    <message>
        <source>View</source>
        <translation>Ansicht</translation>
    </message>
</context>
<context>
    <name>ves::Samples</name>
    <message>
        <source>Abdominal CT (TotalSegmentator)</source>
        <translation>Abdomen-CT (TotalSegmentator)</translation>
    </message>
    <message>
        <source>Torso phantom</source>
        <translation>Torso-Phantom</translation>
    </message>
</context>
<context>
    <name>ves::SceneCanvas</name>
    <message>
        <source>Labels are switched off: %1</source>
        <translation>Beschriftungen sind ausgeschaltet: %1</translation>
    </message>
    <message>
        <source>The 3D view cannot be shown.

%1</source>
        <translation>Die 3D-Ansicht kann nicht gezeigt werden.

%1</translation>
    </message>
    <message>
        <source>OpenGL is not available.</source>
        <translation>OpenGL ist nicht verfügbar.</translation>
    </message>
</context>
<context>
    <name>ves::SegmentCaption</name>
    <message>
        <source>Label %1</source>
        <translation>Label %1</translation>
    </message>
</context>
<context>
    <name>ves::SliceView</name>
    <message>
        <source>No data</source>
        <translation>Keine Daten</translation>
    </message>
    <message>
        <source>Axial</source>
        <translation>Axial</translation>
    </message>
    <message>
        <source>Coronal</source>
        <translation>Koronal</translation>
    </message>
    <message>
        <source>Sagittal</source>
        <translation>Sagittal</translation>
    </message>
    <message>
        <source>%1 = %2 mm   slice %3 / %4</source>
        <translation>%1 = %2 mm   Schnitt %3 / %4</translation>
    </message>
    <message>
        <source>W %1  L %2</source>
        <translation>W %1  L %2</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>%1, %2, %3 mm</source>
        <translation>%1, %2, %3 mm</translation>
    </message>
    <message>
        <source>   %1 HU</source>
        <translation>   %1 HU</translation>
    </message>
    <message>
        <source>Reset zoom (double-click)</source>
        <translation>Zoom zurücksetzen (Doppelklick)</translation>
    </message>
    <message>
        <source>&amp;Labels with leader lines here</source>
        <translation>&amp;Beschriftungen mit Hinweislinien hier</translation>
    </message>
</context>
</TS>
