<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="sv" sourcelanguage="en">
<context>
    <name>QObject</name>
    <message>
        <source>Could not open the data</source>
        <translation>Det gick inte att öppna data</translation>
    </message>
    <message>
        <source>

Showing the torso phantom instead.</source>
        <translation>

Visar bålfantomen i stället.</translation>
    </message>
    <message>
        <source>Could not open the phantom</source>
        <translation>Det gick inte att öppna fantomen</translation>
    </message>
    <message>
        <source>Warnings while loading</source>
        <translation>Varningar vid inläsning</translation>
    </message>
    <message>
        <source>&amp;Axial</source>
        <translation>&amp;Axialt</translation>
    </message>
    <message>
        <source>&amp;Coronal</source>
        <translation>&amp;Koronalt</translation>
    </message>
    <message>
        <source>&amp;Sagittal</source>
        <translation>&amp;Sagittalt</translation>
    </message>
</context>
<context>
    <name>ves::AboutDialog</name>
    <message>
        <source>Installed in %1.</source>
        <translation>Installerad i %1.</translation>
    </message>
    <message>
        <source>Not installed with this copy of Vesalius (File &amp;gt; Open sample says where it was looked for).</source>
        <translation>Inte installerad med det här exemplaret av Vesalius (Arkiv &amp;gt; Öppna exempel visar var den söktes).</translation>
    </message>
    <message>
        <source>&lt;p&gt;Illustrative anatomy from segmented CT, for students of anatomy: a real, segmented human body rendered straight from CT data by a GPU ray caster, with an organ tree grouped by body system, labels with leader lines, a focus lens, sessions and a quiz. &lt;code&gt;vesalius-render&lt;/code&gt; renders the same images without a window.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Illustrativ anatomi från segmenterad CT, för anatomistudenter: en verklig, segmenterad människokropp som renderas direkt från CT-data med ray casting på grafikprocessorn, med ett organträd grupperat efter organsystem, etiketter med hänvisningslinjer, en fokuslins, sessioner och ett quiz. &lt;code&gt;vesalius-render&lt;/code&gt; renderar samma bilder utan fönster.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Sample data&lt;/h3&gt;</source>
        <translation>&lt;h3&gt;Exempeldata&lt;/h3&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Torso phantom&lt;/b&gt; (File &amp;gt; Open sample &amp;gt; Torso phantom)&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Bålfantom&lt;/b&gt; (Arkiv &amp;gt; Öppna exempel &amp;gt; Bålfantom)&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Abdominal CT (TotalSegmentator)&lt;/b&gt; (File &amp;gt; Open sample &amp;gt; Abdominal CT). %1&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Buk-CT (TotalSegmentator)&lt;/b&gt; (Arkiv &amp;gt; Öppna exempel &amp;gt; Buk-CT). %1&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Libraries&lt;/h3&gt;&lt;p&gt;Vesalius is built with these libraries, each under its own licence (Qt&apos;s version is the one running, the others&apos; the one Vesalius was compiled against):&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Bibliotek&lt;/h3&gt;&lt;p&gt;Vesalius är byggt med dessa bibliotek, vart och ett under sin egen licens (för Qt anges versionen som körs, för de övriga den som Vesalius kompilerades mot):&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;table cellspacing=&quot;0&quot; cellpadding=&quot;3&quot;&gt;&lt;tr&gt;&lt;th align=&quot;left&quot;&gt;Library&lt;/th&gt;&lt;th align=&quot;left&quot;&gt;Version&lt;/th&gt;&lt;th align=&quot;left&quot;&gt;Licence&lt;/th&gt;&lt;th align=&quot;left&quot;&gt;Home&lt;/th&gt;&lt;/tr&gt;</source>
        <translation>&lt;table cellspacing=&quot;0&quot; cellpadding=&quot;3&quot;&gt;&lt;tr&gt;&lt;th align=&quot;left&quot;&gt;Bibliotek&lt;/th&gt;&lt;th align=&quot;left&quot;&gt;Version&lt;/th&gt;&lt;th align=&quot;left&quot;&gt;Licens&lt;/th&gt;&lt;th align=&quot;left&quot;&gt;Webbplats&lt;/th&gt;&lt;/tr&gt;</translation>
    </message>
    <message>
        <source>About Vesalius</source>
        <translation>Om Vesalius</translation>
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
        <translation>Finns inte i den här undersökningen: beskrivningen nämner den, men segmenteringskartan har ingen voxel av den</translation>
    </message>
    <message>
        <source>Unlabelled tissue</source>
        <translation>Omärkt vävnad</translation>
    </message>
    <message>
        <source>Tissue without a label in the segmentation: skin, fat, muscle and bone the label map does not name. Shown faintly (ghosted) as context for the labelled organs.</source>
        <translation>Vävnad utan märkning i segmenteringen: hud, fett, muskler och ben som segmenteringskartan inte namnger. Visas svagt (nedtonad) som sammanhang för de märkta organen.</translation>
    </message>
    <message>
        <source>Ghosted (faint context)</source>
        <translation>Nedtonad (svag kontext)</translation>
    </message>
    <message>
        <source>Hidden</source>
        <translation>Dold</translation>
    </message>
    <message>
        <source>Visible</source>
        <translation>Synlig</translation>
    </message>
</context>
<context>
    <name>ves::CutPanel</name>
    <message>
        <source>Cut plane</source>
        <translation>Skärplan</translation>
    </message>
    <message>
        <source>&amp;Cut the body open</source>
        <translation>&amp;Skär upp kroppen</translation>
    </message>
    <message>
        <source>Removes everything on one side of a slice plane; the cut face shows the CT</source>
        <translation>Tar bort allt på ena sidan av ett snittplan; snittytan visar CT-bilden</translation>
    </message>
    <message>
        <source>Axial (across the body)</source>
        <translation>Axial (tvärs över kroppen)</translation>
    </message>
    <message>
        <source>Coronal (front to back)</source>
        <translation>Koronal (framsida–baksida)</translation>
    </message>
    <message>
        <source>Sagittal (left to right)</source>
        <translation>Sagittal (vänster–höger)</translation>
    </message>
    <message>
        <source>The slice plane to cut along</source>
        <translation>Snittplanet som kroppen skärs längs</translation>
    </message>
    <message>
        <source>&amp;Plane:</source>
        <translation>&amp;Plan:</translation>
    </message>
    <message>
        <source>Where the plane lies, one voxel a step (mm along the plane&apos;s world axis, RAS)</source>
        <translation>Var planet ligger, en voxel per steg (mm längs planets världsaxel, RAS)</translation>
    </message>
    <message>
        <source>Position:</source>
        <translation>Läge:</translation>
    </message>
    <message>
        <source>The side facing the camera</source>
        <translation>Sidan mot kameran</translation>
    </message>
    <message>
        <source>Superior / anterior / right side</source>
        <translation>Övre / främre / höger sida</translation>
    </message>
    <message>
        <source>Inferior / posterior / left side</source>
        <translation>Nedre / bakre / vänster sida</translation>
    </message>
    <message>
        <source>Which half goes: the one towards the camera (orbit to open the body from elsewhere), or always the same one (flip)</source>
        <translation>Vilken halva som tas bort: den mot kameran (rotera för att öppna kroppen från ett annat håll) eller alltid samma (vänd)</translation>
    </message>
    <message>
        <source>&amp;Remove:</source>
        <translation>&amp;Ta bort:</translation>
    </message>
    <message>
        <source>Cut faces</source>
        <translation>Snittytor</translation>
    </message>
    <message>
        <source>CT grey values</source>
        <translation>CT-gråvärden</translation>
    </message>
    <message>
        <source>Structure colours</source>
        <translation>Strukturfärger</translation>
    </message>
    <message>
        <source>What the cut faces show: the CT under the window, or the colours of the structures cut (CT grey where none is shown)</source>
        <translation>Vad snittytorna visar: CT-bilden med valt fönster, eller färgerna hos de genomskurna strukturerna (CT-grått där ingen visas)</translation>
    </message>
    <message>
        <source>&amp;Show:</source>
        <translation>&amp;Visa:</translation>
    </message>
    <message>
        <source>Soft tissue (W400 L40)</source>
        <translation>Mjukvävnad (F400 N40)</translation>
    </message>
    <message>
        <source>Lung (W1500 L-600)</source>
        <translation>Lunga (F1500 N-600)</translation>
    </message>
    <message>
        <source>Bone (W1800 L400)</source>
        <translation>Ben (F1800 N400)</translation>
    </message>
    <message>
        <source>The CT window of the cut faces (width and level in HU)</source>
        <translation>CT-fönstret för snittytorna (bredd och nivå i HU)</translation>
    </message>
    <message>
        <source>&amp;Window:</source>
        <translation>&amp;Fönster:</translation>
    </message>
    <message>
        <source>Crop box</source>
        <translation>Beskärningsbox</translation>
    </message>
    <message>
        <source>&amp;Keep only a box</source>
        <translation>&amp;Behåll bara en box</translation>
    </message>
    <message>
        <source>Removes everything outside a box; its faces show the CT like cuts</source>
        <translation>Tar bort allt utanför en box; dess sidor visar CT-bilden som vid skärning</translation>
    </message>
    <message>
        <source>Right from:</source>
        <translation>Höger från:</translation>
    </message>
    <message>
        <source>Right to:</source>
        <translation>Höger till:</translation>
    </message>
    <message>
        <source>Anterior from:</source>
        <translation>Främre från:</translation>
    </message>
    <message>
        <source>Anterior to:</source>
        <translation>Främre till:</translation>
    </message>
    <message>
        <source>Superior from:</source>
        <translation>Övre från:</translation>
    </message>
    <message>
        <source>Superior to:</source>
        <translation>Övre till:</translation>
    </message>
    <message>
        <source>A face of the crop box, in whole mm along world %1 (RAS)</source>
        <translation>En sida av beskärningsboxen, i hela mm längs världsaxeln %1 (RAS)</translation>
    </message>
</context>
<context>
    <name>ves::LessonPanel</name>
    <message>
        <source>Choose a lesson: its steps guide you through the body, with the view set for each.</source>
        <translation>Välj en lektion: dess steg guidar dig genom kroppen, med vyn inställd för varje steg.</translation>
    </message>
    <message>
        <source>&amp;Open...</source>
        <translation>&amp;Öppna...</translation>
    </message>
    <message>
        <source>Open a lesson file (.json) that a teacher wrote</source>
        <translation>Öppna en lektionsfil (.json) som en lärare har skrivit</translation>
    </message>
    <message>
        <source>Open lesson</source>
        <translation>Öppna lektion</translation>
    </message>
    <message>
        <source>Lessons (*.json)</source>
        <translation>Lektioner (*.json)</translation>
    </message>
    <message>
        <source>Save &amp;as...</source>
        <translation>Spara &amp;som...</translation>
    </message>
    <message>
        <source>Save the lesson shown as a file, to share it or open it later</source>
        <translation>Spara den visade lektionen som en fil, för att dela den eller öppna den senare</translation>
    </message>
    <message>
        <source>Save lesson</source>
        <translation>Spara lektion</translation>
    </message>
    <message>
        <source>Click an underlined name to select that structure in the view and the tree.</source>
        <translation>Klicka på ett understruket namn för att markera strukturen i vyn och i trädet.</translation>
    </message>
    <message>
        <source>Show &amp;answer</source>
        <translation>Visa sv&amp;ar</translation>
    </message>
    <message>
        <source>Give up and see the answer selected in the view.</source>
        <translation>Ge upp och se svaret markerat i vyn.</translation>
    </message>
    <message>
        <source>&lt; &amp;Back</source>
        <translation>&lt; &amp;Bakåt</translation>
    </message>
    <message>
        <source>The step before (Alt+B)</source>
        <translation>Föregående steg (Alt+B)</translation>
    </message>
    <message>
        <source>&amp;Next &gt;</source>
        <translation>&amp;Nästa &gt;</translation>
    </message>
    <message>
        <source>The next step (Alt+N)</source>
        <translation>Nästa steg (Alt+N)</translation>
    </message>
    <message>
        <source>&amp;Write a lesson</source>
        <translation>S&amp;kriv en lektion</translation>
    </message>
    <message>
        <source>Make your own lesson: set up the view, write what the student should read, then Record step. Repeat for every step, then Save as...</source>
        <translation>Gör en egen lektion: ställ in vyn, skriv vad studenten ska läsa och tryck sedan på Lägg till steg. Upprepa för varje steg och välj sedan Spara som...</translation>
    </message>
    <message>
        <source>My lesson</source>
        <translation>Min lektion</translation>
    </message>
    <message>
        <source>The title of your lesson, as the list of lessons shows it</source>
        <translation>Lektionens titel, som den visas i listan över lektioner</translation>
    </message>
    <message>
        <source>The heading of the step</source>
        <translation>Stegets rubrik</translation>
    </message>
    <message>
        <source>What the student reads. Write [[Liver]] to link a structure.</source>
        <translation>Det studenten läser. Skriv [[Liver]] för att länka till en struktur.</translation>
    </message>
    <message>
        <source>What the student reads beside the view. A name in double brackets, [[Liver]], becomes a link that selects it; [[Liver|the liver]] shows other words.</source>
        <translation>Det studenten läser bredvid vyn. Ett namn inom dubbla hakparenteser, [[Liver]], blir en länk som markerar strukturen; [[Liver|levern]] visar andra ord.</translation>
    </message>
    <message>
        <source>optional, e.g. Click the organ that stores bile.</source>
        <translation>valfritt, t.ex. Klicka på organet som lagrar galla.</translation>
    </message>
    <message>
        <source>A question the student answers by clicking a structure in the view (optional)</source>
        <translation>En fråga som studenten besvarar genom att klicka på en struktur i vyn (valfritt)</translation>
    </message>
    <message>
        <source>structure name, e.g. Gallbladder</source>
        <translation>strukturens namn, t.ex. Gallbladder</translation>
    </message>
    <message>
        <source>The structure (or body system) that answers the question</source>
        <translation>Strukturen (eller organsystemet) som är svaret på frågan</translation>
    </message>
    <message>
        <source>&amp;Lesson title:</source>
        <translation>Lektionens &amp;titel:</translation>
    </message>
    <message>
        <source>Step &amp;heading:</source>
        <translation>Stegets &amp;rubrik:</translation>
    </message>
    <message>
        <source>Step &amp;text:</source>
        <translation>Stegets te&amp;xt:</translation>
    </message>
    <message>
        <source>&amp;Question:</source>
        <translation>&amp;Fråga:</translation>
    </message>
    <message>
        <source>A&amp;nswer:</source>
        <translation>S&amp;var:</translation>
    </message>
    <message>
        <source>&amp;Record step</source>
        <translation>&amp;Lägg till steg</translation>
    </message>
    <message>
        <source>Add the view as it is now (camera, shown and hidden structures, selection, lens, cuts, slices) as a new step after this one, with the text above</source>
        <translation>Lägg till vyn som den ser ut nu (kamera, visade och dolda strukturer, markering, lins, skärningar, snitt) som ett nytt steg efter det här, med texten ovan</translation>
    </message>
    <message>
        <source>Re&amp;place step</source>
        <translation>&amp;Ersätt steg</translation>
    </message>
    <message>
        <source>Replace this step of your lesson with the view as it is now and the text above</source>
        <translation>Ersätt det här steget i din lektion med vyn som den ser ut nu och texten ovan</translation>
    </message>
    <message>
        <source>&amp;Delete step</source>
        <translation>Ta b&amp;ort steg</translation>
    </message>
    <message>
        <source>Remove this step from your lesson</source>
        <translation>Ta bort det här steget från din lektion</translation>
    </message>
    <message>
        <source>Choose a lesson...</source>
        <translation>Välj en lektion...</translation>
    </message>
    <message>
        <source>%1 (yours)</source>
        <translation>%1 (din)</translation>
    </message>
    <message>
        <source>Choose a lesson above. Each step sets the view and tells you what you see.</source>
        <translation>Välj en lektion ovan. Varje steg ställer in vyn och berättar vad du ser.</translation>
    </message>
    <message>
        <source>Step %1 of %2</source>
        <translation>Steg %1 av %2</translation>
    </message>
    <message>
        <source>Question: %1</source>
        <translation>Fråga: %1</translation>
    </message>
    <message>
        <source>Click your answer in the view.</source>
        <translation>Klicka på ditt svar i vyn.</translation>
    </message>
    <message>
        <source>Right: %1.</source>
        <translation>Rätt: %1.</translation>
    </message>
    <message>
        <source>Nothing there. Click a structure, or press Show answer.</source>
        <translation>Ingenting där. Klicka på en struktur eller tryck på Visa svar.</translation>
    </message>
    <message>
        <source>That is the %1. Try again, or press Show answer.</source>
        <translation>Det där är %1. Försök igen eller tryck på Visa svar.</translation>
    </message>
    <message>
        <source>The answer: %1.</source>
        <translation>Svaret: %1.</translation>
    </message>
    <message>
        <source>(No text yet.)</source>
        <translation>(Ingen text än.)</translation>
    </message>
    <message>
        <source>Could not open the lesson: %1</source>
        <translation>Det gick inte att öppna lektionen: %1</translation>
    </message>
    <message>
        <source>Choose or record a lesson first.</source>
        <translation>Välj eller skapa en lektion först.</translation>
    </message>
    <message>
        <source>Saved %1.</source>
        <translation>Sparade %1.</translation>
    </message>
    <message>
        <source>Could not save the lesson: %1</source>
        <translation>Det gick inte att spara lektionen: %1</translation>
    </message>
</context>
<context>
    <name>ves::MainWindow</name>
    <message>
        <source>Torso phantom</source>
        <translation>Bålfantom</translation>
    </message>
    <message>
        <source>Vesalius</source>
        <translation>Vesalius</translation>
    </message>
    <message>
        <source>Rendering</source>
        <translation>Rendering</translation>
    </message>
    <message>
        <source>Quiz</source>
        <translation>Quiz</translation>
    </message>
    <message>
        <source>Remembered quiz progress ignored: %1</source>
        <translation>Sparade quizframsteg ignorerades: %1</translation>
    </message>
    <message>
        <source>Cuts</source>
        <translation>Skärningar</translation>
    </message>
    <message>
        <source>C&amp;uts</source>
        <translation>S&amp;kärningar</translation>
    </message>
    <message>
        <source>Ctrl+Shift+X</source>
        <translation>Ctrl+Shift+X</translation>
    </message>
    <message>
        <source>Cut the body open along a slice plane or crop it to a box (Ctrl+Shift+X)</source>
        <translation>Skär upp kroppen längs ett snittplan eller beskär den till en box (Ctrl+Shift+X)</translation>
    </message>
    <message>
        <source>&amp;Rendering settings</source>
        <translation>&amp;Renderingsinställningar</translation>
    </message>
    <message>
        <source>Ctrl+R</source>
        <translation>Ctrl+R</translation>
    </message>
    <message>
        <source>Shading, composition, importance weights and quality (Ctrl+R)</source>
        <translation>Skuggning, komposition, betydelsevikter och kvalitet (Ctrl+R)</translation>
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
        <translation>Testa dig själv: namnge den markerade strukturen eller hitta en namngiven (Ctrl+K)</translation>
    </message>
    <message>
        <source>Rendering failed</source>
        <translation>Renderingen misslyckades</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;i&gt;Select a structure to read about it.&lt;/i&gt;&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;i&gt;Välj en struktur för att läsa om den.&lt;/i&gt;&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Vesalius - %1</source>
        <translation>Vesalius - %1</translation>
    </message>
    <message>
        <source>Still loading</source>
        <translation>Läser fortfarande in</translation>
    </message>
    <message>
        <source>Another data set is being loaded; wait until it is done.</source>
        <translation>En annan datamängd läses in; vänta tills den är klar.</translation>
    </message>
    <message>
        <source>Loading %1...</source>
        <translation>Läser in %1...</translation>
    </message>
    <message>
        <source>Loading failed</source>
        <translation>Inläsningen misslyckades</translation>
    </message>
    <message>
        <source>Could not open the data</source>
        <translation>Det gick inte att öppna data</translation>
    </message>
    <message>
        <source>

The current data set is still open.</source>
        <translation>

Den aktuella datamängden är fortfarande öppen.</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>Öppnade %1</translation>
    </message>
    <message>
        <source>Warnings while loading</source>
        <translation>Varningar vid inläsning</translation>
    </message>
    <message>
        <source>Remembered render settings ignored: %1</source>
        <translation>Sparade renderingsinställningar ignorerades: %1</translation>
    </message>
    <message>
        <source>Saved session %1</source>
        <translation>Sparade sessionen %1</translation>
    </message>
    <message>
        <source>Could not save the session</source>
        <translation>Det gick inte att spara sessionen</translation>
    </message>
    <message>
        <source>Opened session %1</source>
        <translation>Öppnade sessionen %1</translation>
    </message>
    <message>
        <source>Warnings in the session</source>
        <translation>Varningar i sessionen</translation>
    </message>
    <message>
        <source>Could not open the session</source>
        <translation>Det gick inte att öppna sessionen</translation>
    </message>
    <message>
        <source>

Nothing was changed.</source>
        <translation>

Ingenting ändrades.</translation>
    </message>
    <message>
        <source>Tick to show, untick to hide; right-click for ghosting, importance, colour and opacity</source>
        <translation>Markera för att visa, avmarkera för att dölja; högerklicka för nedtoning, betydelse, färg och opacitet</translation>
    </message>
    <message>
        <source>Search structures (name, synonym, Latin...)</source>
        <translation>Sök strukturer (namn, synonym, latin...)</translation>
    </message>
    <message>
        <source>Filter the tree by caption, synonym or localized name (Ctrl+F)</source>
        <translation>Filtrera trädet efter namn, synonym eller översatt namn (Ctrl+F)</translation>
    </message>
    <message>
        <source>&amp;Show</source>
        <translation>Vi&amp;sa</translation>
    </message>
    <message>
        <source>Show the selected structure or system (S)</source>
        <translation>Visa den valda strukturen eller det valda systemet (S)</translation>
    </message>
    <message>
        <source>&amp;Hide</source>
        <translation>&amp;Dölj</translation>
    </message>
    <message>
        <source>Hide the selected structure or system (H)</source>
        <translation>Dölj den valda strukturen eller det valda systemet (H)</translation>
    </message>
    <message>
        <source>Hide &amp;others</source>
        <translation>Dölj &amp;övriga</translation>
    </message>
    <message>
        <source>Show only the selected structure or system (O)</source>
        <translation>Visa bara den valda strukturen eller det valda systemet (O)</translation>
    </message>
    <message>
        <source>Show &amp;all</source>
        <translation>Visa a&amp;lla</translation>
    </message>
    <message>
        <source>Show every structure (A)</source>
        <translation>Visa alla strukturer (A)</translation>
    </message>
    <message>
        <source>Peel the body from the outside in: skin, fat, muscles, skeleton, then the organs, each layer ghosted before it goes</source>
        <translation>Skala av kroppen utifrån och in: hud, fett, muskler, skelett och sedan organen; varje lager tonas ned innan det försvinner</translation>
    </message>
    <message>
        <source>Skeleton removed</source>
        <translation>Skelett borta</translation>
    </message>
    <message>
        <source>&amp;Peel:</source>
        <translation>S&amp;kala av:</translation>
    </message>
    <message>
        <source>Anatomy</source>
        <translation>Anatomi</translation>
    </message>
    <message>
        <source>Nothing of this is in the scan to show.</source>
        <translation>Inget av detta finns i undersökningen att visa.</translation>
    </message>
    <message>
        <source>&amp;Visible</source>
        <translation>&amp;Synlig</translation>
    </message>
    <message>
        <source>&amp;Ghosted</source>
        <translation>&amp;Nedtonad</translation>
    </message>
    <message>
        <source>&amp;Hidden</source>
        <translation>&amp;Dold</translation>
    </message>
    <message>
        <source>Show &amp;me (F)</source>
        <translation>Visa &amp;mig (F)</translation>
    </message>
    <message>
        <source>&amp;Importance...</source>
        <translation>&amp;Betydelse...</translation>
    </message>
    <message>
        <source>&amp;Colour...</source>
        <translation>&amp;Färg...</translation>
    </message>
    <message>
        <source>O&amp;pacity...</source>
        <translation>O&amp;pacitet...</translation>
    </message>
    <message>
        <source>Importance</source>
        <translation>Betydelse</translation>
    </message>
    <message>
        <source>Importance (used by importance-aware composition and the lens, 0..1000):</source>
        <translation>Betydelse (används av betydelsestyrd komposition och av linsen, 0..1000):</translation>
    </message>
    <message>
        <source>Colour</source>
        <translation>Färg</translation>
    </message>
    <message>
        <source>Opacity</source>
        <translation>Opacitet</translation>
    </message>
    <message>
        <source>Opacity per millimetre of path (0..1):</source>
        <translation>Opacitet per millimeter av strålens väg (0..1):</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;i&gt;Quiz running: the names come back afterwards.&lt;/i&gt;&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;i&gt;Quiz pågår: namnen visas igen efteråt.&lt;/i&gt;&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Also: %1</source>
        <translation>Även: %1</translation>
    </message>
    <message>
        <source>Open &amp;sample</source>
        <translation>Öppna e&amp;xempel</translation>
    </message>
    <message>
        <source>A procedural torso built into Vesalius: skin, muscle, skeleton and the main organs</source>
        <translation>En procedurellt genererad bål inbyggd i Vesalius: hud, muskler, skelett och de viktigaste organen</translation>
    </message>
    <message>
        <source>TotalSegmentator&apos;s example abdominal CT, 3 mm voxels, with 58 labelled structures (CC BY 4.0; Help &gt; About Vesalius has the attribution)</source>
        <translation>TotalSegmentators exempel-CT av buken, 3 mm voxlar, med 58 märkta strukturer (CC BY 4.0; upphovsangivelsen finns under Hjälp &gt; Om Vesalius)</translation>
    </message>
    <message>
        <source>Sample not available</source>
        <translation>Exemplet är inte tillgängligt</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hjälp</translation>
    </message>
    <message>
        <source>&amp;About Vesalius</source>
        <translation>&amp;Om Vesalius</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>Om &amp;Qt</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Redigera</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Ångra</translation>
    </message>
    <message>
        <source>Ctrl+Z</source>
        <translation>Ctrl+Z</translation>
    </message>
    <message>
        <source>Undo the last change of what is shown, ghosted or hidden (Ctrl+Z)</source>
        <translation>Ångra den senaste ändringen av vad som visas, tonas ned eller döljs (Ctrl+Z)</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Gör om</translation>
    </message>
    <message>
        <source>Ctrl+Shift+Z</source>
        <translation>Ctrl+Shift+Z</translation>
    </message>
    <message>
        <source>Redo what Undo took back (Ctrl+Shift+Z)</source>
        <translation>Gör om det som Ångra tog tillbaka (Ctrl+Shift+Z)</translation>
    </message>
    <message>
        <source>Undone (Ctrl+Shift+Z redoes it)</source>
        <translation>Ångrat (Ctrl+Shift+Z gör om det)</translation>
    </message>
    <message>
        <source>Whole body</source>
        <translation>Hela kroppen</translation>
    </message>
    <message>
        <source>Skin</source>
        <translation>Hud</translation>
    </message>
    <message>
        <source>Fat</source>
        <translation>Fett</translation>
    </message>
    <message>
        <source>Muscles</source>
        <translation>Muskler</translation>
    </message>
    <message>
        <source>Skeleton</source>
        <translation>Skelett</translation>
    </message>
    <message>
        <source>Organs</source>
        <translation>Organ</translation>
    </message>
    <message>
        <source>%1 ghosted</source>
        <translation>%1 tonas ned</translation>
    </message>
    <message>
        <source>%1 removed</source>
        <translation>%1 borta</translation>
    </message>
    <message>
        <source>Hid %1 (Ctrl+Z brings it back)</source>
        <translation>Dolde %1 (Ctrl+Z tar tillbaka den)</translation>
    </message>
    <message>
        <source>Lessons</source>
        <translation>Lektioner</translation>
    </message>
    <message>
        <source>L&amp;essons</source>
        <translation>Lekt&amp;ioner</translation>
    </message>
    <message>
        <source>Ctrl+Shift+L</source>
        <translation>Ctrl+Shift+L</translation>
    </message>
    <message>
        <source>Follow a lesson step by step, or write your own (Ctrl+Shift+L)</source>
        <translation>Följ en lektion steg för steg eller skriv en egen (Ctrl+Shift+L)</translation>
    </message>
    <message>
        <source>Could not show the lesson step</source>
        <translation>Det gick inte att visa lektionssteget</translation>
    </message>
    <message>
        <source>Pins</source>
        <translation>Nålar</translation>
    </message>
    <message>
        <source>&amp;Pins</source>
        <translation>&amp;Nålar</translation>
    </message>
    <message>
        <source>Ctrl+Shift+P</source>
        <translation>Ctrl+Shift+P</translation>
    </message>
    <message>
        <source>Your numbered pins with their notes; Shift + click places one (Ctrl+Shift+P)</source>
        <translation>Dina numrerade nålar med sina anteckningar; Shift + klick placerar en (Ctrl+Shift+P)</translation>
    </message>
    <message>
        <source>%1 pins is the most; remove one in the Pins dock first.</source>
        <translation>%1 nålar är maxantalet; ta först bort en i panelen Nålar.</translation>
    </message>
    <message>
        <source>No surface there: Shift + click on the body to place a pin.</source>
        <translation>Ingen yta där: Shift + klicka på kroppen för att placera en nål.</translation>
    </message>
    <message>
        <source>Pin %1 placed: type its note in the Pins dock.</source>
        <translation>Nål %1 placerad: skriv dess anteckning i panelen Nålar.</translation>
    </message>
    <message>
        <source>Pin %1 placed on the %2: type its note in the Pins dock.</source>
        <translation>Nål %1 placerad på %2: skriv dess anteckning i panelen Nålar.</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not in this data set.</source>
        <translation>”%1” finns inte i den här datamängden.</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Arkiv</translation>
    </message>
    <message>
        <source>&amp;Open data set...</source>
        <translation>&amp;Öppna datamängd...</translation>
    </message>
    <message>
        <source>Open a CT (file or DICOM folder) with its label map and description</source>
        <translation>Öppna en CT (fil eller DICOM-mapp) med dess segmenteringskarta och beskrivning</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>Öppna senas&amp;te</translation>
    </message>
    <message>
        <source>Open &amp;session...</source>
        <translation>Öppna sess&amp;ion...</translation>
    </message>
    <message>
        <source>Ctrl+Shift+O</source>
        <translation>Ctrl+Shift+O</translation>
    </message>
    <message>
        <source>Open session</source>
        <translation>Öppna session</translation>
    </message>
    <message>
        <source>Sessions (*.json)</source>
        <translation>Sessioner (*.json)</translation>
    </message>
    <message>
        <source>Save session &amp;as...</source>
        <translation>Spara session &amp;som...</translation>
    </message>
    <message>
        <source>Save session</source>
        <translation>Spara session</translation>
    </message>
    <message>
        <source>&amp;Export image...</source>
        <translation>&amp;Exportera bild...</translation>
    </message>
    <message>
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <source>View size</source>
        <translation>Vyns storlek</translation>
    </message>
    <message>
        <source>Export image</source>
        <translation>Exportera bild</translation>
    </message>
    <message>
        <source>Size:</source>
        <translation>Storlek:</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>PNG-bilder (*.png)</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>Exporten misslyckades</translation>
    </message>
    <message>
        <source>Could not write %1.</source>
        <translation>Det gick inte att skriva %1.</translation>
    </message>
    <message>
        <source>Saved %1 (%2 x %3)</source>
        <translation>Sparade %1 (%2 x %3)</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Avsluta</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Visa</translation>
    </message>
    <message>
        <source>View</source>
        <translation>Vy</translation>
    </message>
    <message>
        <source>&amp;Front</source>
        <translation>&amp;Framifrån</translation>
    </message>
    <message>
        <source>&amp;Back</source>
        <translation>&amp;Bakifrån</translation>
    </message>
    <message>
        <source>&amp;Left side</source>
        <translation>&amp;Vänster sida</translation>
    </message>
    <message>
        <source>&amp;Right side</source>
        <translation>&amp;Höger sida</translation>
    </message>
    <message>
        <source>&amp;Top</source>
        <translation>&amp;Ovanifrån</translation>
    </message>
    <message>
        <source>B&amp;ottom</source>
        <translation>&amp;Underifrån</translation>
    </message>
    <message>
        <source>Look at the body from this side (%1)</source>
        <translation>Se kroppen från den här sidan (%1)</translation>
    </message>
    <message>
        <source>Reset &amp;view</source>
        <translation>Återställ v&amp;y</translation>
    </message>
    <message>
        <source>Home</source>
        <translation>Home</translation>
    </message>
    <message>
        <source>Back to the front view, centred (Home)</source>
        <translation>Tillbaka till vyn framifrån, centrerad (Home)</translation>
    </message>
    <message>
        <source>Focus &amp;lens</source>
        <translation>Fokus&amp;lins</translation>
    </message>
    <message>
        <source>Ctrl+L</source>
        <translation>Ctrl+L</translation>
    </message>
    <message>
        <source>A lens that shows important structures through what covers them; drag inside to move it, drag its rim or Ctrl+wheel to resize (Ctrl+L)</source>
        <translation>En lins som visar viktiga strukturer genom det som täcker dem; dra inuti för att flytta den, dra i kanten eller använd Ctrl+hjul för att ändra storlek (Ctrl+L)</translation>
    </message>
    <message>
        <source>&amp;Labels</source>
        <translation>&amp;Etiketter</translation>
    </message>
    <message>
        <source>Ctrl+T</source>
        <translation>Ctrl+T</translation>
    </message>
    <message>
        <source>Show names with leader lines (Ctrl+T)</source>
        <translation>Visa namn med hänvisningslinjer (Ctrl+T)</translation>
    </message>
    <message>
        <source>Caption &amp;language</source>
        <translation>Namnspr&amp;åk</translation>
    </message>
    <message>
        <source>Show &amp;absent structures</source>
        <translation>Visa s&amp;aknade strukturer</translation>
    </message>
    <message>
        <source>Also list, greyed out, the structures the description names but this scan does not contain (e.g. the brain in an abdominal CT)</source>
        <translation>Lista även, i grått, de strukturer som beskrivningen nämner men som inte finns i den här undersökningen (t.ex. hjärnan i en buk-CT)</translation>
    </message>
    <message>
        <source>English (default)</source>
        <translation>Engelska (standard)</translation>
    </message>
    <message>
        <source>Latin</source>
        <translation>Latin</translation>
    </message>
    <message>
        <source>Swedish (Svenska)</source>
        <translation>Svenska</translation>
    </message>
    <message>
        <source>German (Deutsch)</source>
        <translation>Tyska (Deutsch)</translation>
    </message>
    <message>
        <source>La&amp;yout</source>
        <translation>Layou&amp;t</translation>
    </message>
    <message>
        <source>S&amp;lices</source>
        <translation>&amp;Snitt</translation>
    </message>
    <message>
        <source>Slices</source>
        <translation>Snitt</translation>
    </message>
    <message>
        <source>&amp;3D only</source>
        <translation>Endast &amp;3D</translation>
    </message>
    <message>
        <source>The 3D view alone</source>
        <translation>Bara 3D-vyn</translation>
    </message>
    <message>
        <source>&amp;Four-up</source>
        <translation>&amp;Fyra vyer</translation>
    </message>
    <message>
        <source>The 3D view with the axial, coronal and sagittal slices</source>
        <translation>3D-vyn med axialt, koronalt och sagittalt snitt</translation>
    </message>
    <message>
        <source>%1 slice large</source>
        <translation>%1 snitt i stor vy</translation>
    </message>
    <message>
        <source>One slice filling the view</source>
        <translation>Ett snitt som fyller vyn</translation>
    </message>
    <message>
        <source>One slice</source>
        <translation>Ett snitt</translation>
    </message>
    <message>
        <source>One slice filling the view: axial, coronal or sagittal</source>
        <translation>Ett snitt som fyller vyn: axialt, koronalt eller sagittalt</translation>
    </message>
    <message>
        <source>&amp;Soft tissue (W 400, L 40)</source>
        <translation>&amp;Mjukvävnad (F 400, N 40)</translation>
    </message>
    <message>
        <source>L&amp;ung (W 1500, L -600)</source>
        <translation>L&amp;unga (F 1500, N -600)</translation>
    </message>
    <message>
        <source>&amp;Bone (W 1800, L 400)</source>
        <translation>&amp;Ben (F 1800, N 400)</translation>
    </message>
    <message>
        <source>&amp;Window</source>
        <translation>&amp;Fönster</translation>
    </message>
    <message>
        <source>CT window for the slices; drag with the right button in a slice for any other</source>
        <translation>CT-fönster för snitten; dra med höger musknapp i ett snitt för att få valfritt annat</translation>
    </message>
    <message>
        <source>&amp;Filled</source>
        <translation>&amp;Fyllda</translation>
    </message>
    <message>
        <source>&amp;Outlines</source>
        <translation>&amp;Konturer</translation>
    </message>
    <message>
        <source>O&amp;ff</source>
        <translation>&amp;Av</translation>
    </message>
    <message>
        <source>&amp;Structures</source>
        <translation>&amp;Strukturer</translation>
    </message>
    <message>
        <source>How the segmented structures are drawn over the CT in the slices</source>
        <translation>Hur de segmenterade strukturerna ritas över CT-bilden i snitten</translation>
    </message>
    <message>
        <source>&amp;Labels with leader lines</source>
        <translation>&amp;Etiketter med hänvisningslinjer</translation>
    </message>
    <message>
        <source>Name the structures of every slice with labels around the body (one view: its right-click menu)</source>
        <translation>Namnge strukturerna i varje snitt med etiketter runt kroppen (för en enskild vy: dess högerklicksmeny)</translation>
    </message>
    <message>
        <source>Slice &amp;planes in 3D</source>
        <translation>Snitt&amp;plan i 3D</translation>
    </message>
    <message>
        <source>Outline the three slice planes in the 3D view</source>
        <translation>Rita konturerna av de tre snittplanen i 3D-vyn</translation>
    </message>
    <message>
        <source>Window</source>
        <translation>Fönster</translation>
    </message>
    <message>
        <source>CT window of the slices (right-drag in a slice: any window)</source>
        <translation>Snittens CT-fönster (dra med höger knapp i ett snitt: valfritt fönster)</translation>
    </message>
    <message>
        <source>Structures</source>
        <translation>Strukturer</translation>
    </message>
    <message>
        <source>Structures in the slices: filled, outlines or off</source>
        <translation>Strukturer i snitten: fyllda, konturer eller av</translation>
    </message>
    <message>
        <source>&amp;Interface language</source>
        <translation>&amp;Gränssnittets språk</translation>
    </message>
    <message>
        <source>System language (%1)</source>
        <translation>Systemets språk (%1)</translation>
    </message>
    <message>
        <source>Interface language: %1</source>
        <translation>Gränssnittets språk: %1</translation>
    </message>
    <message>
        <source>System language</source>
        <translation>Systemets språk</translation>
    </message>
    <message>
        <source>Focus lens: %1 shows through what covers it. Drag inside the lens to move it, its rim to resize it.</source>
        <translation>Fokuslins: %1 syns genom det som täcker den. Dra inuti linsen för att flytta den, i kanten för att ändra storlek.</translation>
    </message>
    <message>
        <source>Focus lens: organs and vessels show through skin, muscle and bone. Select a structure (click it or its label) to see it through the organs in front.</source>
        <translation>Fokuslins: organ och kärl syns genom hud, muskler och skelett. Välj en struktur (klicka på den eller dess etikett) för att se den genom organen framför.</translation>
    </message>
</context>
<context>
    <name>ves::OpenDatasetDialog</name>
    <message>
        <source>Open data set</source>
        <translation>Öppna datamängd</translation>
    </message>
    <message>
        <source>Volumes (*.nii *.nii.gz *.hdr *.img *.mha *.mhd *.nrrd *.nhdr *.vti);;All files (*)</source>
        <translation>Volymer (*.nii *.nii.gz *.hdr *.img *.mha *.mhd *.nrrd *.nhdr *.vti);;Alla filer (*)</translation>
    </message>
    <message>
        <source>Volumes (*.nii *.nii.gz *.hdr *.img *.mha *.mhd *.nrrd *.nhdr *.vti *.dcm DICOMDIR);;All files (*)</source>
        <translation>Volymer (*.nii *.nii.gz *.hdr *.img *.mha *.mhd *.nrrd *.nhdr *.vti *.dcm DICOMDIR);;Alla filer (*)</translation>
    </message>
    <message>
        <source>&amp;CT:</source>
        <translation>&amp;CT:</translation>
    </message>
    <message>
        <source>A CT file, a DICOM folder, slice or DICOMDIR, or a TotalSegmentator folder holding ct.nii.gz</source>
        <translation>En CT-fil, en DICOM-mapp, ett DICOM-snitt eller en DICOMDIR, eller en TotalSegmentator-mapp som innehåller ct.nii.gz</translation>
    </message>
    <message>
        <source>&amp;Label map:</source>
        <translation>&amp;Segmenteringskarta:</translation>
    </message>
    <message>
        <source>A label map, or a folder of one-structure masks (optional)</source>
        <translation>En segmenteringskarta eller en mapp med masker, en per struktur (valfritt)</translation>
    </message>
    <message>
        <source>&amp;Names:</source>
        <translation>&amp;Namn:</translation>
    </message>
    <message>
        <source>An anatomy description (.xml) or a TotalSegmentator class list (optional)</source>
        <translation>En anatomibeskrivning (.xml) eller en klasslista från TotalSegmentator (valfritt)</translation>
    </message>
    <message>
        <source>Descriptions (*.xml *.tsv *.txt);;All files (*)</source>
        <translation>Beskrivningar (*.xml *.tsv *.txt);;Alla filer (*)</translation>
    </message>
    <message>
        <source>File...</source>
        <translation>Fil...</translation>
    </message>
    <message>
        <source>Folder...</source>
        <translation>Mapp...</translation>
    </message>
</context>
<context>
    <name>ves::PinPanel</name>
    <message>
        <source>Shift + click a surface in the view to place a numbered pin, then type its note here. Pins are saved with the session and shown in exported images.</source>
        <translation>Shift + klicka på en yta i vyn för att placera en numrerad nål och skriv sedan dess anteckning här. Nålar sparas med sessionen och visas i exporterade bilder.</translation>
    </message>
    <message>
        <source>Pin</source>
        <translation>Nål</translation>
    </message>
    <message>
        <source>On</source>
        <translation>På</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>Anteckning</translation>
    </message>
    <message>
        <source>Double-click a note to edit it</source>
        <translation>Dubbelklicka på en anteckning för att redigera den</translation>
    </message>
    <message>
        <source>&amp;Remove</source>
        <translation>&amp;Ta bort</translation>
    </message>
    <message>
        <source>Remove the selected pins (Delete)</source>
        <translation>Ta bort de markerade nålarna (Delete)</translation>
    </message>
    <message>
        <source>Remove &amp;all</source>
        <translation>Ta bort a&amp;lla</translation>
    </message>
    <message>
        <source>Remove every pin</source>
        <translation>Ta bort alla nålar</translation>
    </message>
</context>
<context>
    <name>ves::QuizPanel</name>
    <message>
        <source>How many questions the quiz asks. With fewer structures in view, they come up again once every one was asked.</source>
        <translation>Hur många frågor quizet ställer. Finns det färre strukturer i vyn kommer de tillbaka när alla har frågats.</translation>
    </message>
    <message>
        <source>Names</source>
        <translation>Namn</translation>
    </message>
    <message>
        <source>Clicks</source>
        <translation>Klick</translation>
    </message>
    <message>
        <source>Mixed</source>
        <translation>Blandat</translation>
    </message>
    <message>
        <source>Names: a structure is highlighted, pick its name. Clicks: a structure is named, click it in the view. Mixed: both.</source>
        <translation>Namn: en struktur markeras, välj dess namn. Klick: en struktur namnges, klicka på den i vyn. Blandat: båda.</translation>
    </message>
    <message>
        <source>3D view</source>
        <translation>3D-vy</translation>
    </message>
    <message>
        <source>Slices</source>
        <translation>Snitt</translation>
    </message>
    <message>
        <source>3D view and slices</source>
        <translation>3D-vy och snitt</translation>
    </message>
    <message>
        <source>Where the questions are asked: in the 3D view, on CT slices through the structure (the slice is shown large), or half of each.</source>
        <translation>Var frågorna ställs: i 3D-vyn, på CT-snitt genom strukturen (snittet visas stort) eller hälften av varje.</translation>
    </message>
    <message>
        <source>All structures in view</source>
        <translation>Alla strukturer i vyn</translation>
    </message>
    <message>
        <source>&amp;Open...</source>
        <translation>&amp;Öppna...</translation>
    </message>
    <message>
        <source>Open a question set a teacher wrote: the structures to ask about, and how</source>
        <translation>Öppna en frågeuppsättning som en lärare har skrivit: vilka strukturer som ska frågas om, och hur</translation>
    </message>
    <message>
        <source>C&amp;lear</source>
        <translation>Re&amp;nsa</translation>
    </message>
    <message>
        <source>Ask about every structure in view again</source>
        <translation>Fråga om alla strukturer i vyn igen</translation>
    </message>
    <message>
        <source>Open question set</source>
        <translation>Öppna frågeuppsättning</translation>
    </message>
    <message>
        <source>Question sets (*.json)</source>
        <translation>Frågeuppsättningar (*.json)</translation>
    </message>
    <message>
        <source>Question set:</source>
        <translation>Frågeuppsättning:</translation>
    </message>
    <message>
        <source>&amp;Questions:</source>
        <translation>&amp;Frågor:</translation>
    </message>
    <message>
        <source>&amp;Ask for:</source>
        <translation>Fråga &amp;efter:</translation>
    </message>
    <message>
        <source>&amp;Where:</source>
        <translation>&amp;Var:</translation>
    </message>
    <message>
        <source>&amp;Start quiz</source>
        <translation>&amp;Starta quiz</translation>
    </message>
    <message>
        <source>Start a quiz on the structures visible in the view. Labels are hidden while it runs.</source>
        <translation>Starta ett quiz om strukturerna som syns i vyn. Etiketterna döljs medan det pågår.</translation>
    </message>
    <message>
        <source>S&amp;top</source>
        <translation>S&amp;toppa</translation>
    </message>
    <message>
        <source>End the quiz now and review the answers given so far.</source>
        <translation>Avsluta quizet nu och gå igenom svaren hittills.</translation>
    </message>
    <message>
        <source>Answer with this name (key %1).</source>
        <translation>Svara med det här namnet (tangent %1).</translation>
    </message>
    <message>
        <source>Click the structure in the view.</source>
        <translation>Klicka på strukturen i vyn.</translation>
    </message>
    <message>
        <source>I don&apos;t &amp;know</source>
        <translation>Jag vet &amp;inte</translation>
    </message>
    <message>
        <source>Give up on this question and see the answer (counts as a mistake).</source>
        <translation>Ge upp den här frågan och se svaret (räknas som fel).</translation>
    </message>
    <message>
        <source>Next question</source>
        <translation>Nästa fråga</translation>
    </message>
    <message>
        <source>Go on to the next question (Enter).</source>
        <translation>Gå vidare till nästa fråga (Enter).</translation>
    </message>
    <message>
        <source>&amp;Forget my progress</source>
        <translation>&amp;Glöm mina framsteg</translation>
    </message>
    <message>
        <source>Start afresh: forget which structures you knew and which you missed</source>
        <translation>Börja om från början: glöm vilka strukturer du kunde och vilka du missade</translation>
    </message>
    <message>
        <source>Your mistakes. Select one to highlight the right structure in the view.</source>
        <translation>Dina fel. Välj ett för att markera rätt struktur i vyn.</translation>
    </message>
    <message>
        <source>Test yourself on the structures in the view.</source>
        <translation>Testa dig själv på strukturerna i vyn.</translation>
    </message>
    <message>
        <source>Structures you miss come back sooner, in this quiz and the next ones.</source>
        <translation>Strukturer du missar kommer tillbaka tidigare, i det här quizet och i kommande.</translation>
    </message>
    <message>
        <source>You have practised 1 structure</source>
        <translation>Du har övat på 1 struktur</translation>
    </message>
    <message>
        <source>You have practised %1 structures</source>
        <translation>Du har övat på %1 strukturer</translation>
    </message>
    <message>
        <source>none is due for review.</source>
        <translation>ingen behöver repeteras nu.</translation>
    </message>
    <message>
        <source>1 is due for review and asked first.</source>
        <translation>1 behöver repeteras och frågas först.</translation>
    </message>
    <message>
        <source>%1 are due for review and asked first.</source>
        <translation>%1 behöver repeteras och frågas först.</translation>
    </message>
    <message>
        <source>Could not open the question set: %1</source>
        <translation>Det gick inte att öppna frågeuppsättningen: %1</translation>
    </message>
    <message>
        <source>None of the structures of &quot;%1&quot; is in this data set.</source>
        <translation>Ingen av strukturerna i ”%1” finns i den här datamängden.</translation>
    </message>
    <message>
        <source>There is no labelled structure large enough on a slice to ask about. Show some structures and start again.</source>
        <translation>Det finns ingen märkt struktur som är tillräckligt stor i ett snitt för att fråga om. Visa några strukturer och börja om.</translation>
    </message>
    <message>
        <source>There is no labelled structure in the view to ask about. Show some structures and start again.</source>
        <translation>Det finns ingen märkt struktur i vyn att fråga om. Visa några strukturer och börja om.</translation>
    </message>
    <message>
        <source>Not in this data set, so not asked: %1.</source>
        <translation>Finns inte i den här datamängden och frågas därför inte: %1.</translation>
    </message>
    <message>
        <source>Question %1 of %2</source>
        <translation>Fråga %1 av %2</translation>
    </message>
    <message>
        <source>axial</source>
        <translation>axiala</translation>
    </message>
    <message>
        <source>coronal</source>
        <translation>koronala</translation>
    </message>
    <message>
        <source>sagittal</source>
        <translation>sagittala</translation>
    </message>
    <message>
        <source>What is the structure outlined in this %1 slice?</source>
        <translation>Vilken struktur är konturmarkerad i det här %1 snittet?</translation>
    </message>
    <message>
        <source>What is the highlighted structure?</source>
        <translation>Vilken struktur är markerad?</translation>
    </message>
    <message>
        <source>Find in this %1 slice: %2</source>
        <translation>Hitta i det här %1 snittet: %2</translation>
    </message>
    <message>
        <source>Find: %1</source>
        <translation>Hitta: %1</translation>
    </message>
    <message>
        <source>Correct: %1.</source>
        <translation>Rätt: %1.</translation>
    </message>
    <message>
        <source>The answer: %1.</source>
        <translation>Svaret: %1.</translation>
    </message>
    <message>
        <source>Not quite: this is %1, not %2.</source>
        <translation>Inte riktigt: det här är %1, inte %2.</translation>
    </message>
    <message>
        <source>Not quite: the click hit no structure. %1 is highlighted now.</source>
        <translation>Inte riktigt: klicket träffade ingen struktur. Nu markeras %1.</translation>
    </message>
    <message>
        <source>Not quite: you clicked %1. %2 is highlighted now.</source>
        <translation>Inte riktigt: du klickade på %1. Nu markeras %2.</translation>
    </message>
    <message>
        <source>Quiz finished.</source>
        <translation>Quizet är klart.</translation>
    </message>
    <message>
        <source>Quiz stopped.</source>
        <translation>Quizet avbröts.</translation>
    </message>
    <message>
        <source>Start again for a new set of questions.</source>
        <translation>Börja om för en ny omgång frågor.</translation>
    </message>
    <message>
        <source>Final score: %1 of %2 right (%3%)</source>
        <translation>Slutresultat: %1 av %2 rätt (%3 %)</translation>
    </message>
    <message>
        <source>Score: %1 of %2 right</source>
        <translation>Resultat: %1 av %2 rätt</translation>
    </message>
    <message>
        <source>No question was answered.</source>
        <translation>Ingen fråga besvarades.</translation>
    </message>
    <message>
        <source>No mistakes: well done.</source>
        <translation>Inga fel: bra jobbat.</translation>
    </message>
    <message>
        <source>Mistakes to review:</source>
        <translation>Fel att gå igenom:</translation>
    </message>
    <message>
        <source>no answer</source>
        <translation>inget svar</translation>
    </message>
    <message>
        <source>nothing</source>
        <translation>ingenting</translation>
    </message>
    <message>
        <source>%1. Highlighted: %2. Your answer: %3.</source>
        <translation>%1. Markerad: %2. Ditt svar: %3.</translation>
    </message>
    <message>
        <source>%1. Find: %2. You clicked: %3.</source>
        <translation>%1. Hitta: %2. Du klickade på: %3.</translation>
    </message>
</context>
<context>
    <name>ves::RenderSettings</name>
    <message>
        <source>on</source>
        <translation>på</translation>
    </message>
    <message>
        <source>off</source>
        <translation>av</translation>
    </message>
    <message>
        <source>smooth</source>
        <translation>utjämnad</translation>
    </message>
    <message>
        <source>voxel</source>
        <translation>voxel</translation>
    </message>
    <message>
        <source>None (flat)</source>
        <translation>Ingen (platt)</translation>
    </message>
    <message>
        <source>Blinn-Phong</source>
        <translation>Blinn-Phong</translation>
    </message>
    <message>
        <source>Tone (textbook)</source>
        <translation>Ton (lärobok)</translation>
    </message>
    <message>
        <source>Front to back</source>
        <translation>Framifrån och bakåt</translation>
    </message>
    <message>
        <source>Importance-aware</source>
        <translation>Betydelsestyrd</translation>
    </message>
    <message>
        <source>Overall st&amp;rength</source>
        <translation>Total st&amp;yrka</translation>
    </message>
    <message>
        <source>How strongly importance decides what shows through; 0 looks exactly like front to back (global weight).</source>
        <translation>Hur starkt betydelsen avgör vad som syns igenom; 0 ser ut precis som framifrån och bakåt (global vikt).</translation>
    </message>
    <message>
        <source>By de&amp;nsity</source>
        <translation>Efter &amp;täthet</translation>
    </message>
    <message>
        <source>Dense tissue (bone, contrast-filled vessels) counts as important and shows through (intensity weight).</source>
        <translation>Tät vävnad (ben, kontrastfyllda kärl) räknas som viktig och syns igenom (intensitetsvikt).</translation>
    </message>
    <message>
        <source>By &amp;edges</source>
        <translation>Efter &amp;kanter</translation>
    </message>
    <message>
        <source>Places where the tissue changes abruptly, such as organ boundaries, count as important (gradient weight).</source>
        <translation>Ställen där vävnaden ändras abrupt, som organgränser, räknas som viktiga (gradientvikt).</translation>
    </message>
    <message>
        <source>&amp;By outline</source>
        <translation>Efter k&amp;ontur</translation>
    </message>
    <message>
        <source>Outlines, surfaces seen edge-on, count as important, so contours show through (silhouette weight; see Outlines).</source>
        <translation>Konturer, alltså ytor som ses från kanten, räknas som viktiga, så att konturer syns igenom (silhuettvikt; se Konturer).</translation>
    </message>
    <message>
        <source>By &amp;structure</source>
        <translation>Efter &amp;struktur</translation>
    </message>
    <message>
        <source>Each structure&apos;s own importance counts: right-click a structure in the tree to set it (segment weight; needs a label map).</source>
        <translation>Varje strukturs egen betydelse räknas: högerklicka på en struktur i trädet för att ställa in den (segmentvikt; kräver en segmenteringskarta).</translation>
    </message>
    <message>
        <source>Bac&amp;kground</source>
        <translation>Bak&amp;grund</translation>
    </message>
    <message>
        <source>How important the background behind the body is: above 0 it shows through unimportant tissue (background weight).</source>
        <translation>Hur viktig bakgrunden bakom kroppen är: över 0 syns den igenom oviktig vävnad (bakgrundsvikt).</translation>
    </message>
    <message>
        <source>Outline s&amp;tarts at</source>
        <translation>Kontur&amp;en börjar vid</translation>
    </message>
    <message>
        <source>How far a surface must turn away from you before it counts as outline: 0 counts every surface, 1 only those seen exactly edge-on (s1, of 1 - |V.N|).</source>
        <translation>Hur långt en yta måste vändas bort från dig innan den räknas som kontur: 0 räknar alla ytor, 1 bara de som ses exakt från kanten (s1, av 1 - |V.N|).</translation>
    </message>
    <message>
        <source>Outline &amp;full at</source>
        <translation>Konturen &amp;full vid</translation>
    </message>
    <message>
        <source>How far a surface must turn away before its outline is at full strength; above 1 it never is, which keeps outlines faint (s2, of 1 - |V.N|).</source>
        <translation>Hur långt en yta måste vändas bort innan dess kontur har full styrka; över 1 når den aldrig dit, vilket håller konturerna svaga (s2, av 1 - |V.N|).</translation>
    </message>
    <message>
        <source>Edge &amp;selectivity</source>
        <translation>Kantse&amp;lektivitet</translation>
    </message>
    <message>
        <source>How much weaker boundaries count in outlines: near 0 soft boundaries are outlined as strongly as sharp ones, higher values outline only sharp ones such as bone (p, the exponent of the gradient).</source>
        <translation>Hur mycket svagare gränser räknas i konturer: nära 0 får mjuka gränser lika starka konturer som skarpa, högre värden ger konturer bara vid skarpa gränser som ben (p, gradientens exponent).</translation>
    </message>
    <message>
        <source>&amp;Lighting</source>
        <translation>&amp;Belysning</translation>
    </message>
    <message>
        <source>How surfaces are lit. None: flat colours, no light or shadow. Blinn-Phong: lit by a lamp at your eye, with glossy highlights, like a photograph. Tone shading: warm colours where the light falls and cool ones where it does not, like a textbook illustration.</source>
        <translation>Hur ytorna belyses. Ingen: platta färger, inget ljus eller skugga. Blinn-Phong: belysta av en lampa vid ditt öga, med glansiga högdagrar, som ett fotografi. Tonskuggning: varma färger där ljuset faller och kalla där det inte gör det, som en läroboksillustration.</translation>
    </message>
    <message>
        <source>&amp;Ambient light</source>
        <translation>&amp;Omgivningsljus</translation>
    </message>
    <message>
        <source>Light that reaches every surface, even those facing away from the lamp: higher values flatten the image, lower ones deepen the shadows (ambient term, a factor).</source>
        <translation>Ljus som når alla ytor, även de som är vända bort från lampan: högre värden gör bilden plattare, lägre fördjupar skuggorna (ambient term, en faktor).</translation>
    </message>
    <message>
        <source>&amp;Direct light</source>
        <translation>&amp;Direkt ljus</translation>
    </message>
    <message>
        <source>How much brighter surfaces facing the lamp are than those turned away; with tone shading, how strongly the warm and cool tones show (diffuse term, a factor).</source>
        <translation>Hur mycket ljusare ytor som är vända mot lampan är än de som är vända bort; med tonskuggning, hur starkt de varma och kalla tonerna syns (diffus term, en faktor).</translation>
    </message>
    <message>
        <source>&amp;Highlights</source>
        <translation>&amp;Högdagrar</translation>
    </message>
    <message>
        <source>Brightness of the white glossy highlights that make surfaces look wet; 0 gives matt surfaces (specular term, a factor).</source>
        <translation>Ljusstyrkan hos de vita, glansiga högdagrarna som får ytor att se våta ut; 0 ger matta ytor (spekulär term, en faktor).</translation>
    </message>
    <message>
        <source>Highlight &amp;focus</source>
        <translation>Högdagrarnas &amp;skärpa</translation>
    </message>
    <message>
        <source>Small values spread the highlights into broad soft sheens, large values shrink them to small sharp spots (shininess, the Blinn-Phong exponent).</source>
        <translation>Små värden sprider ut högdagrarna till breda, mjuka glansytor, stora värden krymper dem till små, skarpa fläckar (glansighet, Blinn-Phong-exponenten).</translation>
    </message>
    <message>
        <source>&amp;Warm tone</source>
        <translation>&amp;Varm ton</translation>
    </message>
    <message>
        <source>Tone shading: the colour mixed into surfaces facing the light (an orange by default).</source>
        <translation>Tonskuggning: färgen som blandas in i ytor som är vända mot ljuset (en orange ton som standard).</translation>
    </message>
    <message>
        <source>Warm: own &amp;colour</source>
        <translation>Varm: egen &amp;färg</translation>
    </message>
    <message>
        <source>Tone shading: how much of the structure&apos;s own colour shows on the side facing the light; 0 shows only the warm tone there (beta).</source>
        <translation>Tonskuggning: hur mycket av strukturens egen färg som syns på sidan mot ljuset; 0 visar bara den varma tonen där (beta).</translation>
    </message>
    <message>
        <source>C&amp;ool tone</source>
        <translation>&amp;Kall ton</translation>
    </message>
    <message>
        <source>Tone shading: the colour mixed into surfaces turned away from the light (a blue by default).</source>
        <translation>Tonskuggning: färgen som blandas in i ytor som är vända bort från ljuset (en blå ton som standard).</translation>
    </message>
    <message>
        <source>Cool: own colo&amp;ur</source>
        <translation>Kall: egen fä&amp;rg</translation>
    </message>
    <message>
        <source>Tone shading: how much of the structure&apos;s own colour shows on the side turned away from the light; 0 shows only the cool tone there (alpha).</source>
        <translation>Tonskuggning: hur mycket av strukturens egen färg som syns på sidan bort från ljuset; 0 visar bara den kalla tonen där (alfa).</translation>
    </message>
    <message>
        <source>La&amp;yering</source>
        <translation>&amp;Skiktning</translation>
    </message>
    <message>
        <source>Front to back (dvr): what is nearer hides what lies behind it, as in a photograph. Importance-aware: important structures show through less important ones in front of them (inside the focus lens when it is on), as in the thesis; the weights say what counts as important.</source>
        <translation>Framifrån och bakåt (dvr): det som är närmare döljer det som ligger bakom, som i ett fotografi. Betydelsestyrd: viktiga strukturer syns igenom mindre viktiga framför dem (inuti fokuslinsen när den är på), som i avhandlingen; vikterna anger vad som räknas som viktigt.</translation>
    </message>
    <message>
        <source>Outline &amp;darkness</source>
        <translation>Konturernas &amp;mörkhet</translation>
    </message>
    <message>
        <source>How dark outlines are drawn, with either layering; 0 draws none, about 8 draws them nearly black (rho).</source>
        <translation>Hur mörka konturerna ritas, oavsett skiktning; 0 ritar inga, omkring 8 ritar dem nästan svarta (rho).</translation>
    </message>
    <message>
        <source>S&amp;harp edge at</source>
        <translation>S&amp;karp kant vid</translation>
    </message>
    <message>
        <source>How abrupt a change of CT value counts as a fully sharp edge, in HU per millimetre: lower values make more boundaries count as sharp, for outlines and for importance by edges.</source>
        <translation>Hur abrupt en förändring av CT-värdet måste vara för att räknas som en helt skarp kant, i HU per millimeter: lägre värden gör att fler gränser räknas som skarpa, för konturer och för betydelse efter kanter.</translation>
    </message>
    <message>
        <source>Samples per &amp;voxel</source>
        <translation>Sampel per &amp;voxel</translation>
    </message>
    <message>
        <source>How finely each ray samples the scan: more gives smoother surfaces without rings or banding, fewer is faster.</source>
        <translation>Hur tätt varje stråle samplar undersökningen: fler ger jämnare ytor utan ringar eller bandning, färre går snabbare.</translation>
    </message>
    <message>
        <source>Stop rays at &amp;opacity</source>
        <translation>Stoppa strålar vid &amp;opacitet</translation>
    </message>
    <message>
        <source>A ray stops once what it passed is this opaque (1: only when it lets nothing through). Lower is faster, but may lose faint detail behind (early ray termination).</source>
        <translation>En stråle stoppas när det den passerat är så här ogenomskinligt (1: först när det inte släpper igenom något). Lägre går snabbare men kan tappa svaga detaljer bakom (tidig strålterminering).</translation>
    </message>
    <message>
        <source>&amp;Jitter ray starts</source>
        <translation>Sl&amp;umpa strålstarter</translation>
    </message>
    <message>
        <source>Starts each pixel&apos;s ray at a slightly different depth, which turns wood-grain rings on surfaces into fine, barely visible noise.</source>
        <translation>Startar varje pixels stråle på ett något annorlunda djup, vilket förvandlar ådringsliknande ringar på ytorna till fint, knappt synligt brus.</translation>
    </message>
    <message>
        <source>Skip empty s&amp;pace</source>
        <translation>Hoppa över tom &amp;rymd</translation>
    </message>
    <message>
        <source>Jumps over empty or hidden regions: faster, and changes no pixel.</source>
        <translation>Hoppar över tomma eller dolda områden: snabbare, och ändrar ingen pixel.</translation>
    </message>
    <message>
        <source>Smooth structure &amp;boundaries</source>
        <translation>Jämna ut struktur&amp;gränser</translation>
    </message>
    <message>
        <source>Rounds off the blocky voxel steps on the surfaces of structures (smooth), which otherwise look terraced (voxel); needs a label map.</source>
        <translation>Rundar av de kantiga voxelstegen på strukturernas ytor (utjämnad), som annars ser terrasserade ut (voxel); kräver en segmenteringskarta.</translation>
    </message>
    <message>
        <source>Drag resol&amp;ution</source>
        <translation>Upplösning vid &amp;dragning</translation>
    </message>
    <message>
        <source>Share of the window&apos;s resolution drawn while you rotate, pan or zoom: lower keeps the view moving smoothly, the full image follows when you stop.</source>
        <translation>Andel av fönstrets upplösning som ritas medan du roterar, panorerar eller zoomar: lägre håller vyn följsam, hela bilden kommer när du slutar.</translation>
    </message>
    <message>
        <source>Drag sa&amp;mples</source>
        <translation>Sa&amp;mpel vid dragning</translation>
    </message>
    <message>
        <source>Share of the samples per voxel used while you rotate, pan or zoom: lower is faster and coarser.</source>
        <translation>Andel av samplen per voxel som används medan du roterar, panorerar eller zoomar: lägre är snabbare och grövre.</translation>
    </message>
    <message>
        <source>Back&amp;ground</source>
        <translation>&amp;Bakgrund</translation>
    </message>
    <message>
        <source>The colour behind the body.</source>
        <translation>Färgen bakom kroppen.</translation>
    </message>
    <message>
        <source>Importance weights for importance-aware composition: what counts as important.</source>
        <translation>Betydelsevikter för betydelsestyrd komposition: vad som räknas som viktigt.</translation>
    </message>
    <message>
        <source>Silhouetteness |g|^p * smoothstep(s1, s2, 1 - |V.N|): where outlines start, where they are full, and how selective they are for sharp edges.</source>
        <translation>Silhuettgrad |g|^p * smoothstep(s1, s2, 1 - |V.N|): var konturerna börjar, var de har full styrka och hur selektiva de är för skarpa kanter.</translation>
    </message>
</context>
<context>
    <name>ves::RenderSettingsPanel</name>
    <message>
        <source>&amp;Textbook: tone-shaded, outlined</source>
        <translation>&amp;Lärobok: tonskuggad, med konturer</translation>
    </message>
    <message>
        <source>Like a textbook illustration: warm and cool tones instead of light and shadow, and dark outlines along the edges of structures. Quality settings and the background are kept.</source>
        <translation>Som en läroboksillustration: varma och kalla toner i stället för ljus och skugga, och mörka konturer längs strukturernas kanter. Kvalitetsinställningar och bakgrund behålls.</translation>
    </message>
    <message>
        <source>&amp;Photographic: lit, glossy (Blinn-Phong)</source>
        <translation>&amp;Fotografisk: belyst, glansig (Blinn-Phong)</translation>
    </message>
    <message>
        <source>Like a photograph: a lamp at your eye with glossy highlights, nearer structures hiding those behind. Quality settings and the background are kept.</source>
        <translation>Som ett fotografi: en lampa vid ditt öga med glansiga högdagrar, och närmare strukturer döljer dem bakom. Kvalitetsinställningar och bakgrund behålls.</translation>
    </message>
    <message>
        <source>&amp;Importance: organs show through (thesis)</source>
        <translation>B&amp;etydelse: organen syns igenom (avhandling)</translation>
    </message>
    <message>
        <source>The thesis look: tone shading, and important structures showing through less important ones in front of them (set a structure&apos;s importance by right-clicking it in the tree). Quality settings and the background are kept.</source>
        <translation>Avhandlingens utseende: tonskuggning, och viktiga strukturer som syns igenom mindre viktiga framför dem (ställ in en strukturs betydelse genom att högerklicka på den i trädet). Kvalitetsinställningar och bakgrund behålls.</translation>
    </message>
    <message>
        <source>R&amp;eset to defaults</source>
        <translation>&amp;Återställ standardvärden</translation>
    </message>
    <message>
        <source>Every render setting back to its default, quality and background included.</source>
        <translation>Alla renderingsinställningar tillbaka till standardvärdena, även kvalitet och bakgrund.</translation>
    </message>
    <message>
        <source>Lighting</source>
        <translation>Belysning</translation>
    </message>
    <message>
        <source>Seeing through</source>
        <translation>Genomsikt</translation>
    </message>
    <message>
        <source>Nothing counts as important (overall strength 0 or every weight 0): this looks like front to back.</source>
        <translation>Ingenting räknas som viktigt (total styrka 0 eller alla vikter 0): det här ser ut som framifrån och bakåt.</translation>
    </message>
    <message>
        <source>Outlines</source>
        <translation>Konturer</translation>
    </message>
    <message>
        <source>Quality and speed</source>
        <translation>Kvalitet och hastighet</translation>
    </message>
    <message>
        <source>View</source>
        <translation>Vy</translation>
    </message>
</context>
<context>
    <name>ves::Samples</name>
    <message>
        <source>Abdominal CT (TotalSegmentator)</source>
        <translation>Buk-CT (TotalSegmentator)</translation>
    </message>
    <message>
        <source>Torso phantom</source>
        <translation>Bålfantom</translation>
    </message>
</context>
<context>
    <name>ves::SceneCanvas</name>
    <message>
        <source>Labels are switched off: %1</source>
        <translation>Etiketterna är avstängda: %1</translation>
    </message>
    <message>
        <source>The 3D view cannot be shown.

%1</source>
        <translation>3D-vyn kan inte visas.

%1</translation>
    </message>
    <message>
        <source>OpenGL is not available.</source>
        <translation>OpenGL är inte tillgängligt.</translation>
    </message>
</context>
<context>
    <name>ves::SegmentCaption</name>
    <message>
        <source>Label %1</source>
        <translation>Segment %1</translation>
    </message>
</context>
<context>
    <name>ves::SliceView</name>
    <message>
        <source>No data</source>
        <translation>Inga data</translation>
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
        <translation>%1 = %2 mm   snitt %3 / %4</translation>
    </message>
    <message>
        <source>W %1  L %2</source>
        <translation>F %1  N %2</translation>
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
        <translation>Återställ zoom (dubbelklicka)</translation>
    </message>
    <message>
        <source>&amp;Labels with leader lines here</source>
        <translation>&amp;Etiketter med hänvisningslinjer här</translation>
    </message>
</context>
</TS>
