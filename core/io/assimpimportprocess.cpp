// SPDX-License-Identifier: GPL-3.0-or-later
#include "assimpimportprocess.h"

#include "takecodec.h"

#include <QCoreApplication>
#include <QDataStream>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QIODevice>
#include <QLocale>
#include <QMutex>
#include <QProcess>
#include <algorithm>
#include <cstdio>

namespace mocapcut {

namespace {

QMutex helperMutex;
QString helperPathValue;

constexpr char kTake = 'T';
constexpr char kError = 'E';
constexpr char kAnimations = 'A';

/** Writes all of bytes to the helper's standard output (binary, unbuffered). */
void writeStdout(const QByteArray &bytes)
{
    QFile out;
    if (out.open(stdout, QIODevice::WriteOnly | QIODevice::Unbuffered)) {
        out.write(bytes);
        out.close();
    }
}

} // namespace

void AssimpImportProcess::setHelperPath(const QString &path)
{
    QMutexLocker lock(&helperMutex);
    helperPathValue = path;
}

QString AssimpImportProcess::helperPath()
{
    QMutexLocker lock(&helperMutex);
    return helperPathValue;
}

void AssimpImportProcess::useHelperBesideApplication()
{
    const QString helper = QDir(QCoreApplication::applicationDirPath()).filePath(QStringLiteral("mocapcut-import"));
    if (QFileInfo(helper).isExecutable())
        setHelperPath(helper);
}

namespace {

/**
 * Runs helper with arguments on path under the time limit, forwarding its progress. True when it
 * ran to the end (output holds its standard output); false with error filled when it crashed, hung,
 * was cancelled or could not be started (started is then false).
 */
bool runHelperProcess(const QString &helper, const QString &path, const QStringList &arguments,
                      const ProgressCallback &progress, int timeoutMs, LoadError &error, QByteArray &output,
                      int &exitCode, bool &started)
{
    const QString fileName = QFileInfo(path).fileName();
    if (timeoutMs <= 0)
        timeoutMs = int(std::min<qint64>(60'000 + QFileInfo(path).size() / (512 * 1024) * 1000, 3'600'000));
    QProcess process;
    process.setProgram(helper);
    // The helper speaks the language this process speaks (TranslationManager sets QLocale's default).
    process.setArguments(QStringList{path} + arguments + QStringList{QStringLiteral("--lang"), QLocale().name()});
    process.start(QIODevice::ReadOnly);
    started = process.waitForStarted(10'000);
    if (!started)
        return false;

    QElapsedTimer clock;
    clock.start();
    QByteArray stderrText;
    qint64 done = 0;
    while (!process.waitForFinished(100)) {
        if (process.state() == QProcess::NotRunning)
            break;
        // Progress lines "progress N" (per mille) on standard error; the callback is asked
        // on every poll so that Cancel works while Assimp is silent.
        stderrText += process.readAllStandardError();
        const qsizetype end = stderrText.lastIndexOf('\n');
        if (end >= 0) {
            const QByteArray last = stderrText.left(end).split('\n').last();
            stderrText = stderrText.mid(end + 1);
            if (last.startsWith("progress "))
                done = std::clamp<qint64>(last.mid(9).toLongLong(), 0, 1000);
        }
        if (progress && !progress(done, 1000)) {
            process.kill();
            process.waitForFinished(5'000);
            error.cancelled = true;
            return false;
        }
        if (clock.elapsed() > timeoutMs) {
            process.kill();
            process.waitForFinished(5'000);
            error.message = QCoreApplication::translate("AssimpReader", "Assimp did not finish reading %1 within %2 s; "
                                                                        "the import was stopped (it runs in a helper process)")
                                .arg(fileName).arg(timeoutMs / 1000);
            return false;
        }
    }
    if (process.exitStatus() == QProcess::CrashExit) {
        error.message = QCoreApplication::translate("AssimpReader", "Assimp crashed while reading %1; only this import was lost "
                                                                    "(FBX, glTF and Collada files are read in a helper process)")
                            .arg(fileName);
        return false;
    }
    output = process.readAllStandardOutput();
    exitCode = process.exitCode();
    return true;
}

/** The error record ('E', line, column, message) the helper writes; false when output is not one. */
bool decodeError(const QByteArray &output, LoadError &error)
{
    if (!output.startsWith(kError))
        return false;
    QDataStream in(output.mid(1));
    qint32 line = 0, column = 0;
    QString message;
    in >> line >> column >> message;
    if (in.status() != QDataStream::Ok || message.isEmpty())
        return false;
    error.line = line;
    error.column = column;
    error.message = message;
    return true;
}

QString noResultMessage(const QString &helper, const QString &path, int exitCode)
{
    return QCoreApplication::translate("AssimpReader", "the import helper %1 gave no take for %2 (exit code %3)")
        .arg(QDir::toNativeSeparators(helper), QFileInfo(path).fileName()).arg(exitCode);
}

void writeError(const LoadError &error)
{
    QByteArray bytes(1, kError);
    {
        QDataStream out(&bytes, QIODevice::WriteOnly | QIODevice::Append);
        out << qint32(error.line) << qint32(error.column) << error.message;
    }
    writeStdout(bytes);
}

} // namespace

bool AssimpImportProcess::readFile(const QString &helper, const QString &path, Take &out, LoadError &error,
                                   const AssimpReadOptions &options, const ProgressCallback &progress,
                                   const ReadLimits &limits, int timeoutMs)
{
    error = LoadError();
    error.file = path;
    QByteArray result;
    int exitCode = 0;
    bool started = false;
    if (!runHelperProcess(helper, path, {QStringLiteral("--animation"), QString::number(options.animationIndex)}, progress,
                          timeoutMs, error, result, exitCode, started))
        return started ? false : AssimpReader::readFile(path, out, error, options, progress, limits);
    if (result.startsWith(kTake) && exitCode == 0) {
        Take take;
        if (TakeCodec::decode(result.mid(1), take, limits)) {
            out = std::move(take);
            return true;
        }
    } else if (decodeError(result, error)) {
        return false;
    }
    error.message = noResultMessage(helper, path, exitCode);
    return false;
}

bool AssimpImportProcess::animationNames(const QString &helper, const QString &path, QStringList &names, LoadError &error,
                                         const ReadLimits &limits)
{
    error = LoadError();
    error.file = path;
    names.clear();
    QByteArray result;
    int exitCode = 0;
    bool started = false;
    if (!runHelperProcess(helper, path, {QStringLiteral("--list-animations")}, {}, 0, error, result, exitCode, started))
        return started ? false : AssimpReader::animationNames(path, names, error, limits);
    if (result.startsWith(kAnimations) && exitCode == 0) {
        QDataStream in(result.mid(1));
        in >> names;
        if (in.status() == QDataStream::Ok)
            return true;
        names.clear();
    } else if (decodeError(result, error)) {
        return false;
    }
    error.message = noResultMessage(helper, path, exitCode);
    return false;
}

int AssimpImportProcess::runHelper(const QStringList &arguments)
{
    QString path;
    AssimpReadOptions options;
    bool listAnimations = false;
    for (int i = 0; i < arguments.size(); ++i) {
        if (arguments[i] == QLatin1String("--animation") && i + 1 < arguments.size())
            options.animationIndex = arguments[++i].toInt();
        else if (arguments[i] == QLatin1String("--list-animations"))
            listAnimations = true;
        else if (arguments[i] == QLatin1String("--lang") && i + 1 < arguments.size())
            ++i; // applied by the helper's main before anything is translated
        else
            path = arguments[i];
    }
    if (path.isEmpty())
        return 1;
    if (listAnimations) {
        QStringList names;
        LoadError error;
        if (!AssimpReader::animationNames(path, names, error)) {
            writeError(error);
            return 2;
        }
        QByteArray bytes(1, kAnimations);
        {
            QDataStream out(&bytes, QIODevice::WriteOnly | QIODevice::Append);
            out << names;
        }
        writeStdout(bytes);
        return 0;
    }
    qint64 reported = -1;
    const ProgressCallback progress = [&reported](qint64 done, qint64 total) {
        const qint64 perMille = total > 0 ? done * 1000 / total : 0;
        if (perMille / 10 != reported / 10) { // every 1 %
            reported = perMille;
            std::fprintf(stderr, "progress %lld\n", static_cast<long long>(perMille));
            std::fflush(stderr);
        }
        return true;
    };
    Take take;
    LoadError error;
    if (AssimpReader::readFile(path, take, error, options, progress)) {
        writeStdout(QByteArray(1, kTake) + TakeCodec::encode(take));
        return 0;
    }
    writeError(error);
    return 2;
}

} // namespace mocapcut
