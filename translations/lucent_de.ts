<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de">
<context>
    <name>Commands</name>
    <message>
        <location filename="../app/commands/DeleteNodeCommand.cpp" line="+13"/>
        <source>Delete &quot;%1&quot;</source>
        <translation>„%1“ löschen</translation>
    </message>
    <message>
        <location filename="../app/commands/DuplicateNodeCommand.cpp" line="+31"/>
        <source>%1 (copy)</source>
        <translation>%1 (Kopie)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Duplicate &quot;%1&quot;</source>
        <translation>„%1“ duplizieren</translation>
    </message>
    <message>
        <location filename="../app/commands/RenameNodeCommand.cpp" line="+12"/>
        <source>Rename &quot;%1&quot; to &quot;%2&quot;</source>
        <translation>„%1“ in „%2“ umbenennen</translation>
    </message>
    <message>
        <location filename="../app/commands/ReparentNodeCommand.cpp" line="+51"/>
        <source>Reparent &quot;%1&quot;</source>
        <translation>„%1“ umhängen</translation>
    </message>
    <message>
        <location filename="../app/commands/SetMaterialFactorCommand.cpp" line="+20"/>
        <source>Edit material &quot;%1&quot;</source>
        <translation>Material „%1“ bearbeiten</translation>
    </message>
    <message>
        <location filename="../app/commands/SetTransformCommand.cpp" line="+15"/>
        <source>Transform &quot;%1&quot;</source>
        <translation>„%1“ transformieren</translation>
    </message>
    <message>
        <location filename="../app/commands/SetVoxelGridCommand.cpp" line="+12"/>
        <source>Change voxel grid</source>
        <translation>Voxelgitter ändern</translation>
    </message>
    <message>
        <location filename="../app/commands/RecordCameraPathCommand.cpp" line="+39"/>
        <source>Record camera path &quot;%1&quot;</source>
        <translation>Kamerapfad „%1“ aufzeichnen</translation>
    </message>
    <message>
        <location filename="../app/commands/SetRenderSettingsCommand.cpp" line="+14"/>
        <source>Change exposure</source>
        <translation>Belichtung ändern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Change tonemapper</source>
        <translation>Tonemapper ändern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Switch shadows</source>
        <translation>Schatten umschalten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Change shadow map size</source>
        <translation>Schattenkartengröße ändern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Switch ray-traced shadows</source>
        <translation>Raytracing-Schatten umschalten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Switch global illumination</source>
        <translation>Globale Beleuchtung umschalten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Change cone trace scale</source>
        <translation>Cone-Tracing-Maßstab ändern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Change temporal frames</source>
        <translation>Zeitliche Bilder ändern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Switch bloom</source>
        <translation>Bloom umschalten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Change bloom threshold</source>
        <translation>Bloom-Schwelle ändern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Change bloom strength</source>
        <translation>Bloom-Stärke ändern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Switch ambient occlusion</source>
        <translation>Umgebungsverdeckung umschalten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Change ambient occlusion radius</source>
        <translation>Radius der Umgebungsverdeckung ändern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Change ambient occlusion intensity</source>
        <translation>Stärke der Umgebungsverdeckung ändern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Switch frustum culling</source>
        <translation>Frustum-Culling umschalten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Switch selection highlight</source>
        <translation>Auswahlhervorhebung umschalten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Switch temporal anti-aliasing</source>
        <translation>Temporales Anti-Aliasing umschalten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Change render scale</source>
        <translation>Renderskalierung ändern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Switch reflections</source>
        <translation>Spiegelungen umschalten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Change reflection distance</source>
        <translation>Spiegelungsreichweite ändern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Change reflection roughness limit</source>
        <translation>Rauheitsgrenze der Spiegelungen ändern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Switch atmosphere</source>
        <translation>Atmosphäre umschalten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Switch volumetric light</source>
        <translation>Volumetrisches Licht umschalten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Change fog density</source>
        <translation>Nebeldichte ändern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Change fog anisotropy</source>
        <translation>Nebelanisotropie ändern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Switch order-independent transparency</source>
        <translation>Reihenfolgeunabhängige Transparenz umschalten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Switch occlusion culling</source>
        <translation>Verdeckungs-Culling umschalten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Switch multi-draw indirect</source>
        <translation>Multi-Draw-Indirect umschalten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Switch hierarchical reflection march</source>
        <translation>Hierarchischen Reflexionsmarsch umschalten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Change render settings</source>
        <translation>Rendereinstellungen ändern</translation>
    </message>
</context>
<context>
    <name>GltfpackOptimizer</name>
    <message>
        <location filename="../app/GltfpackOptimizer.cpp" line="+49"/>
        <source>gltfpack is not installed (Debian package &quot;gltfpack&quot;).</source>
        <translation>gltfpack ist nicht installiert (Debian-Paket &quot;gltfpack&quot;).</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>gltfpack did not start: %1</source>
        <translation>gltfpack ist nicht gestartet: %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Optimizing &quot;%1&quot; with gltfpack...</source>
        <translation>&quot;%1&quot; wird mit gltfpack optimiert...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Optimizing was cancelled.</source>
        <translation>Die Optimierung wurde abgebrochen.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>gltfpack failed: %1</source>
        <translation>gltfpack ist fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>exit code %1</source>
        <translation>Exit-Code %1</translation>
    </message>
</context>
<context>
    <name>PassTimingsOverlay</name>
    <message>
        <location filename="../widgets/PassTimingsOverlay.cpp" line="+22"/>
        <source>Shadow maps</source>
        <translation>Schattenkarten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Frustum cull</source>
        <translation>Frustum-Culling</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>G-buffer</source>
        <translation>G-Buffer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Occlusion cull</source>
        <translation>Verdeckungs-Culling</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>G-buffer, uncovered</source>
        <translation>G-Buffer, aufgedeckt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>SSAO</source>
        <translation>SSAO</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Lighting</source>
        <translation>Beleuchtung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Voxelize</source>
        <translation>Voxelisieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cone trace</source>
        <translation>Cone-Tracing</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Blended</source>
        <translation>Transparent</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Transparency resolve</source>
        <translation>Transparenz auflösen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sky</source>
        <translation>Himmel</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reflections</source>
        <translation>Spiegelungen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fog</source>
        <translation>Nebel</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>TAA</source>
        <translation>TAA</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Upscale</source>
        <translation>Hochskalieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Bloom</source>
        <translation>Bloom</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tonemap</source>
        <translation>Tonemapping</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Overlays</source>
        <translation>Overlays</translation>
    </message>
    <message>
        <location line="+57"/>
        <source>Pass timings</source>
        <translation>Pass-Zeiten</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Waiting for the first frame&apos;s timings</source>
        <translation>Warte auf die Zeiten des ersten Bildes</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Pass</source>
        <translation>Pass</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>GPU ms</source>
        <translation>GPU ms</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>CPU ms</source>
        <translation>CPU ms</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Share</source>
        <translation>Anteil</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Frame</source>
        <translation>Bild</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>No GPU timer queries: GPU ms are the CPU clock&apos;s</source>
        <translation>Keine GPU-Timer-Abfragen: GPU ms sind die der CPU-Uhr</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Software rasterizer: draws are timed as submitted, not as rasterized</source>
        <translation>Software-Rasterizer: Zeichenaufrufe werden beim Absenden gemessen, nicht beim Rastern</translation>
    </message>
</context>
<context>
    <name>QualityChart</name>
    <message>
        <location filename="../app/quality/QualityChart.cpp" line="+153"/>
        <source>Relative MSE</source>
        <translation>Relativer MSE</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>RMSE</source>
        <translation>RMSE</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Mean FLIP</source>
        <translation>Mittlerer FLIP</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>1 - SSIM</source>
        <translation>1 - SSIM</translation>
    </message>
    <message numerus="yes">
        <location line="+47"/>
        <source>%n point(s) left out: a log axis cannot show a time or %1 of 0 (%2)</source>
        <translation>
            <numerusform>%n Punkt weggelassen: eine logarithmische Achse kann keine Zeit und kein %1 von 0 zeigen (%2)</numerusform>
            <numerusform>%n Punkte weggelassen: eine logarithmische Achse kann keine Zeit und kein %1 von 0 zeigen (%2)</numerusform>
        </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>nothing to chart: no record has both a time and an error above 0</source>
        <translation>nichts zu zeichnen: kein Datensatz hat sowohl eine Zeit als auch einen Fehler über 0</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 against render time</source>
        <translation>%1 über der Renderzeit</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Render time (s)</source>
        <translation>Renderzeit (s)</translation>
    </message>
    <message>
        <location line="+74"/>
        <source>drawing a chart needs a QApplication (see QualityChart::ensureGuiApplication)</source>
        <translation>ein Diagramm braucht eine QApplication (siehe QualityChart::ensureGuiApplication)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>chart size %1x%2 is out of range (1 to 16384)</source>
        <translation>Diagrammgröße %1x%2 liegt außerhalb des Bereichs (1 bis 16384)</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>could not encode the chart as PNG</source>
        <translation>das Diagramm konnte nicht als PNG kodiert werden</translation>
    </message>
</context>
<context>
    <name>SceneLoadTask</name>
    <message>
        <location filename="../app/SceneLoadTask.cpp" line="+45"/>
        <source>Opening &quot;%1&quot;...</source>
        <translation>„%1“ wird geöffnet …</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Opening Scene</source>
        <translation>Szene wird geöffnet</translation>
    </message>
</context>
<context>
    <name>lucent::AnimationControls</name>
    <message>
        <location filename="../app/AnimationControls.cpp" line="+17"/>
        <location line="+111"/>
        <source>&amp;Play</source>
        <translation>&amp;Abspielen</translation>
    </message>
    <message>
        <location line="-108"/>
        <source>Play or pause the selected animation</source>
        <translation>Die gewählte Animation abspielen oder anhalten</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Re&amp;wind</source>
        <translation>Zu&amp;rückspulen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Go back to the start of the animation</source>
        <translation>Zum Anfang der Animation zurückkehren</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Pre&amp;vious Frame</source>
        <translation>&amp;Vorheriges Bild</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Next Frame</source>
        <translation>&amp;Nächstes Bild</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>No animation</source>
        <translation>Keine Animation</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Animation %1</source>
        <translation>Animation %1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1  t = %2 / %3 s</source>
        <translation>%1  t = %2 / %3 s</translation>
    </message>
    <message>
        <location line="+62"/>
        <source>&amp;Pause</source>
        <translation>&amp;Pause</translation>
    </message>
</context>
<context>
    <name>lucent::Autosave</name>
    <message>
        <location filename="../app/Autosave.cpp" line="+162"/>
        <source>Cannot create the recovery folder &quot;%1&quot;.</source>
        <translation>Der Wiederherstellungsordner „%1“ kann nicht angelegt werden.</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Autosave failed: %1</source>
        <translation>Automatisches Speichern fehlgeschlagen: %1</translation>
    </message>
</context>
<context>
    <name>lucent::BvhDock</name>
    <message>
        <location filename="../widgets/BvhDock.cpp" line="+76"/>
        <source>BVH</source>
        <translation>BVH</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Mesh</source>
        <translation>Netz</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Inst.</source>
        <translation>Inst.</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Triangles</source>
        <translation>Dreiecke</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Nodes</source>
        <translation>Knoten</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Leaves</source>
        <translation>Blätter</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Depth</source>
        <translation>Tiefe</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>SAH</source>
        <translation>SAH</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Build ms</source>
        <translation>Aufbau ms</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Instances drawing the mesh</source>
        <translation>Instanzen, die das Netz zeichnen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Edges from the root to the deepest leaf</source>
        <translation>Kanten von der Wurzel bis zum tiefsten Blatt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Expected cost of a ray that hits the root box: 1 per interior node visited, 1 per triangle tested, weighted by surface area</source>
        <translation>Erwartete Kosten eines Strahls, der die Wurzelbox trifft: 1 je besuchtem inneren Knoten, 1 je getestetem Dreieck, nach Oberfläche gewichtet</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The tree&apos;s last full build, in milliseconds</source>
        <translation>Der letzte vollständige Aufbau des Baums, in Millisekunden</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Node boxes</source>
        <translation>Knotenboxen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Draw in the viewport</source>
        <translation>Im Ansichtsfenster zeichnen</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>to</source>
        <translation>bis</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Depth:</source>
        <translation>Tiefe:</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>All meshes</source>
        <translation>Alle Netze</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Selected node&apos;s mesh</source>
        <translation>Netz des gewählten Knotens</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Top level (instances)</source>
        <translation>Oberste Ebene (Instanzen)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Trees:</source>
        <translation>Bäume:</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The colour of each depth</source>
        <translation>Die Farbe jeder Tiefe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Colours:</source>
        <translation>Farben:</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Traversal heat</source>
        <translation>Traversierungswärme</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>BVH nodes each camera ray of the viewport&apos;s view enters (TLAS and BLAS)</source>
        <translation>BVH-Knoten, die jeder Kamerastrahl der Ansicht betritt (TLAS und BLAS)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Update</source>
        <translation>Aktualisieren</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Trace the viewport&apos;s view again and count the BVH nodes each camera ray enters</source>
        <translation>Die Ansicht erneut verfolgen und die BVH-Knoten zählen, die jeder Kamerastrahl betritt</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>No heat image yet</source>
        <translation>Noch kein Wärmebild</translation>
    </message>
    <message>
        <location line="+53"/>
        <source>Mesh %1</source>
        <translation>Netz %1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 (deformed by %2)</source>
        <translation>%1 (verformt durch %2)</translation>
    </message>
    <message>
        <location line="+60"/>
        <source>TLAS (top level)</source>
        <translation>TLAS (oberste Ebene)</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Building…</source>
        <translation>Wird aufgebaut…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The BVH could not be built: %1</source>
        <translation>Die BVH konnte nicht aufgebaut werden: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Not built yet</source>
        <translation>Noch nicht aufgebaut</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 BLAS (%2 triangles) and a TLAS over %3 instances, built with statistics in %4 ms</source>
        <translation>%1 BLAS (%2 Dreiecke) und eine TLAS über %3 Instanzen, mit Statistik aufgebaut in %4 ms</translation>
    </message>
    <message>
        <location line="+62"/>
        <source>Not drawn</source>
        <translation>Nicht gezeichnet</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Select a node to see its mesh&apos;s boxes</source>
        <translation>Einen Knoten wählen, um die Boxen seines Netzes zu sehen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&quot;%1&quot; has no mesh</source>
        <translation>„%1“ hat kein Netz</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 of %2 boxes drawn (the shallowest; at most %3)</source>
        <translation>%1 von %2 Boxen gezeichnet (die flachsten; höchstens %3)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Boxes drawn: %1</source>
        <translation>Gezeichnete Boxen: %1</translation>
    </message>
    <message>
        <location line="+55"/>
        <source>Tracing…</source>
        <translation>Wird verfolgt…</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Nodes per camera ray: min %1, mean %2, max %3</source>
        <translation>Knoten je Kamerastrahl: min. %1, Mittel %2, max. %3</translation>
    </message>
</context>
<context>
    <name>lucent::CameraPathRecorder</name>
    <message>
        <location filename="../app/CameraPathRecorder.cpp" line="+16"/>
        <source>&amp;Record Camera Path</source>
        <translation>Kamerapfad auf&amp;zeichnen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Record the viewport camera as you fly; again to stop and keep it as an animation</source>
        <translation>Zeichnet die Kamera der Ansicht beim Fliegen auf; erneut zum Beenden und Behalten als Animation</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Recording the camera: fly the view, Ctrl+R stops</source>
        <translation>Die Kamera wird aufgezeichnet: durch die Ansicht fliegen, Strg+R beendet</translation>
    </message>
    <message>
        <location line="+58"/>
        <source>Camera path not kept: the recording was too short</source>
        <translation>Kamerapfad verworfen: die Aufzeichnung war zu kurz</translation>
    </message>
    <message>
        <location line="-32"/>
        <source>Camera path %1</source>
        <translation>Kamerapfad %1</translation>
    </message>
    <message>
        <location line="+50"/>
        <source>Recorded &quot;%1&quot;: %2 s, %3 keys from %4 samples; P plays it</source>
        <translation>„%1“ aufgezeichnet: %2 s, %3 Schlüssel aus %4 Abtastungen; P spielt ihn ab</translation>
    </message>
</context>
<context>
    <name>lucent::ChartsDock</name>
    <message>
        <location filename="../app/ChartsDock.cpp" line="+46"/>
        <source>Charts</source>
        <translation>Diagramme</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Measure</source>
        <translation>Messen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Measure every method&apos;s error against a converged path-traced reference and its render time, for this scene through the viewport&apos;s view</source>
        <translation>Den Fehler jedes Verfahrens gegenüber einer konvergierten Pfadverfolgungsreferenz und seine Renderzeit messen, für diese Szene aus der Sicht des Ansichtsfensters</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Quick</source>
        <translation>Schnell</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Full</source>
        <translation>Vollständig</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Quick: one VXGI grid and 1 and 4 samples per pixel. Full: grids 64 to 384 and 1 to 256 samples per pixel</source>
        <translation>Schnell: ein VXGI-Gitter und 1 und 4 Samples pro Pixel. Vollständig: Gitter 64 bis 384 und 1 bis 256 Samples pro Pixel</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>The size of every image measured</source>
        <translation>Die Größe jedes gemessenen Bildes</translation>
    </message>
    <message>
        <location line="+5"/>
        <source> spp reference</source>
        <translation> spp Referenz</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Samples per pixel of the path-traced reference (cached: a second measurement of the same scene and view reuses it)</source>
        <translation>Samples pro Pixel der pfadverfolgten Referenz (zwischengespeichert: eine zweite Messung derselben Szene und Ansicht verwendet sie wieder)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Save Records...</source>
        <translation>Messwerte speichern...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Save Chart...</source>
        <translation>Diagramm speichern...</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Error:</source>
        <translation>Fehler:</translation>
    </message>
    <message>
        <location line="+59"/>
        <location line="+5"/>
        <source>Save Records</source>
        <translation>Messwerte speichern</translation>
    </message>
    <message>
        <location line="-4"/>
        <source>JSON records (*.json)</source>
        <translation>JSON-Messwerte (*.json)</translation>
    </message>
    <message>
        <location line="+7"/>
        <location line="+5"/>
        <source>Save Chart</source>
        <translation>Diagramm speichern</translation>
    </message>
    <message>
        <location line="-4"/>
        <source>PNG images (*.png)</source>
        <translation>PNG-Bilder (*.png)</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>Measure runs every method on this scene through the viewport&apos;s view and charts its error against its render time.</source>
        <translation>Messen führt jedes Verfahren für diese Szene aus der Sicht des Ansichtsfensters aus und trägt seinen Fehler gegen seine Renderzeit auf.</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>%1, %2 × %3, %4 spp reference, through the viewport&apos;s view</source>
        <translation>%1, %2 × %3, %4 spp Referenz, aus der Sicht des Ansichtsfensters</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>quick</source>
        <translation>schnell</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>full</source>
        <translation>vollständig</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Writing the scene for the bench...</source>
        <translation>Szene für die Messung wird geschrieben...</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Cancelling...</source>
        <translation>Wird abgebrochen...</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Reading the cached reference...</source>
        <translation>Zwischengespeicherte Referenz wird gelesen...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rendering the reference (%1 samples per pixel): the longest step...</source>
        <translation>Referenz wird gerendert (%1 Samples pro Pixel): der längste Schritt...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Measuring: row %1 of %2 done (%3)</source>
        <translation>Messung: Zeile %1 von %2 fertig (%3)</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Shown: the previous measurement.</source>
        <translation>Angezeigt: die vorige Messung.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The measurement failed: %1</source>
        <translation>Die Messung ist fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Measured 1 row (%1) in %2 s.</source>
        <translation>1 Zeile (%1) in %2 s gemessen.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Measured %1 rows (%2) in %3 s.</source>
        <translation>%1 Zeilen (%2) in %3 s gemessen.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stale: the scene changed since this was measured.</source>
        <translation>Veraltet: die Szene hat sich seit dieser Messung geändert.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stale: the view moved since this was measured.</source>
        <translation>Veraltet: die Ansicht hat sich seit dieser Messung bewegt.</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Method</source>
        <translation>Verfahren</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Setting</source>
        <translation>Einstellung</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Backend</source>
        <translation>Backend</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Seconds</source>
        <translation>Sekunden</translation>
    </message>
</context>
<context>
    <name>lucent::GlPathsLabel</name>
    <message>
        <location filename="../widgets/GlPathsLabel.cpp" line="+19"/>
        <source>GL paths: no renderer</source>
        <translation>GL-Pfade: kein Renderer</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>GL paths: none (fallbacks)</source>
        <translation>GL-Pfade: keine (Ausweichpfade)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>GL paths: %1</source>
        <translation>GL-Pfade: %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Optional OpenGL paths on %1:</source>
        <translation>Optionale OpenGL-Pfade auf %1:</translation>
    </message>
</context>
<context>
    <name>lucent::HeatLegend</name>
    <message>
        <location filename="../widgets/HeatLegend.cpp" line="+36"/>
        <source>%1 nodes</source>
        <translation>%1 Knoten</translation>
    </message>
</context>
<context>
    <name>lucent::InspectorDock</name>
    <message>
        <location filename="../widgets/InspectorDock.cpp" line="+19"/>
        <source>Inspector</source>
        <translation>Eigenschaften</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Select a node in the viewport or the outliner.</source>
        <translation>Wählen Sie einen Knoten in der Ansicht oder in der Szenenübersicht aus.</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Contents</source>
        <translation>Inhalt</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Selection</source>
        <translation>Auswahl</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Render</source>
        <translation>Rendern</translation>
    </message>
    <message>
        <location line="+55"/>
        <source>Mesh &quot;%1&quot;</source>
        <translation>Mesh „%1“</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Light</source>
        <translation>Licht</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Camera</source>
        <translation>Kamera</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Children: %1</source>
        <translation>Kinder: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Empty</source>
        <translation>Leer</translation>
    </message>
</context>
<context>
    <name>lucent::MainWindow</name>
    <message>
        <location filename="../app/MainWindow.cpp" line="+97"/>
        <source>Renderer Error</source>
        <translation>Renderer-Fehler</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>Undo History</source>
        <translation>Verlauf</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&lt;original&gt;</source>
        <translation>&lt;Original&gt;</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>&amp;New</source>
        <translation>&amp;Neu</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Start over with the default scene</source>
        <translation>Mit der Standardszene neu beginnen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Open...</source>
        <translation>Ö&amp;ffnen …</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Save</source>
        <translation>&amp;Speichern</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Save &amp;As...</source>
        <translation>Speichern &amp;unter …</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Optimize with &amp;gltfpack...</source>
        <translation>Mit &amp;gltfpack optimieren...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Reorder and merge the file&apos;s meshes for faster drawing (gltfpack); writes NAME.packed.glb beside it and opens that</source>
        <translation>Ordnet und vereint die Meshes der Datei für schnelleres Zeichnen (gltfpack); schreibt NAME.packed.glb daneben und öffnet diese</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig:</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederholen:</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Delete</source>
        <translation>&amp;Löschen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Delete the selected node and its children</source>
        <translation>Den ausgewählten Knoten samt Kindern löschen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>D&amp;uplicate</source>
        <translation>&amp;Duplizieren</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Copy the selected node and its children</source>
        <translation>Den ausgewählten Knoten samt Kindern kopieren</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Reset Layout</source>
        <translation>Layout &amp;zurücksetzen</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Open &amp;Recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Camera &amp;Collision</source>
        <translation>Kamera-&amp;Kollision</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>&amp;Pass Timings</source>
        <translation>&amp;Pass-Zeiten</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>&amp;Global Illumination (VXGI)</source>
        <translation>&amp;Globale Beleuchtung (VXGI)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Ray-&amp;Traced Shadows</source>
        <translation>Schatten per &amp;Raytracing</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Bloom</source>
        <translation>Über&amp;strahlung (Bloom)</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Re&amp;play Camera Path</source>
        <translation>Kamerapfad &amp;abspielen</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>No camera path to replay: record one with Ctrl+R</source>
        <translation>Kein Kamerapfad zum Abspielen: mit Strg+R einen aufzeichnen</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Controls</source>
        <translation>&amp;Steuerung</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Viewport Controls</source>
        <translation>Steuerung der Ansicht</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;p&gt;&lt;b&gt;Select:&lt;/b&gt; left click. &lt;b&gt;Frame selection:&lt;/b&gt; F.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Fly:&lt;/b&gt; hold the right mouse button and move the mouse; W/A/S/D move, Space rises, C sinks, Shift is faster, the wheel changes the speed; with View &amp;gt; Camera Collision the camera slides along walls.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Orbit:&lt;/b&gt; middle drag or Alt + left drag. &lt;b&gt;Dolly:&lt;/b&gt; mouse wheel.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Gizmo:&lt;/b&gt; W translate, E rotate, R scale; drag a handle.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Animation:&lt;/b&gt; P plays or pauses, Shift+P rewinds.&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Auswählen:&lt;/b&gt; Linksklick. &lt;b&gt;Auswahl einpassen:&lt;/b&gt; F.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Fliegen:&lt;/b&gt; rechte Maustaste gedrückt halten und die Maus bewegen; W/A/S/D bewegen, Leertaste steigt, C sinkt, Umschalt ist schneller, das Mausrad ändert das Tempo; mit Ansicht &amp;gt; Kamera-Kollision gleitet die Kamera an Wänden entlang.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Umkreisen:&lt;/b&gt; mit der mittleren Maustaste oder Alt + linker Maustaste ziehen. &lt;b&gt;Heranfahren:&lt;/b&gt; Mausrad.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Gizmo:&lt;/b&gt; W verschieben, E drehen, R skalieren; einen Griff ziehen.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Animation:&lt;/b&gt; P spielt ab oder hält an, Umschalt+P spult zurück.&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&amp;Memory Report...</source>
        <translation>&amp;Speicherbericht...</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&amp;About Lucent</source>
        <translation>Ü&amp;ber Lucent</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>About Lucent</source>
        <translation>Über Lucent</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;p&gt;&lt;b&gt;Lucent&lt;/b&gt; %1&lt;/p&gt;&lt;p&gt;A glTF 2.0 scene editor.&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Lucent&lt;/b&gt; %1&lt;/p&gt;&lt;p&gt;Ein Szeneneditor für glTF 2.0.&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Textures %v/%m</source>
        <translation>Texturen %v/%m</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Frame: %1 ms</source>
        <translation>Bild: %1 ms</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Draw calls: %1</source>
        <translation>Draw-Calls: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Triangles: %1</source>
        <translation>Dreiecke: %1</translation>
    </message>
    <message>
        <location line="+13"/>
        <location line="+198"/>
        <location line="+67"/>
        <source>Untitled</source>
        <translation>Unbenannt</translation>
    </message>
    <message>
        <location line="-260"/>
        <source>%1[*] - Lucent</source>
        <translation>%1[*] – Lucent</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Nodes: %1</source>
        <translation>Knoten: %1</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>Unsaved Changes</source>
        <translation>Ungespeicherte Änderungen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&quot;%1&quot; has been modified.
Do you want to save your changes?</source>
        <translation>„%1“ wurde geändert.
Möchten Sie die Änderungen speichern?</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Open Scene</source>
        <translation>Szene öffnen</translation>
    </message>
    <message>
        <location line="-360"/>
        <source>Open a glTF scene or import another 3D format</source>
        <translation>Eine glTF-Szene öffnen oder ein anderes 3D-Format importieren</translation>
    </message>
    <message>
        <location line="+157"/>
        <source>&amp;Animation</source>
        <translation>Ani&amp;mation</translation>
    </message>
    <message>
        <location line="+202"/>
        <source>All files (*)</source>
        <translation>Alle Dateien (*)</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Opening &quot;%1&quot; was cancelled.</source>
        <translation>Das Öffnen von „%1“ wurde abgebrochen.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Open Failed</source>
        <translation>Öffnen fehlgeschlagen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Could not open &quot;%1&quot;:
%2</source>
        <translation>„%1“ konnte nicht geöffnet werden:
%2</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Opened &quot;%1&quot;.</source>
        <translation>„%1“ geöffnet.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Opened &quot;%1&quot; (warnings: %2). The first: %3</source>
        <translation>„%1“ geöffnet (Warnungen: %2). Die erste: %3</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Optimize Scene</source>
        <translation>Szene optimieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>gltfpack can reorder and merge the meshes of &quot;%1&quot; so it draws faster. It writes &quot;%2&quot; beside it and opens that; the original stays as it is.</source>
        <translation>gltfpack kann die Meshes von &quot;%1&quot; neu ordnen und vereinen, damit die Szene schneller gezeichnet wird. Es schreibt &quot;%2&quot; daneben und öffnet diese; das Original bleibt unverändert.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Do not ask again</source>
        <translation>Nicht mehr fragen</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Optimize Failed</source>
        <translation>Optimieren fehlgeschlagen</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>Save Scene As</source>
        <translation>Szene speichern unter</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>glTF (*.gltf)</source>
        <translation>glTF (*.gltf)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Binary glTF (*.glb)</source>
        <translation>Binäres glTF (*.glb)</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>Save Failed</source>
        <translation>Speichern fehlgeschlagen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Could not save &quot;%1&quot;:
%2</source>
        <translation>„%1“ konnte nicht gespeichert werden:
%2</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Saved &quot;%1&quot;.</source>
        <translation>„%1“ gespeichert.</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Restore Unsaved Changes</source>
        <translation>Ungespeicherte Änderungen wiederherstellen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Lucent closed unexpectedly. Restore the unsaved changes to &quot;%1&quot; from %2?</source>
        <translation>Lucent wurde unerwartet beendet. Die ungespeicherten Änderungen an „%1“ vom %2 wiederherstellen?</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Restore</source>
        <translation>&amp;Wiederherstellen</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Restoring the unsaved changes was cancelled.</source>
        <translation>Das Wiederherstellen der ungespeicherten Änderungen wurde abgebrochen.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Restore Failed</source>
        <translation>Wiederherstellen fehlgeschlagen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Could not restore the unsaved changes from &quot;%1&quot;:
%2</source>
        <translation>Die ungespeicherten Änderungen aus „%1“ konnten nicht wiederhergestellt werden:
%2</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Restored the unsaved changes to &quot;%1&quot;. Save to keep them.</source>
        <translation>Die ungespeicherten Änderungen an „%1“ wurden wiederhergestellt. Speichern Sie, um sie zu behalten.</translation>
    </message>
</context>
<context>
    <name>lucent::MaterialPanel</name>
    <message>
        <location filename="../widgets/MaterialPanel.cpp" line="+27"/>
        <source>Material</source>
        <translation>Material</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Base Colour</source>
        <translation>Grundfarbe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Base colour</source>
        <translation>Grundfarbe</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Alpha</source>
        <translation>Alpha</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Metallic</source>
        <translation>Metallisch</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Roughness</source>
        <translation>Rauheit</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Emissive strength</source>
        <translation>Leuchtstärke</translation>
    </message>
    <message>
        <location line="+56"/>
        <source>(unnamed)</source>
        <translation>(unbenannt)</translation>
    </message>
</context>
<context>
    <name>lucent::MemoryReportDialog</name>
    <message>
        <location filename="../widgets/MemoryReportDialog.cpp" line="+32"/>
        <source>Memory Report</source>
        <translation>Speicherbericht</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Subsystem</source>
        <translation>Teilsystem</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>CPU MiB</source>
        <translation>CPU MiB</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>GPU MiB</source>
        <translation>GPU MiB</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;Refresh</source>
        <translation>&amp;Aktualisieren</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>What the viewport&apos;s renderer holds for the open document, summed from its buffers, textures and arrays as allocated.</source>
        <translation>Was der Renderer des Ansichtsfensters für das offene Dokument belegt, summiert aus seinen Puffern, Texturen und Arrays, wie sie angelegt sind.</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Geometry</source>
        <translation>Geometrie</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>BVH</source>
        <translation>BVH</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Textures</source>
        <translation>Texturen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Voxel grid</source>
        <translation>Voxelgitter</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>G-buffer and targets</source>
        <translation>G-Buffer und Renderziele</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Shadow maps</source>
        <translation>Schattenkarten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Path tracing</source>
        <translation>Pfadverfolgung</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Other</source>
        <translation>Sonstiges</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Total</source>
        <translation>Summe</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 triangles: %2 bytes of geometry and BVH per triangle (CPU and GPU).</source>
        <translation>%1 Dreiecke: %2 Bytes Geometrie und BVH pro Dreieck (CPU und GPU).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>No triangles.</source>
        <translation>Keine Dreiecke.</translation>
    </message>
</context>
<context>
    <name>lucent::OutlinerDock</name>
    <message>
        <location filename="../widgets/OutlinerDock.cpp" line="+11"/>
        <source>Outliner</source>
        <translation>Szenenübersicht</translation>
    </message>
</context>
<context>
    <name>lucent::OutlinerModel</name>
    <message>
        <location filename="../widgets/OutlinerModel.cpp" line="+252"/>
        <source>(unnamed)</source>
        <translation>(unbenannt)</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Triangles: %1</source>
        <translation>Dreiecke: %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Mesh</source>
        <translation>Mesh</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Light</source>
        <translation>Licht</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Camera</source>
        <translation>Kamera</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Empty</source>
        <translation>Leer</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Group</source>
        <translation>Gruppe</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Type</source>
        <translation>Typ</translation>
    </message>
    <message>
        <location line="+69"/>
        <source>Move nodes</source>
        <translation>Knoten verschieben</translation>
    </message>
</context>
<context>
    <name>lucent::PathTraceDock</name>
    <message>
        <location filename="../widgets/PathTraceDock.cpp" line="+56"/>
        <source>Path Tracing</source>
        <translation>Pfadverfolgung</translation>
    </message>
    <message>
        <location line="+12"/>
        <location line="+120"/>
        <source>Pause</source>
        <translation>Anhalten</translation>
    </message>
    <message>
        <location line="-119"/>
        <source>Pause or resume tracing</source>
        <translation>Verfolgung anhalten oder fortsetzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Restart</source>
        <translation>Neu starten</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>no limit</source>
        <translation>ohne Grenze</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> spp</source>
        <translation> spp</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop after this many samples per pixel</source>
        <translation>Nach so vielen Samples pro Pixel aufhören</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>no time limit</source>
        <translation>ohne Zeitgrenze</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Beauty</source>
        <translation>Bild</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Albedo</source>
        <translation>Albedo</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Normal</source>
        <translation>Normale</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Depth</source>
        <translation>Tiefe</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Traversal heat</source>
        <translation>Traversierungswärme</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>BVH nodes each camera ray enters, averaged over its samples (choosing this restarts a trace that did not count them)</source>
        <translation>BVH-Knoten, die jeder Kamerastrahl betritt, gemittelt über seine Samples (die Auswahl startet eine Verfolgung neu, die sie nicht gezählt hat)</translation>
    </message>
    <message>
        <location line="+5"/>
        <location line="+304"/>
        <source>CPU</source>
        <translation>CPU</translation>
    </message>
    <message>
        <location line="-304"/>
        <location line="+304"/>
        <source>GPU</source>
        <translation>GPU</translation>
    </message>
    <message>
        <location line="-302"/>
        <source>Denoise</source>
        <translation>Entrauschen</translation>
    </message>
    <message>
        <source>Sort rays</source>
        <translation>Strahlen sortieren</translation>
    </message>
    <message>
        <source>GPU: order the live paths by where their next ray starts and goes between bounces, so that neighbouring threads walk the same BVH nodes. The image is the same; whether it is faster depends on the GPU</source>
        <translation>GPU: die lebenden Pfade zwischen den Abprallern danach ordnen, wo ihr nächster Strahl beginnt und wohin er geht, damit benachbarte Threads dieselben BVH-Knoten durchlaufen. Das Bild bleibt gleich; ob es schneller ist, hängt von der GPU ab</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Save...</source>
        <translation>Speichern...</translation>
    </message>
    <message>
        <location line="+53"/>
        <source>Save Path-Traced Image</source>
        <translation>Pfadverfolgtes Bild speichern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>OpenEXR (*.exr);;PNG (*.png)</source>
        <translation>OpenEXR (*.exr);;PNG (*.png)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <location line="+84"/>
        <location line="+104"/>
        <source>Checking for a GPU...</source>
        <translation>Die GPU wird geprüft...</translation>
    </message>
    <message>
        <location line="-101"/>
        <source>Trace on the GPU (OpenGL 4.5 compute): %1</source>
        <translation>Auf der GPU verfolgen (OpenGL-4.5-Compute): %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The GPU cannot trace: %1</source>
        <translation>Die GPU kann nicht verfolgen: %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Trace on the CPU, on all cores</source>
        <translation>Auf der CPU verfolgen, auf allen Kernen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Where the path tracer runs</source>
        <translation>Wo die Pfadverfolgung rechnet</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Path tracing failed: %1</source>
        <translation>Die Pfadverfolgung ist fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location line="+115"/>
        <source>%1: %2 spp, %3 spp/s, %4 s</source>
        <translation>%1: %2 spp, %3 spp/s, %4 s</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>, %1 Mrays/s</source>
        <translation>, %1 MStrahlen/s</translation>
    </message>
    <message>
        <location line="-215"/>
        <source>Resume</source>
        <translation>Fortsetzen</translation>
    </message>
    <message>
        <location line="+179"/>
        <source>Preparing the scene...</source>
        <translation>Die Szene wird vorbereitet...</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Tracing...</source>
        <translation>Verfolgung läuft...</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Paused</source>
        <translation>Angehalten</translation>
    </message>
    <message>
        <source>%1 spp, %2 spp/s, %3 s, %4 Mrays/s</source>
        <translation type="vanished">%1 spp, %2 spp/s, %3 s, %4 MStrahlen/s</translation>
    </message>
    <message>
        <location line="+9"/>
        <source> (done)</source>
        <translation> (fertig)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source> (paused)</source>
        <translation> (angehalten)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>; denoised with %1</source>
        <translation>; entrauscht mit %1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>; heat: mean %1 nodes, %2 triangles per camera ray, ramp to %3 nodes</source>
        <translation>; Wärme: im Mittel %1 Knoten, %2 Dreiecke je Kamerastrahl, Skala bis %3 Knoten</translation>
    </message>
    <message>
        <location line="+49"/>
        <source>Counting the traversal heat...</source>
        <translation>Die Traversierungswärme wird gezählt...</translation>
    </message>
    <message>
        <source>%1 nodes</source>
        <translation type="vanished">%1 Knoten</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Nothing traced yet.</source>
        <translation>Noch nichts verfolgt.</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Could not write %1.</source>
        <translation>%1 konnte nicht geschrieben werden.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Could not write %1: %2</source>
        <translation>%1 konnte nicht geschrieben werden: %2</translation>
    </message>
</context>
<context>
    <name>lucent::QualityBenchJob</name>
    <message>
        <location filename="../app/QualityBenchJob.cpp" line="+81"/>
        <source>The image size %1x%2 is out of range (11 to 8192 pixels a side).</source>
        <translation>Die Bildgröße %1x%2 liegt außerhalb des Bereichs (11 bis 8192 Pixel pro Seite).</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Cannot make a temporary folder: %1</source>
        <translation>Kann keinen temporären Ordner anlegen: %1</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>writing the scene</source>
        <translation>Szene wird geschrieben</translation>
    </message>
    <message>
        <location line="+10"/>
        <location line="+89"/>
        <location line="+60"/>
        <source>The measurement was cancelled.</source>
        <translation>Die Messung wurde abgebrochen.</translation>
    </message>
    <message>
        <location line="-147"/>
        <source>Could not write the scene for the bench: %1</source>
        <translation>Die Szene für die Messung konnte nicht geschrieben werden: %1</translation>
    </message>
    <message>
        <location line="+89"/>
        <source>The bench crashed.</source>
        <translation>Die Messung ist abgestürzt.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The bench crashed:
%1</source>
        <translation>Die Messung ist abgestürzt:
%1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The bench stopped with exit code %1.</source>
        <translation>Die Messung endete mit dem Exit-Code %1.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The bench&apos;s records could not be read: %1</source>
        <translation>Die Messwerte konnten nicht gelesen werden: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The bench measured nothing.</source>
        <translation>Die Messung hat nichts gemessen.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Measured 1 row.</source>
        <translation>1 Zeile gemessen.</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Measured %1 rows.</source>
        <translation>%1 Zeilen gemessen.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Could not start the bench &quot;%1&quot;: %2</source>
        <translation>Die Messung „%1“ konnte nicht gestartet werden: %2</translation>
    </message>
</context>
<context>
    <name>lucent::RecentFiles</name>
    <message>
        <location filename="../app/RecentFiles.cpp" line="+68"/>
        <source>No Recent Files</source>
        <translation>Keine zuletzt geöffneten Dateien</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Clear Menu</source>
        <translation>Menü &amp;leeren</translation>
    </message>
</context>
<context>
    <name>lucent::RenderSettingsPanel</name>
    <message>
        <location filename="../widgets/RenderSettingsPanel.cpp" line="+24"/>
        <source>Image</source>
        <translation>Bild</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Exposure</source>
        <translation>Belichtung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Scene radiance is multiplied by this before the tonemapper</source>
        <translation>Die Strahldichte der Szene wird vor dem Tonemapper damit multipliziert</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>ACES</source>
        <translation>ACES</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>AgX</source>
        <translation>AgX</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>ACES: contrasty and saturated; AgX: bright saturated light turns white as on film</source>
        <translation>ACES: kontrastreich und gesättigt; AgX: helles gesättigtes Licht wird wie auf Film weiß</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tonemapper</source>
        <translation>Tonemapper</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Temporal anti-aliasing (TAA)</source>
        <translation>Temporales Anti-Aliasing (TAA)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Shadows</source>
        <translation>Schatten</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Ray-traced (exact, through the scene BVH)</source>
        <translation>Raytracing (exakt, durch die BVH der Szene)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Texels per side of the sun&apos;s shadow map (point and spot lights: a quarter); used without ray-traced shadows, and by VXGI&apos;s light injection</source>
        <translation>Texel je Seite der Schattenkarte der Sonne (Punkt- und Spotlichter: ein Viertel); genutzt ohne Raytracing-Schatten und von der Lichteinspeisung von VXGI</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Shadow map</source>
        <translation>Schattenkarte</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Global illumination (VXGI)</source>
        <translation>Globale Beleuchtung (VXGI)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cone trace scale</source>
        <translation>Cone-Tracing-Maßstab</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pixels per cone-traced pixel along each axis: 2 traces a quarter of them</source>
        <translation>Pixel je Cone-Tracing-Pixel pro Achse: 2 verfolgt ein Viertel davon</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Temporal frames</source>
        <translation>Zeitliche Bilder</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Frames of jittered cones averaged per pixel (1: no accumulation)</source>
        <translation>Bilder mit versetzten Kegeln, je Pixel gemittelt (1: keine Akkumulation)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The voxel grid: View &gt; Voxel Grid (Ctrl+Shift+V).</source>
        <translation>Das Voxelgitter: Ansicht &gt; Voxelgitter (Strg+Umschalt+V).</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Bloom</source>
        <translation>Bloom</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Threshold</source>
        <translation>Schwelle</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Linear radiance (before exposure) above which light spreads</source>
        <translation>Lineare Strahldichte (vor der Belichtung), ab der sich Licht ausbreitet</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Strength</source>
        <translation>Stärke</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Ambient occlusion (SSAO)</source>
        <translation>Umgebungsverdeckung (SSAO)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Radius</source>
        <translation>Radius</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How far around each pixel occluders count, in world units</source>
        <translation>Wie weit um jedes Pixel Verdecker zählen, in Welteinheiten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Intensity</source>
        <translation>Stärke</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>0 leaves the ambient light unchanged, 1 applies the occlusion fully</source>
        <translation>0 lässt das Umgebungslicht unverändert, 1 wendet die Verdeckung voll an</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Reflections (SSR)</source>
        <translation>Spiegelungen (SSR)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Distance</source>
        <translation>Reichweite</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>How far a reflected ray is marched through the depth buffer, in world units</source>
        <translation>Wie weit ein gespiegelter Strahl durch den Tiefenpuffer verfolgt wird, in Welteinheiten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Roughness limit</source>
        <translation>Rauheitsgrenze</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Surfaces rougher than this keep the sky&apos;s or VXGI&apos;s reflection</source>
        <translation>Rauere Oberflächen behalten die Spiegelung des Himmels oder von VXGI</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Hierarchical march</source>
        <translation>Hierarchischer Marsch</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rays pass over whole regions of a depth pyramid and see every pixel they cross (off: 32 linear steps, which can step over thin or distant surfaces)</source>
        <translation>Strahlen überspringen ganze Bereiche einer Tiefenpyramide und sehen jedes Pixel, das sie kreuzen (aus: 32 lineare Schritte, die dünne oder ferne Flächen überspringen können)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Volumetric light (fog)</source>
        <translation>Volumetrisches Licht (Nebel)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Density</source>
        <translation>Dichte</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Extinction per world unit: light keeps e^(-density x distance) through the fog</source>
        <translation>Extinktion je Welteinheit: Licht behält durch den Nebel e^(-Dichte x Entfernung)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Anisotropy</source>
        <translation>Anisotropie</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>0 scatters the sunlight evenly, towards 1 forward (bright around the sun)</source>
        <translation>0 streut das Sonnenlicht gleichmäßig, gegen 1 nach vorn (hell um die Sonne)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Transparency</source>
        <translation>Transparenz</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Order-independent transparency</source>
        <translation>Reihenfolgeunabhängige Transparenz</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Blended surfaces composited per pixel in depth order, right where they cross or enclose each other (off: sorted back to front per object). The nearest 4 layers of a pixel are exact, farther ones are averaged; costs 72 bytes a pixel while the scene has blended surfaces</source>
        <translation>Überblendete Flächen werden pro Pixel in Tiefenreihenfolge zusammengesetzt, auch dort richtig, wo sie sich kreuzen oder umschließen (aus: pro Objekt von hinten nach vorn sortiert). Die nächsten 4 Schichten eines Pixels sind exakt, fernere werden gemittelt; kostet 72 Byte pro Pixel, solange die Szene überblendete Flächen hat</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Sky</source>
        <translation>Himmel</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Atmospheric scattering behind the scene</source>
        <translation>Atmosphärische Streuung hinter der Szene</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>A sky of air and haze lit by the sun: behind the scene, in the ambient light and as the path tracer&apos;s environment</source>
        <translation>Ein von der Sonne beleuchteter Himmel aus Luft und Dunst: hinter der Szene, im Umgebungslicht und als Umgebung des Pathtracers</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Viewport</source>
        <translation>Ansichtsfenster</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Frustum culling on the GPU</source>
        <translation>Frustum-Culling auf der GPU</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Occlusion culling (Hi-Z)</source>
        <translation>Verdeckungs-Culling (Hi-Z)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>With frustum culling: draws hidden behind nearer surfaces are skipped. Last frame&apos;s visible draws go first, the rest are tested against their depth pyramid and drawn in the same frame if anything of them shows</source>
        <translation>Mit Frustum-Culling: Zeichenaufrufe, die hinter näheren Flächen verborgen sind, werden übersprungen. Die im letzten Bild sichtbaren werden zuerst gezeichnet, die übrigen gegen deren Tiefenpyramide geprüft und im selben Bild gezeichnet, wenn etwas von ihnen zu sehen ist</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Multi-draw indirect</source>
        <translation>Multi-Draw-Indirect</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>With frustum culling: one GPU draw call per material instead of one per object</source>
        <translation>Mit Frustum-Culling: ein GPU-Zeichenaufruf pro Material statt einer pro Objekt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Highlight the selection</source>
        <translation>Auswahl hervorheben</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Render scale</source>
        <translation>Renderskalierung</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Reconstructed by Lucent&apos;s own temporal upscaler (in the spirit of AMD FSR2, which is not used)</source>
        <translation>Rekonstruiert von Lucents eigenem temporalen Upscaler (im Sinne von AMD FSR2, das nicht verwendet wird)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stretched bilinearly to the output (turn on TAA to upscale temporally)</source>
        <translation>Bilinear auf die Ausgabe gestreckt (TAA einschalten, um temporal hochzuskalieren)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rendered pixels per output pixel along each axis.</source>
        <translation>Gerenderte Pixel je Ausgabepixel pro Achse.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Below 100 %: %1.</source>
        <translation>Unter 100 %: %1.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Every output pixel is rendered.</source>
        <translation>Jedes Ausgabepixel wird gerendert.</translation>
    </message>
</context>
<context>
    <name>lucent::TimelineDock</name>
    <message>
        <location filename="../app/TimelineDock.cpp" line="+55"/>
        <source>Timeline</source>
        <translation>Zeitleiste</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>The clip on the clock: a glTF animation or a camera path</source>
        <translation>Der Clip auf der Uhr: eine glTF-Animation oder ein Kamerapfad</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>&amp;Loop</source>
        <translation>&amp;Schleife</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>At the clip&apos;s end start again, or stop on its last frame</source>
        <translation>Am Ende des Clips von vorn beginnen oder auf seinem letzten Bild anhalten</translation>
    </message>
    <message>
        <location line="+8"/>
        <source> fps</source>
        <translation> B/s</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Frames per second: scrubbing, frame steps and keys snap to frames; video export starts from it</source>
        <translation>Bilder pro Sekunde: Scrubben, Bildschritte und Schlüssel rasten auf Bilder ein; der Videoexport übernimmt den Wert</translation>
    </message>
    <message>
        <location line="+47"/>
        <source>&amp;Add Key</source>
        <translation>Schlüssel &amp;hinzufügen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Key the viewport camera at the playhead (a new camera path when the clip is none)</source>
        <translation>Die Ansichtskamera am Abspielkopf als Schlüssel setzen (ein neuer Kamerapfad, wenn kein Clip gewählt ist)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Delete Key</source>
        <translation>Schlüssel &amp;löschen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Delete the selected camera key (Delete in the timeline)</source>
        <translation>Den gewählten Kameraschlüssel löschen (Entf in der Zeitleiste)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;View Through Path</source>
        <translation>Durch den &amp;Pfad sehen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Look through the camera path&apos;s camera; a click in the viewport takes the view back</source>
        <translation>Durch die Kamera des Kamerapfads sehen; ein Klick in die Ansicht holt die Ansicht zurück</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Key at</source>
        <translation>Schlüssel bei</translation>
    </message>
    <message>
        <location line="-117"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="+118"/>
        <source>The selected key&apos;s time</source>
        <translation>Die Zeit des gewählten Schlüssels</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Path length</source>
        <translation>Pfadlänge</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>From the first key to the last: every key is retimed in proportion</source>
        <translation>Vom ersten bis zum letzten Schlüssel: alle Schlüssel werden anteilig neu getaktet</translation>
    </message>
    <message>
        <location line="+91"/>
        <source>%1 s  ·  frame %2</source>
        <translation>%1 s  ·  Bild %2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 / %2 s  ·  frame %3 of %4</source>
        <translation>%1 / %2 s  ·  Bild %3 von %4</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>Update camera key</source>
        <translation>Kameraschlüssel aktualisieren</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Add camera key</source>
        <translation>Kameraschlüssel hinzufügen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Keyed the camera at %1 s (keys: %2)</source>
        <translation>Kamera bei %1 s als Schlüssel gesetzt (Schlüssel: %2)</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Started &quot;%1&quot; with a key at %2 s: move the playhead and the view, then K again</source>
        <translation>„%1“ mit einem Schlüssel bei %2 s begonnen: Abspielkopf und Ansicht bewegen, dann wieder K</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>A camera path keeps at least one key: delete the clip&apos;s node to remove the path</source>
        <translation>Ein Kamerapfad behält mindestens einen Schlüssel: Zum Entfernen des Pfads seinen Knoten löschen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Delete camera key</source>
        <translation>Kameraschlüssel löschen</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Another key is at %1 s</source>
        <translation>Bei %1 s liegt schon ein Schlüssel</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+36"/>
        <source>Move camera key</source>
        <translation>Kameraschlüssel verschieben</translation>
    </message>
    <message>
        <location line="-21"/>
        <source>Retime camera path</source>
        <translation>Kamerapfad neu takten</translation>
    </message>
</context>
<context>
    <name>lucent::TimelineRuler</name>
    <message>
        <location filename="../widgets/TimelineRuler.cpp" line="+26"/>
        <source>Click or drag to scrub; drag a key to move it; Left/Right step a frame; Delete deletes the key</source>
        <translation>Klicken oder ziehen zum Scrubben; einen Schlüssel ziehen, um ihn zu verschieben; Links/Rechts um ein Bild; Entf löscht den Schlüssel</translation>
    </message>
</context>
<context>
    <name>lucent::TransformPanel</name>
    <message>
        <location filename="../widgets/TransformPanel.cpp" line="+27"/>
        <source>Transform</source>
        <translation>Transformation</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Translation</source>
        <translation>Position</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rotation (°)</source>
        <translation>Drehung (°)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Scale</source>
        <translation>Skalierung</translation>
    </message>
</context>
<context>
    <name>lucent::VideoExportController</name>
    <message>
        <location filename="../app/VideoExportController.cpp" line="+24"/>
        <source>Export &amp;Video...</source>
        <translation>&amp;Video exportieren...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Render the scene&apos;s animation into an MP4 video or a PNG sequence</source>
        <translation>Die Animation der Szene als MP4-Video oder PNG-Bildfolge rendern</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Video frame %v/%m</source>
        <translation>Videobild %v/%m</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stop the video export; nothing is written</source>
        <translation>Den Videoexport anhalten; nichts wird geschrieben</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>estimating time left</source>
        <translation>Restzeit wird geschätzt</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>about %1 s left</source>
        <translation>noch etwa %1 s</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>about %1 min %2 s left</source>
        <translation>noch etwa %1 min %2 s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>about %1 h %2 min left</source>
        <translation>noch etwa %1 h %2 min</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Untitled</source>
        <translation>Unbenannt</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>preparing</source>
        <translation>wird vorbereitet</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>cancelling</source>
        <translation>wird abgebrochen</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Export Video</source>
        <translation>Video exportieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A video export is running. Stop it and close?</source>
        <translation>Ein Videoexport läuft. Anhalten und schließen?</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>starting the renderer</source>
        <translation>Renderer startet</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>The video export was cancelled; nothing was written.</source>
        <translation>Der Videoexport wurde abgebrochen; nichts wurde geschrieben.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The video export failed.</source>
        <translation>Der Videoexport ist fehlgeschlagen.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Video Export Failed</source>
        <translation>Videoexport fehlgeschlagen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The video could not be exported.</source>
        <translation>Das Video konnte nicht exportiert werden.</translation>
    </message>
</context>
<context>
    <name>lucent::VideoExportDialog</name>
    <message>
        <location filename="../app/VideoExportDialog.cpp" line="+50"/>
        <source>1 frame</source>
        <translation>1 Bild</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 frames</source>
        <translation>%1 Bilder</translation>
    </message>
    <message>
        <location line="+16"/>
        <location line="+326"/>
        <location line="+12"/>
        <location line="+5"/>
        <source>Export Video</source>
        <translation>Video exportieren</translation>
    </message>
    <message>
        <location line="-338"/>
        <source>MP4 video (H.264)</source>
        <translation>MP4-Video (H.264)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PNG image sequence</source>
        <translation>PNG-Bildfolge</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>OpenEXR image sequence (linear, half float)</source>
        <translation>OpenEXR-Bildfolge (linear, Half-Float)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The scene&apos;s radiance before tonemapping, for compositing or grading</source>
        <translation>Die Strahldichte der Szene vor dem Tonemapping, für Compositing oder Grading</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Browse...</source>
        <translation>&amp;Durchsuchen...</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>H.264 constant rate factor: lower is better and larger; 18 looks lossless, 23 is the common default, 0 is lossless</source>
        <translation>H.264 Constant Rate Factor: kleiner ist besser und größer; 18 wirkt verlustfrei, 23 ist der übliche Standard, 0 ist verlustfrei</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Output</source>
        <translation>Ausgabe</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+119"/>
        <source>F&amp;ile:</source>
        <translation>&amp;Datei:</translation>
    </message>
    <message>
        <location line="-118"/>
        <source>&amp;Format:</source>
        <translation>&amp;Format:</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Quality (CRF):</source>
        <translation>&amp;Qualität (CRF):</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Rasterizer</source>
        <translation>Rasterisierer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rasterizer with global illumination (VXGI)</source>
        <translation>Rasterisierer mit globaler Beleuchtung (VXGI)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Path tracer</source>
        <translation>Pfadverfolger</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Denoise</source>
        <translation>&amp;Entrauschen</translation>
    </message>
    <message>
        <location line="+6"/>
        <location line="+2"/>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Rendering</source>
        <translation>Rendern</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Method:</source>
        <translation>&amp;Verfahren:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sam&amp;ples per pixel:</source>
        <translation>&amp;Samples pro Pixel:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Si&amp;ze:</source>
        <translation>&amp;Größe:</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>None (the scene at rest)</source>
        <translation>Keiner (die Szene in Ruhe)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Animation %1</source>
        <translation>Animation %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source> fps</source>
        <translation> B/s</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>to</source>
        <translation>bis</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Framing of the whole scene</source>
        <translation>Ausschnitt der ganzen Szene</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Animation</source>
        <translation>Animation</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Clip:</source>
        <translation>&amp;Clip:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Frame &amp;rate:</source>
        <translation>Bild&amp;rate:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fram&amp;es:</source>
        <translation>&amp;Bilder:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>C&amp;amera:</source>
        <translation>&amp;Kamera:</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>&amp;Start</source>
        <translation>&amp;Starten</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>F&amp;older:</source>
        <translation>&amp;Ordner:</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>The viewport&apos;s view</source>
        <translation>Die Ansicht des Viewports</translation>
    </message>
    <message>
        <location line="+104"/>
        <source>Choose a folder for the frames.</source>
        <translation>Einen Ordner für die Bilder wählen.</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Choose a file for the video.</source>
        <translation>Eine Datei für das Video wählen.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&quot;%1&quot; is a file: the frames need a folder.</source>
        <translation>„%1“ ist eine Datei: Die Bilder brauchen einen Ordner.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&quot;%1&quot; is a folder: name a video file, or export a PNG sequence.</source>
        <translation>„%1“ ist ein Ordner: Eine Videodatei angeben oder eine PNG-Bildfolge exportieren.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>An H.264 video needs an even width and height.</source>
        <translation>Ein H.264-Video braucht eine gerade Breite und Höhe.</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>(%1, %2 s)</source>
        <translation>(%1, %2 s)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Folder for the Frames</source>
        <translation>Ordner für die Bilder</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>MP4 video (*.mp4)</source>
        <translation>MP4-Video (*.mp4)</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>&quot;%1&quot; exists. Replace it when the export succeeds?</source>
        <translation>„%1“ existiert. Ersetzen, wenn der Export gelingt?</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&quot;%1&quot; already holds frames. Replace those of the same numbers when the export succeeds?</source>
        <translation>„%1“ enthält schon Bilder. Die mit denselben Nummern ersetzen, wenn der Export gelingt?</translation>
    </message>
</context>
<context>
    <name>lucent::VideoExportJob</name>
    <message>
        <location filename="../app/VideoExportJob.cpp" line="+32"/>
        <source>Could not move the export to &quot;%1&quot;: %2</source>
        <translation>Der Export konnte nicht nach „%1“ verschoben werden: %2</translation>
    </message>
    <message>
        <location line="+62"/>
        <source>The scene has no animation %1.</source>
        <translation>Die Szene hat keine Animation %1.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>A still scene needs a frame range.</source>
        <translation>Eine unbewegte Szene braucht einen Bildbereich.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>The frame range %1 to %2 holds no frame.</source>
        <translation>Der Bildbereich %1 bis %2 enthält kein Bild.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>No output was given.</source>
        <translation>Es wurde keine Ausgabe angegeben.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Could not create the folder &quot;%1&quot;.</source>
        <translation>Der Ordner „%1“ konnte nicht angelegt werden.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&quot;%1&quot; is a file, not a folder for the frames.</source>
        <translation>„%1“ ist eine Datei, kein Ordner für die Bilder.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&quot;%1&quot; is a folder: name a video file.</source>
        <translation>„%1“ ist ein Ordner: Eine Videodatei angeben.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The folder &quot;%1&quot; does not exist.</source>
        <translation>Der Ordner „%1“ existiert nicht.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Cannot write in &quot;%1&quot;: %2</source>
        <translation>In „%1“ kann nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Cannot make a temporary folder: %1</source>
        <translation>Ein temporärer Ordner kann nicht angelegt werden: %1</translation>
    </message>
    <message>
        <location line="+46"/>
        <location line="+109"/>
        <location line="+5"/>
        <location line="+71"/>
        <source>The export was cancelled.</source>
        <translation>Der Export wurde abgebrochen.</translation>
    </message>
    <message>
        <location line="-182"/>
        <source>Could not write the scene for the exporter: %1</source>
        <translation>Die Szene für den Exporter konnte nicht geschrieben werden: %1</translation>
    </message>
    <message>
        <location line="+108"/>
        <source>The exporter crashed.</source>
        <translation>Der Exporter ist abgestürzt.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The exporter crashed:
%1</source>
        <translation>Der Exporter ist abgestürzt:
%1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The exporter stopped with exit code %1.</source>
        <translation>Der Exporter endete mit dem Code %1.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>1 frame</source>
        <translation>1 Bild</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 frames</source>
        <translation>%1 Bilder</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Wrote %1 to &quot;%2&quot;.</source>
        <translation>%1 nach „%2“ geschrieben.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Wrote &quot;%1&quot; (%2).</source>
        <translation>„%1“ geschrieben (%2).</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Could not start the exporter &quot;%1&quot;: %2</source>
        <translation>Der Exporter „%1“ konnte nicht gestartet werden: %2</translation>
    </message>
</context>
<context>
    <name>lucent::Viewport</name>
    <message>
        <location filename="../widgets/Viewport.cpp" line="+312"/>
        <source>Could not load the OpenGL 4.5 functions.</source>
        <translation>Die OpenGL-4.5-Funktionen konnten nicht geladen werden.</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>The renderer could not start: %1</source>
        <translation>Der Renderer konnte nicht starten: %1</translation>
    </message>
</context>
<context>
    <name>lucent::VoxelGridDock</name>
    <message>
        <location filename="../widgets/VoxelGridDock.cpp" line="+33"/>
        <source>Voxel Grid</source>
        <translation>Voxelgitter</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Voxels along the grid&apos;s longest side; the other sides get as many as their length needs</source>
        <translation>Voxel entlang der längsten Seite des Gitters; die anderen Seiten erhalten so viele, wie ihre Länge braucht</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Resolution</source>
        <translation>Auflösung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fit the scene&apos;s bounds</source>
        <translation>An die Grenzen der Szene anpassen</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Minimum</source>
        <translation>Minimum</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Maximum</source>
        <translation>Maximum</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Handles in the viewport (drag a face)</source>
        <translation>Griffe im Ansichtsfenster (eine Seite ziehen)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Set to the Scene&apos;s Bounds</source>
        <translation>Auf die Grenzen der Szene setzen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Follow the camera (a box of this size around it)</source>
        <translation>Der Kamera folgen (eine Box dieser Größe um sie)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Anisotropic mips (less light through thin walls)</source>
        <translation>Anisotrope Mips (weniger Licht durch dünne Wände)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Bounces in the voxels</source>
        <translation>Lichtsprünge in den Voxeln</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Ray marched from the camera</source>
        <translation>Von der Kamera aus abgetastet</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+23"/>
        <source>Slice</source>
        <translation>Schnitt</translation>
    </message>
    <message>
        <location line="-22"/>
        <source>View</source>
        <translation>Ansicht</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Radiance</source>
        <translation>Strahldichte</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Opacity</source>
        <translation>Deckkraft</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Channel</source>
        <translation>Kanal</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Mip level</source>
        <translation>Mip-Stufe</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>+X</source>
        <translation>+X</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>-X</source>
        <translation>-X</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>+Y</source>
        <translation>+Y</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>-Y</source>
        <translation>-Y</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>+Z</source>
        <translation>+Z</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>-Z</source>
        <translation>-Z</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Anisotropic mips: the level as a cone travelling this way sees it</source>
        <translation>Anisotrope Mips: die Stufe, wie ein Kegel in dieser Richtung sie sieht</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Seen along</source>
        <translation>Gesehen entlang</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>X</source>
        <translation>X</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Y</source>
        <translation>Y</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Z</source>
        <translation>Z</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Slice across</source>
        <translation>Schnitt quer zu</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Refresh</source>
        <translation>Aktualisieren</translation>
    </message>
    <message>
        <location line="+144"/>
        <source>Not voxelized yet.</source>
        <translation>Noch nicht voxelisiert.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Global illumination is off: View &gt; Global Illumination (Ctrl+Shift+G) voxelizes the scene.</source>
        <translation>Globale Beleuchtung ist aus: Ansicht &gt; Globale Beleuchtung (Strg+Umschalt+G) voxelisiert die Szene.</translation>
    </message>
    <message>
        <location line="+40"/>
        <source>%1 x %2 x %3 voxels of %4 · %5 MiB on the GPU · %6% occupied · level %7: %8 x %9 x %10</source>
        <translation>%1 x %2 x %3 Voxel zu %4 · %5 MiB auf der GPU · %6 % belegt · Stufe %7: %8 x %9 x %10</translation>
    </message>
</context>
</TS>
