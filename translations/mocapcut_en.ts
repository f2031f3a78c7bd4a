<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>AsfAmcReader</name>
    <message numerus="yes">
        <source>bone &apos;%1&apos; has %n degree(s) of freedom but the line has %2 value(s)</source>
        <translation>
            <numerusform>bone &apos;%1&apos; has %n degree of freedom but the line has %2 value(s)</numerusform>
            <numerusform>bone &apos;%1&apos; has %n degrees of freedom but the line has %2 value(s)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>&apos;%1&apos; needs %n number(s)</source>
        <translation>
            <numerusform>&apos;%1&apos; needs %n number</numerusform>
            <numerusform>&apos;%1&apos; needs %n numbers</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>&apos;%1&apos; takes %n number(s); unexpected &apos;%2&apos;</source>
        <translation>
            <numerusform>&apos;%1&apos; takes %n number; unexpected &apos;%2&apos;</numerusform>
            <numerusform>&apos;%1&apos; takes %n numbers; unexpected &apos;%2&apos;</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>more than %n bones</source>
        <translation>
            <numerusform>more than %n bone</numerusform>
            <numerusform>more than %n bones</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>the hierarchy is nested more than %n levels deep</source>
        <translation>
            <numerusform>the hierarchy is nested more than %n level deep</numerusform>
            <numerusform>the hierarchy is nested more than %n levels deep</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>more than %n frames</source>
        <translation>
            <numerusform>more than %n frame</numerusform>
            <numerusform>more than %n frames</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>AssimpReader</name>
    <message numerus="yes">
        <source>%n joint(s) have no keys in the animation and keep their rest pose: %1</source>
        <translation>
            <numerusform>%n joint has no keys in the animation and keeps its rest pose: %1</numerusform>
            <numerusform>%n joints have no keys in the animation and keep their rest pose: %1</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>BoneMap</name>
    <message numerus="yes">
        <source>Could not find %n feature bone(s) from the joint names: %1. Map them by hand: for each bone choose the joint nearer the root and the joint farther from it.
%2</source>
        <translation>
            <numerusform>Could not find %n feature bone from the joint names: %1. Map it by hand: choose the joint nearer the root and the joint farther from it.
%2</numerusform>
            <numerusform>Could not find %n feature bones from the joint names: %1. Map them by hand: for each bone choose the joint nearer the root and the joint farther from it.
%2</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>BvhReader</name>
    <message numerus="yes">
        <source>CHANNELS declares %1 channels but the line lists %n</source>
        <translation>
            <numerusform>CHANNELS declares %1 channels but the line lists %n</numerusform>
            <numerusform>CHANNELS declares %1 channels but the line lists %n</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Frames: says %n frame(s) but no motion rows follow; the file is truncated</source>
        <translation>
            <numerusform>Frames: says %n frame but no motion rows follow; the file is truncated</numerusform>
            <numerusform>Frames: says %n frames but no motion rows follow; the file is truncated</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Frames: says %1 but %n row(s) follow; using the rows</source>
        <translation>
            <numerusform>Frames: says %1 but %n row follows; using the rows</numerusform>
            <numerusform>Frames: says %1 but %n rows follow; using the rows</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>Cli</name>
    <message numerus="yes">
        <source>%1: %2 frames, %n cut(s)</source>
        <translation>
            <numerusform>%1: %2 frames, %n cut</numerusform>
            <numerusform>%1: %2 frames, %n cuts</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1: %n candidate(s), %2 confirmed cut(s) kept</source>
        <translation>
            <numerusform>%1: %n candidate, %2 confirmed cut(s) kept</numerusform>
            <numerusform>%1: %n candidates, %2 confirmed cut(s) kept</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n take(s) searched in %1 ms</source>
        <translation>
            <numerusform>%n take searched in %1 ms</numerusform>
            <numerusform>%n takes searched in %1 ms</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1: %2 frames at %3 fps; method %4 (param %5, cutoff %6 Hz); %n candidate(s)</source>
        <translation>
            <numerusform>%1: %2 frames at %3 fps; method %4 (param %5, cutoff %6 Hz); %n candidate</numerusform>
            <numerusform>%1: %2 frames at %3 fps; method %4 (param %5, cutoff %6 Hz); %n candidates</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n clip(s) written to %1</source>
        <translation>
            <numerusform>%n clip written to %1</numerusform>
            <numerusform>%n clips written to %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1, %n setting(s) (%2); in-sample at %3: P %4 %, R %5 %, F1 %6 %</source>
        <translation>
            <numerusform>%1, %n setting (%2); in-sample at %3: P %4 %, R %5 %, F1 %6 %</numerusform>
            <numerusform>%1, %n settings (%2); in-sample at %3: P %4 %, R %5 %, F1 %6 %</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1: %n confirmed cut(s) and their clip labels from the ground truth</source>
        <translation>
            <numerusform>%1: %n confirmed cut and its clip labels from the ground truth</numerusform>
            <numerusform>%1: %n confirmed cuts and their clip labels from the ground truth</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 has %n animation(s); --animation %2 is not one of them</source>
        <translation>
            <numerusform>%1 has %n animation; --animation %2 is not one of them</numerusform>
            <numerusform>%1 has %n animations; --animation %2 is not one of them</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1: there is no clip %2; take &apos;%3&apos; has %n clip(s)</source>
        <translation>
            <numerusform>%1: there is no clip %2; take &apos;%3&apos; has %n clip</numerusform>
            <numerusform>%1: there is no clip %2; take &apos;%3&apos; has %n clips</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>loop: frames %1-%2 (%3 frames, %n cycle(s))</source>
        <translation>
            <numerusform>loop: frames %1-%2 (%3 frames, %n cycle)</numerusform>
            <numerusform>loop: frames %1-%2 (%3 frames, %n cycles)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>with a %n-frame seam blend: %1x (largest step in the blend %2x)</source>
        <translation>
            <numerusform>with a %n-frame seam blend: %1x (largest step in the blend %2x)</numerusform>
            <numerusform>with a %n-frame seam blend: %1x (largest step in the blend %2x)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>analysing %n take(s) without a feature cache (%1 at a time)</source>
        <translation>
            <numerusform>analysing %n take without a feature cache (%1 at a time)</numerusform>
            <numerusform>analysing %n takes without a feature cache (%1 at a time)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1: %n take(s), %2 with a feature cache, %3 missing, in %4</source>
        <translation>
            <numerusform>%1: %n take, %2 with a feature cache, %3 missing, in %4</numerusform>
            <numerusform>%1: %n takes, %2 with a feature cache, %3 missing, in %4</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n take(s)</source>
        <translation>
            <numerusform>%n take</numerusform>
            <numerusform>%n takes</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Not curated yet, so not scored (%n take(s)): %1</source>
        <translation>
            <numerusform>Not curated yet, so not scored (%n take): %1</numerusform>
            <numerusform>Not curated yet, so not scored (%n takes): %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n take(s) without a recorded proposal (added without detection, or by an older MocapCut).</source>
        <translation>
            <numerusform>%n take without a recorded proposal (added without detection, or by an older MocapCut).</numerusform>
            <numerusform>%n takes without a recorded proposal (added without detection, or by an older MocapCut).</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n labelled clip(s) in %1</source>
        <translation>
            <numerusform>%n labelled clip in %1</numerusform>
            <numerusform>%n labelled clips in %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n clip(s) labelled “%1” in %2</source>
        <translation>
            <numerusform>%n clip labelled “%1” in %2</numerusform>
            <numerusform>%n clips labelled “%1” in %2</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>hint: move the missing file(s) back, or give the take(s) their new place: &quot;source&quot; in the project file, or Take ▸ Locate Source File… in the editor (%n take(s) without a source file)</source>
        <translation>
            <numerusform>hint: move the missing file back, or give the take its new place: &quot;source&quot; in the project file, or Take ▸ Locate Source File… in the editor (%n take without a source file)</numerusform>
            <numerusform>hint: move the missing files back, or give the takes their new place: &quot;source&quot; in the project file, or Take ▸ Locate Source File… in the editor (%n takes without a source file)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>choosing the detector: %n curated take(s) each held out from the others…</source>
        <translation>
            <numerusform>choosing the detector: %n curated take held out from the others…</numerusform>
            <numerusform>choosing the detector: %n curated takes each held out from the others…</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 … and %n more (--json lists them all)</source>
        <translation>
            <numerusform>%1 … and %n more (--json lists them all)</numerusform>
            <numerusform>%1 … and %n more (--json lists them all)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 … and %n more</source>
        <translation>
            <numerusform>%1 … and %n more</numerusform>
            <numerusform>%1 … and %n more</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>note: %n file(s) in %1 match no take of the project (a file is named after its take&apos;s file) and were skipped: %2</source>
        <translation>
            <numerusform>note: %n file in %1 matches no take of the project (a file is named after its take&apos;s file) and was skipped: %2</numerusform>
            <numerusform>note: %n files in %1 match no take of the project (a file is named after its take&apos;s file) and were skipped: %2</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n take file(s) below the folders given already in the project, skipped</source>
        <translation>
            <numerusform>%n take file below the folders given already in the project, skipped</numerusform>
            <numerusform>%n take files below the folders given already in the project, skipped</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>warning: the source files of %n take(s) are missing, their clips were not exported: %1</source>
        <translation>
            <numerusform>warning: the source file of %n take is missing, its clips were not exported: %1</numerusform>
            <numerusform>warning: the source files of %n takes are missing, their clips were not exported: %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n take(s) not curated yet proposed again, learned from %1:</source>
        <translation>
            <numerusform>%n take not curated yet proposed again, learned from %1:</numerusform>
            <numerusform>%n takes not curated yet proposed again, learned from %1:</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n curated take(s)</source>
        <translation>
            <numerusform>%n curated take</numerusform>
            <numerusform>%n curated takes</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n labelled clip(s)</source>
        <translation>
            <numerusform>%n labelled clip</numerusform>
            <numerusform>%n labelled clips</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n suggested label(s)</source>
        <translation>
            <numerusform>%n suggested label</numerusform>
            <numerusform>%n suggested labels</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1: %n candidate(s), %2</source>
        <translation>
            <numerusform>%1: %n candidate, %2</numerusform>
            <numerusform>%1: %n candidates, %2</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>note: no curated take is of the performer of %n take(s) (by the bone lengths): %1; their labels come from other people&apos;s takes: check them, whatever their confidence</source>
        <translation>
            <numerusform>note: no curated take is of the performer of %n take (by the bone lengths): %1; its labels come from other people&apos;s takes: check them, whatever their confidence</numerusform>
            <numerusform>note: no curated take is of the performer of %n takes (by the bone lengths): %1; their labels come from other people&apos;s takes: check them, whatever their confidence</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ClipExporter</name>
    <message numerus="yes">
        <source>The folder %1 already holds %n file(s) this export would replace, such as %2.</source>
        <translation>
            <numerusform>The folder %1 already holds %n file this export would replace, such as %2.</numerusform>
            <numerusform>The folder %1 already holds %n files this export would replace, such as %2.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>Commands</name>
    <message numerus="yes">
        <source>Detect cuts (%n candidate(s))</source>
        <translation>
            <numerusform>Detect cuts (%n candidate)</numerusform>
            <numerusform>Detect cuts (%n candidates)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Confirm %n cut(s)</source>
        <translation>
            <numerusform>Confirm %n cut</numerusform>
            <numerusform>Confirm %n cuts</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Mark %n cut(s) as candidates</source>
        <translation>
            <numerusform>Mark %n cut as candidate</numerusform>
            <numerusform>Mark %n cuts as candidates</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Remove %n cut(s) between frames %1 and %2</source>
        <translation>
            <numerusform>Remove %n cut between frames %1 and %2</numerusform>
            <numerusform>Remove %n cuts between frames %1 and %2</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Label %n clip(s) as &quot;%1&quot;</source>
        <translation>
            <numerusform>Label %n clip as &quot;%1&quot;</numerusform>
            <numerusform>Label %n clips as &quot;%1&quot;</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Accept %n suggested label(s)</source>
        <translation>
            <numerusform>Accept %n suggested label</numerusform>
            <numerusform>Accept %n suggested labels</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Learn from this project (%n candidate(s))</source>
        <translation>
            <numerusform>Learn from this project (%n candidate)</numerusform>
            <numerusform>Learn from this project (%n candidates)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>CutList</name>
    <message numerus="yes">
        <source>There is no clip %1 (the take has %n clip(s)).</source>
        <translation>
            <numerusform>There is no clip %1 (the take has %n clip).</numerusform>
            <numerusform>There is no clip %1 (the take has %n clips).</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>A clip keeps at least %n frame(s) (the detection&apos;s minimum clip): the cut can go as far as frame %1.</source>
        <translation>
            <numerusform>A clip keeps at least %n frame (the detection&apos;s minimum clip): the cut can go as far as frame %1.</numerusform>
            <numerusform>A clip keeps at least %n frames (the detection&apos;s minimum clip): the cut can go as far as frame %1.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>A clip keeps at least %n frame(s) (the detection&apos;s minimum clip): the cut at frame %1 cannot move that way.</source>
        <translation>
            <numerusform>A clip keeps at least %n frame (the detection&apos;s minimum clip): the cut at frame %1 cannot move that way.</numerusform>
            <numerusform>A clip keeps at least %n frames (the detection&apos;s minimum clip): the cut at frame %1 cannot move that way.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>DetectorChooser</name>
    <message numerus="yes">
        <source>Learned from this project: %1 edits per take vs %2 for change points, on %n curated take(s).</source>
        <translation>
            <numerusform>Learned from this project: %1 edits per take vs %2 for change points, on %n curated take.</numerusform>
            <numerusform>Learned from this project: %1 edits per take vs %2 for change points, on %n curated takes.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Change points (sensitivity %1): %2 edits per take vs %3 learned from this project, on %n curated take(s).</source>
        <translation>
            <numerusform>Change points (sensitivity %1): %2 edits per take vs %3 learned from this project, on %n curated take.</numerusform>
            <numerusform>Change points (sensitivity %1): %2 edits per take vs %3 learned from this project, on %n curated takes.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>LoopBrackets</name>
    <message numerus="yes">
        <source>Loop %1–%2, %n cycle(s)</source>
        <translation>
            <numerusform>Loop %1–%2, %n cycle</numerusform>
            <numerusform>Loop %1–%2, %n cycles</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Loop range of clip %1: frames %2–%3, %n whole cycle(s), %4 s. Export writes these frames, so the file plays seamlessly on repeat.</source>
        <translation>
            <numerusform>Loop range of clip %1: frames %2–%3, %n whole cycle, %4 s. Export writes these frames, so the file plays seamlessly on repeat.</numerusform>
            <numerusform>Loop range of clip %1: frames %2–%3, %n whole cycles, %4 s. Export writes these frames, so the file plays seamlessly on repeat.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>LoopFinder</name>
    <message numerus="yes">
        <source>Frames %1-%2 are too short for %n cycle(s).</source>
        <translation>
            <numerusform>Frames %1-%2 are too short for %n cycle.</numerusform>
            <numerusform>Frames %1-%2 are too short for %n cycles.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>LoopNotice</name>
    <message numerus="yes">
        <source>%n loop range(s) no longer fit inside their clips and were cleared; Undo brings them back.</source>
        <translation>
            <numerusform>%n loop range no longer fits inside its clip and was cleared; Undo brings it back.</numerusform>
            <numerusform>%n loop ranges no longer fit inside their clips and were cleared; Undo brings them back.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n loop range(s) fit inside their clips again and are kept.</source>
        <translation>
            <numerusform>%n loop range fits inside its clip again and is kept.</numerusform>
            <numerusform>%n loop ranges fit inside their clips again and are kept.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>OpenFailureReport</name>
    <message numerus="yes">
        <source>%n file(s) could not be opened:</source>
        <translation>
            <numerusform>%n file could not be opened:</numerusform>
            <numerusform>%n files could not be opened:</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n file(s) opened with problems:</source>
        <translation>
            <numerusform>%n file opened with problems:</numerusform>
            <numerusform>%n files opened with problems:</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n file(s) could not be opened</source>
        <translation>
            <numerusform>%n file could not be opened</numerusform>
            <numerusform>%n files could not be opened</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n opened with problems</source>
        <translation>
            <numerusform>%n opened with problems</numerusform>
            <numerusform>%n opened with problems</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>… and %n more (Show Details)</source>
        <translation>
            <numerusform>… and %n more (Show Details)</numerusform>
            <numerusform>… and %n more (Show Details)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ProjectLoader</name>
    <message numerus="yes">
        <source>%n cut(s) beyond its last frame were dropped</source>
        <translation>
            <numerusform>%n cut beyond its last frame was dropped</numerusform>
            <numerusform>%n cuts beyond its last frame were dropped</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ProjectReader</name>
    <message numerus="yes">
        <source>%1 entries for %n clip(s)</source>
        <translation>
            <numerusform>%1 entries for %n clip</numerusform>
            <numerusform>%1 entries for %n clips</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>mocapcut::ClipTableModel</name>
    <message numerus="yes">
        <source>Clip %1: frames %2–%3 (%n frames, %4 s)</source>
        <translation>
            <numerusform>Clip %1: frames %2–%3 (%n frame, %4 s)</numerusform>
            <numerusform>Clip %1: frames %2–%3 (%n frames, %4 s)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>mocapcut::ClipsPanel</name>
    <message numerus="yes">
        <source>%n clip(s) with a suggested label, learned from this project</source>
        <translation>
            <numerusform>%n clip with a suggested label, learned from this project</numerusform>
            <numerusform>%n clips with a suggested label, learned from this project</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n clip(s) with a suggested label, learned only from other performers&apos; takes: check them</source>
        <translation>
            <numerusform>%n clip with a suggested label, learned only from other performers&apos; takes: check it</numerusform>
            <numerusform>%n clips with a suggested label, learned only from other performers&apos; takes: check them</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>mocapcut::DetectionPanel</name>
    <message numerus="yes">
        <source>%n candidate(s)</source>
        <translation>
            <numerusform>%n candidate</numerusform>
            <numerusform>%n candidates</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n confirmed</source>
        <translation>
            <numerusform>%n confirmed</numerusform>
            <numerusform>%n confirmed</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n clip(s)</source>
        <translation>
            <numerusform>%n clip</numerusform>
            <numerusform>%n clips</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n suggested label(s)</source>
        <translation>
            <numerusform>%n suggested label</numerusform>
            <numerusform>%n suggested labels</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>mocapcut::DocumentController</name>
    <message numerus="yes">
        <source>MocapCut found unsaved work from %1 (%n take(s), autosaved %2). Recover it?</source>
        <translation>
            <numerusform>MocapCut found unsaved work from %1 (%n take, autosaved %2). Recover it?</numerusform>
            <numerusform>MocapCut found unsaved work from %1 (%n takes, autosaved %2). Recover it?</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Exported %n clip(s) to %1</source>
        <translation>
            <numerusform>Exported %n clip to %1</numerusform>
            <numerusform>Exported %n clips to %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>… and %n more</source>
        <translation>
            <numerusform>… and %n more</numerusform>
            <numerusform>… and %n more</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The folder %1 already holds %n file(s) this export would write. Replace them?</source>
        <translation>
            <numerusform>The folder %1 already holds %n file this export would write. Replace it?</numerusform>
            <numerusform>The folder %1 already holds %n files this export would write. Replace them?</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 holds %n animation(s); each is a take of its own</source>
        <translation>
            <numerusform>%1 holds %n animation; each is a take of its own</numerusform>
            <numerusform>%1 holds %n animations; each is a take of its own</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1: %n frame(s)</source>
        <translation>
            <numerusform>%1: %n frame</numerusform>
            <numerusform>%1: %n frames</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Feature cache: %n take(s) analysed</source>
        <translation>
            <numerusform>Feature cache: %n take analysed</numerusform>
            <numerusform>Feature cache: %n takes analysed</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Export cancelled: %n clip(s) written to %1 before it stopped</source>
        <translation>
            <numerusform>Export cancelled: %n clip written to %1 before it stopped</numerusform>
            <numerusform>Export cancelled: %n clips written to %1 before it stopped</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n clip(s)</source>
        <translation>
            <numerusform>%n clip</numerusform>
            <numerusform>%n clips</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n take(s)</source>
        <translation>
            <numerusform>%n take</numerusform>
            <numerusform>%n takes</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Take ▸ Locate Source File… points a take to the file it should use now (%n take(s) without a source file).</source>
        <translation>
            <numerusform>Take ▸ Locate Source File… points a take to the file it should use now (%n take without a source file).</numerusform>
            <numerusform>Take ▸ Locate Source File… points a take to the file it should use now (%n takes without a source file).</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>MocapCut found unsaved work of an untitled project (%n take(s), autosaved %1). Recover it?</source>
        <translation>
            <numerusform>MocapCut found unsaved work of an untitled project (%n take, autosaved %1). Recover it?</numerusform>
            <numerusform>MocapCut found unsaved work of an untitled project (%n takes, autosaved %1). Recover it?</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>… and %n more</source>
        <comment>takes not exported</comment>
        <translation>
            <numerusform>… and %n more</numerusform>
            <numerusform>… and %n more</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The source files of %n take(s) are missing, so their clips were not exported; the other takes&apos; clips were:
%1</source>
        <translation>
            <numerusform>The source file of %n take is missing, so its clips were not exported; the other takes&apos; clips were:
%1</numerusform>
            <numerusform>The source files of %n takes are missing, so their clips were not exported; the other takes&apos; clips were:
%1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Exports %n clip(s) of %1 (clips marked Exclude are left out).</source>
        <translation>
            <numerusform>Exports %n clip of %1 (clips marked Exclude are left out).</numerusform>
            <numerusform>Exports %n clips of %1 (clips marked Exclude are left out).</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Exports the clips of every take of the project (%n take(s)).</source>
        <translation>
            <numerusform>Exports the clips of every take of the project (%n take).</numerusform>
            <numerusform>Exports the clips of every take of the project (%n takes).</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 %n of them not curated yet: their clips are cut where their cuts stand now, candidates included.</source>
        <translation>
            <numerusform>%1 %n of them is not curated yet: its clips are cut where its cuts stand now, candidates included.</numerusform>
            <numerusform>%1 %n of them are not curated yet: their clips are cut where their cuts stand now, candidates included.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>mocapcut::ExportFormatDialog</name>
    <message numerus="yes">
        <source> frame(s)</source>
        <comment>after the seam blend&apos;s frame count</comment>
        <translation>
            <numerusform> frame</numerusform>
            <numerusform> frames</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>&amp;Only the %n curated take(s)</source>
        <translation>
            <numerusform>&amp;Only the %n curated take</numerusform>
            <numerusform>&amp;Only the %n curated takes</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>mocapcut::GroundTruthController</name>
    <message numerus="yes">
        <source>Imported %n true cut(s) for %1.</source>
        <translation>
            <numerusform>Imported %n true cut for %1.</numerusform>
            <numerusform>Imported %n true cuts for %1.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>mocapcut::GroundTruthPanel</name>
    <message numerus="yes">
        <source>%1: %n true cut(s)</source>
        <translation>
            <numerusform>%1: %n true cut</numerusform>
            <numerusform>%1: %n true cuts</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>mocapcut::LibraryClipsDialog</name>
    <message numerus="yes">
        <source>&amp;Export %n Selected…</source>
        <translation>
            <numerusform>&amp;Export %n Selected…</numerusform>
            <numerusform>&amp;Export %n Selected…</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n labelled clip(s)</source>
        <translation>
            <numerusform>%n labelled clip</numerusform>
            <numerusform>%n labelled clips</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n clip(s) labelled “%1”</source>
        <translation>
            <numerusform>%n clip labelled “%1”</numerusform>
            <numerusform>%n clips labelled “%1”</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n take(s)</source>
        <translation>
            <numerusform>%n take</numerusform>
            <numerusform>%n takes</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>mocapcut::LibraryClipsModel</name>
    <message numerus="yes">
        <source>%1–%2, %n cycle(s)</source>
        <translation>
            <numerusform>%1–%2, %n cycle</numerusform>
            <numerusform>%1–%2, %n cycles</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>mocapcut::LibraryProposer</name>
    <message numerus="yes">
        <source>Proposed cuts and labels for %n take(s), learned from %1.</source>
        <translation>
            <numerusform>Proposed cuts and labels for %n take, learned from %1.</numerusform>
            <numerusform>Proposed cuts and labels for %n takes, learned from %1.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n curated take(s)</source>
        <translation>
            <numerusform>%n curated take</numerusform>
            <numerusform>%n curated takes</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 and %n more</source>
        <translation>
            <numerusform>%1 and %n more</numerusform>
            <numerusform>%1 and %n more</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>mocapcut::MakeLoopDialog</name>
    <message numerus="yes">
        <source>Loop: frames %1-%2 (%3 s, %n cycle(s)).</source>
        <translation>
            <numerusform>Loop: frames %1-%2 (%3 s, %n cycle).</numerusform>
            <numerusform>Loop: frames %1-%2 (%3 s, %n cycles).</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>mocapcut::ProposalStatsDialog</name>
    <message numerus="yes">
        <source>%n curated take(s)</source>
        <translation>
            <numerusform>%n curated take</numerusform>
            <numerusform>%n curated takes</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>On %n curated take(s), the proposals needed %1 edits where cutting by hand takes %2 (kept %3 of %4 proposed cuts, %5 of them moved; %6 deleted, %7 inserted); %8 of %9 proposed labels were accepted.</source>
        <translation>
            <numerusform>On %n curated take, the proposals needed %1 edits where cutting by hand takes %2 (kept %3 of %4 proposed cuts, %5 of them moved; %6 deleted, %7 inserted); %8 of %9 proposed labels were accepted.</numerusform>
            <numerusform>On %n curated takes, the proposals needed %1 edits where cutting by hand takes %2 (kept %3 of %4 proposed cuts, %5 of them moved; %6 deleted, %7 inserted); %8 of %9 proposed labels were accepted.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n take(s) have no recorded proposal (added without detection, or saved by an older MocapCut).</source>
        <translation>
            <numerusform>%n take has no recorded proposal (added without detection, or saved by an older MocapCut).</numerusform>
            <numerusform>%n takes have no recorded proposal (added without detection, or saved by an older MocapCut).</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>On %n curated take(s), the proposals needed %1 edits where cutting by hand takes %2 (kept %3 of %4 proposed cuts, %5 of them moved; %6 deleted, %7 inserted); no label was proposed.</source>
        <translation>
            <numerusform>On %n curated take, the proposals needed %1 edits where cutting by hand takes %2 (kept %3 of %4 proposed cuts, %5 of them moved; %6 deleted, %7 inserted); no label was proposed.</numerusform>
            <numerusform>On %n curated takes, the proposals needed %1 edits where cutting by hand takes %2 (kept %3 of %4 proposed cuts, %5 of them moved; %6 deleted, %7 inserted); no label was proposed.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Automatic detector for added takes: comparing the detectors on the %n curated take(s)…</source>
        <translation>
            <numerusform>Automatic detector for added takes: comparing the detectors on the %n curated take…</numerusform>
            <numerusform>Automatic detector for added takes: comparing the detectors on the %n curated takes…</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>mocapcut::ReviewController</name>
    <message numerus="yes">
        <source>Review ended: %1 accepted, %2 rejected, %3 nudged of %n proposal(s)</source>
        <translation>
            <numerusform>Review ended: %1 accepted, %2 rejected, %3 nudged of %n proposal</numerusform>
            <numerusform>Review ended: %1 accepted, %2 rejected, %3 nudged of %n proposals</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>mocapcut::SimilarityPanel</name>
    <message numerus="yes">
        <source>Searching %n take(s)…</source>
        <translation>
            <numerusform>Searching %n take…</numerusform>
            <numerusform>Searching %n takes…</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Searched %1 of %n take(s)…</source>
        <translation>
            <numerusform>Searched %1 of %n take…</numerusform>
            <numerusform>Searched %1 of %n takes…</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Search cancelled; %n match(es) so far.</source>
        <translation>
            <numerusform>Search cancelled; %n match so far.</numerusform>
            <numerusform>Search cancelled; %n matches so far.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n match(es).</source>
        <translation>
            <numerusform>%n match.</numerusform>
            <numerusform>%n matches.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Labelled %n clip(s) as &quot;%1&quot;; %2 match(es) did not cover a clip.</source>
        <translation>
            <numerusform>Labelled %n clip as &quot;%1&quot;; %2 match(es) did not cover a clip.</numerusform>
            <numerusform>Labelled %n clips as &quot;%1&quot;; %2 match(es) did not cover a clip.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n suggestion(s); check the ones to accept.</source>
        <translation>
            <numerusform>%n suggestion; check the ones to accept.</numerusform>
            <numerusform>%n suggestions; check the ones to accept.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Accepted %n suggested label(s).</source>
        <translation>
            <numerusform>Accepted %n suggested label.</numerusform>
            <numerusform>Accepted %n suggested labels.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1–%2 (%n cycle(s))</source>
        <translation>
            <numerusform>%1–%2 (%n cycle)</numerusform>
            <numerusform>%1–%2 (%n cycles)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Reading the feature cache: %1 of %n take(s)…</source>
        <translation>
            <numerusform>Reading the feature cache: %1 of %n take…</numerusform>
            <numerusform>Reading the feature cache: %1 of %n takes…</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>mocapcut::TakesPanel</name>
    <message numerus="yes">
        <source>%1 of %Ln take(s) curated (%2 %)</source>
        <comment>the Takes panel&apos;s progress</comment>
        <translation>
            <numerusform>%1 of %Ln take curated (%2 %)</numerusform>
            <numerusform>%1 of %Ln takes curated (%2 %)</numerusform>
        </translation>
    </message>
</context>
</TS>
