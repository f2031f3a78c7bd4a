// SPDX-License-Identifier: GPL-3.0-or-later
// Precompiled for mocapcut_core and everything that builds on it (cmake/Precompiled.cmake):
// the standard library, Qt Core and Eigen headers that most core files include. Only
// third-party headers: a change to a header of ours never rebuilds the precompiled one.
// Sources still include what they use; the build without precompiled headers
// (-DMOCAPCUT_PCH=OFF) checks that they do.
#pragma once

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <numeric>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include <QByteArray>
#include <QCoreApplication>
#include <QDataStream>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QHash>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QList>
#include <QLocale>
#include <QMutex>
#include <QObject>
#include <QSaveFile>
#include <QSet>
#include <QString>
#include <QStringList>
#include <QUndoCommand>
#include <QUndoStack>
#include <QtConcurrent/QtConcurrentMap>

#include <Eigen/Core>
#include <Eigen/Geometry>
