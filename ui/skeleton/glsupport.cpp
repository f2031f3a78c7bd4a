// SPDX-License-Identifier: GPL-3.0-or-later
#include "glsupport.h"

#include <QCoreApplication>
#include <QGuiApplication>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QSurfaceFormat>

namespace mocapcut {

namespace {

enum class GlState { Usable, NoContext, NotCurrent, TooOld };

struct GlProbe {
    GlState state = GlState::Usable;
    int major = 0;
    int minor = 0;
};

GlProbe probe()
{
    QSurfaceFormat format;
    format.setRenderableType(QSurfaceFormat::OpenGL);
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    QOpenGLContext context;
    context.setFormat(format);
    if (!context.create())
        return {GlState::NoContext};
    QOffscreenSurface surface;
    surface.setFormat(context.format());
    surface.create();
    if (!surface.isValid() || !context.makeCurrent(&surface))
        return {GlState::NotCurrent};
    const QPair<int, int> version = context.format().version();
    context.doneCurrent();
    if (version < qMakePair(3, 3))
        return {GlState::TooOld, version.first, version.second};
    return {};
}

} // namespace

QString openGlUnavailableReason()
{
    // Probed once, on the GUI thread (contexts must be created there); the text is
    // made at each call so it follows a language switch.
    static const GlProbe result = probe();
    const QString platform = QGuiApplication::platformName();
    switch (result.state) {
    case GlState::Usable:
        return QString();
    case GlState::NoContext:
        return QCoreApplication::translate("GlSupport", "no OpenGL 3.3 context could be created on the \u201c%1\u201d display platform")
            .arg(platform);
    case GlState::NotCurrent:
        return QCoreApplication::translate("GlSupport", "the OpenGL context cannot be used on the \u201c%1\u201d display platform")
            .arg(platform);
    case GlState::TooOld:
        return QCoreApplication::translate("GlSupport", "OpenGL %1.%2 is available, the 3D view needs 3.3")
            .arg(result.major)
            .arg(result.minor);
    }
    return QString();
}

} // namespace mocapcut
