// SPDX-License-Identifier: GPL-3.0-or-later
// Precompiled once for all the core and CLI tests and once for all the widget tests
// (cmake/Precompiled.cmake): Qt Test and what most tests include, on top of core.h or ui.h.
// QTEST_MAIN makes a QApplication where QT_WIDGETS_LIB is defined and a QGuiApplication
// elsewhere, so the two kinds of test cannot share one.
#pragma once

#ifdef QT_WIDGETS_LIB
#include "ui.h"
#else
#include "core.h"
#endif

#include <QElapsedTimer>
#include <QProcess>
#include <QRandomGenerator>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
