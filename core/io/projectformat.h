// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QJsonObject>
#include <QString>

namespace mocapcut {

/**
 * The project file format: JSON with "format": "mocapcut-project" and an
 * integer "formatVersion".
 *
 * Version 1 (MocapCut 0.0.x, one take per file, kept readable forever; sample in
 * tests/data/projects/v1_single_take.mocapcut):
 *   { "format": "mocapcut-project", "formatVersion": 1, "generator": "...",
 *     "take": { "source": "<path relative to the project>", "frames": N,
 *               "cuts": [120, 560, ...],            // frames, all user cuts
 *               "labels": ["walk", "", "kick"] } }  // optional, one per clip
 *
 * Version 2: a library of takes.
 *   { "format": "mocapcut-project", "formatVersion": 2, "generator": "MocapCut 0.1.0",
 *     "labels": [...],                                  // remembered vocabulary
 *     "takes": [ {
 *        "name": "13_29",
 *        "source": { "relative": "...", "absolute": "...", "sha256": "<hex>", "frameCount": N },
 *        "boneMap": null | { "<featureBoneId>": ["fromJoint", "toJoint"], ... },  // user override
 *        "detection": { "method": "swing", "param": 0.5, "cutoffHz": 0.5, "minGapSeconds": 0 },
 *        "cuts": [ { "frame": 120, "state": "confirmed" },
 *                  { "frame": 300, "state": "candidate",
 *                    "evidence": { "kind": "maximum"|"minimum"|"score", "swingLeft": .., "swingRight": ..,
 *                                  "ratio": .., "score": .., "detector": "swing" } } ],
 *        "clips": [ { "label": "walk", "excluded": false }, ... ]   // cuts + 1 entries
 *     } ] }
 *
 * Version 3: as version 2, and every take has
 *        "rejected": [ 240, 1810, ... ]   // frames of candidates the user rejected, sorted
 * (migrated from version 2 as an empty list).
 *
 * Version 4: as version 3, and every take has
 *        "suggestions": [ { "first": 0, "last": 811, "label": "JumpJack", "confidence": 0.94 }, ... ]
 *        // labels the project's curated takes suggest (detection method "library"), by frame
 *        // range, sorted and not overlapping; not labels until the user accepts them
 * (migrated from version 3 as an empty list).
 *
 * Version 5: as version 4, and every clip entry has
 *        "loop": null | { "first": F, "last": L }   // Make Loop: take frames, inclusive
 * (migrated from version 4 as null: no clip loops).
 *
 * Version 6 (current): as version 5, and every take has
 *        "proposal": null | { "method": "library", "frameTime": 0.008333,
 *                             "cuts": [ 493, 1033, ... ],           // proposed cut frames, sorted
 *                             "labels": [ { "first": 0, "last": 492, "label": "JumpJack", "confidence": 0.94 }, ... ] }
 *        // what the last detection run proposed before the user's edits (ProposalRecord)
 * (migrated from version 5 as null: no record, so no proposal statistics for the take).
 * A take may also have (any version from 2 on; absent = never edited, what older files read as)
 *        "edited": "2026-12-24T01:02:03.456Z"   // when the user last edited its cuts or labels, UTC
 * and (any version from 2 on; absent = none dismissed, what older files read as; written only when not empty)
 *        "dismissed": [ { "first": 1200, "last": 1391, "label": "JumpJack" }, ... ]
 *        // label suggestions the user dismissed: the frames of the clip and the label, sorted by
 *        // first, last, label; renewed proposals do not suggest that label for that clip again
 */
namespace ProjectFormat {

inline const char *formatName() { return "mocapcut-project"; }
constexpr int kCurrentVersion = 6;
constexpr int kOldestVersion = 1;
/** File name suffix of project files (without dot). */
inline QString suffix() { return QStringLiteral("mocapcut"); }

/**
 * Brings a parsed document of version `fromVersion` up to kCurrentVersion in
 * ordered steps (1 -> 2 -> ...), each step a pure JSON rewrite. Returns false
 * with a translated reason when a step finds something it cannot convert.
 */
bool migrate(QJsonObject &root, int fromVersion, QString *error);

} // namespace ProjectFormat
} // namespace mocapcut
