// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Helpers for the widget tests of mocapcut_ui (header-only).

#include "document/motiondocument.h"
#include "project/projectio.h"

#include <QApplication>
#include <QMouseEvent>
#include <QTest>
#include <memory>

namespace mocapcut::uitest {

/** The sample take used by the widget tests (CMU 13_29, 4593 frames at 120 fps). */
inline QString sampleTakePath()
{
    return QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/cmu/bvh/13_29.bvh");
}

/** Loads a take with detection candidates into a new document (synchronously). */
inline std::unique_ptr<MotionDocument> loadDocument(const QString &path = sampleTakePath())
{
    TakeData data;
    LoadError error;
    if (!loadNewTake(path, data, error, true))
        qFatal("cannot load %s: %s", qPrintable(path), qPrintable(error.toString()));
    return std::make_unique<MotionDocument>(std::move(data));
}

/** Sends a mouse event with explicit buttons and modifiers (QTest::mouseMove has no modifiers). */
inline void sendMouse(QWidget *w, QEvent::Type type, QPointF pos, Qt::MouseButton button,
                      Qt::MouseButtons buttons, Qt::KeyboardModifiers mods = Qt::NoModifier)
{
    QMouseEvent e(type, pos, w->mapToGlobal(pos), button, buttons, mods);
    QApplication::sendEvent(w, &e);
}

} // namespace mocapcut::uitest
