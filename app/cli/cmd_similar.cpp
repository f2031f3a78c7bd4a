// SPDX-License-Identifier: GPL-3.0-or-later
// mocapcut-cli similar PROJECT|FILE... --take T --range A:B [--top K] [--json]:
// content-based retrieval of the stretches most similar to a frame range.
#include "clicache.h"
#include "clicommand.h"
#include "clitake.h"

#include "library/cachedlibrary.h"
#include "document/project.h"
#include "project/projectio.h"
#include "retrieval/similaritysearch.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <memory>

namespace mocapcut::cli {
namespace {

class SimilarCommand : public CliCommand {
public:
    QString name() const override { return QStringLiteral("similar"); }
    QString summary() const override
    {
        return QCoreApplication::translate("Cli", "Find the stretches of a project (or of take files) most similar to a frame range, by DTW on the bone angles.");
    }
    QString synopsis() const override { return QStringLiteral("PROJECT|FILE..."); }
    void addOptions(QCommandLineParser &parser) const override
    {
        parser.addPositionalArgument(QStringLiteral("PROJECT"),
                                     QCoreApplication::translate("Cli", "A .mocapcut project, or one or more .bvh/.amc takes to search."));
        parser.addOption(QCommandLineOption(QStringLiteral("take"),
                                            QCoreApplication::translate("Cli", "The take the query range is in: name, file name or 1-based index (default: the first)."),
                                            QStringLiteral("T")));
        parser.addOption(QCommandLineOption(QStringLiteral("range"),
                                            QCoreApplication::translate("Cli", "Query frames A to B (0-based, inclusive)."), QStringLiteral("A:B")));
        parser.addOption(QCommandLineOption(QStringLiteral("top"),
                                            QCoreApplication::translate("Cli", "Number of matches (default 10)."), QStringLiteral("K"),
                                            QStringLiteral("10")));
        parser.addOption(QCommandLineOption(QStringLiteral("json"), QCoreApplication::translate("Cli", "Print JSON instead of a table.")));
        addCacheOptions(parser);
    }

    int run(const QCommandLineParser &parser, const CliContext &context) const override
    {
        if (context.files.isEmpty())
            return usageError(QCoreApplication::translate("Cli", "similar needs a PROJECT or at least one FILE"));
        if (!parser.isSet(QStringLiteral("range")))
            return usageError(QCoreApplication::translate("Cli", "similar needs --range A:B"));
        int first = 0, last = 0;
        if (!parseFrameRange(parser.value(QStringLiteral("range")), first, last, true))
            return usageError(QCoreApplication::translate("Cli", "--range must be A:B with 0 <= A <= B, not '%1'").arg(parser.value(QStringLiteral("range"))));
        bool okTop = false;
        const int top = parser.value(QStringLiteral("top")).toInt(&okTop);
        if (!okTop || top < 1)
            return usageError(QCoreApplication::translate("Cli", "--top must be a positive number, not '%1'").arg(parser.value(QStringLiteral("top"))));

        // The library: a project's takes, or the given take files.
        Library lib;
        if (const int code = loadLibrary(parser, context.files, lib))
            return code;
        int queryTake = 0;
        if (parser.isSet(QStringLiteral("take"))) {
            queryTake = findTake(lib, parser.value(QStringLiteral("take")));
            if (queryTake < 0) { // as loop: the project decides, not the command line (exit 2)
                writeErr(QCoreApplication::translate("Cli", "%1: the project has no take '%2'").arg(context.files.join(QStringLiteral(", ")),
                                                                                                  parser.value(QStringLiteral("take")))
                         + QLatin1Char('\n'));
                return ExitBadInput;
            }
        }
        SimilarityLibrary &library = lib.library;
        QElapsedTimer timer;
        timer.start();
        if (!lib.prepared)
            library.prepare();
        const qint64 prepareMs = timer.restart() + lib.prepareMs;
        SimilaritySearch search(library);
        SearchOptions options;
        options.topK = top;
        QString why;
        const std::vector<SimilarityMatch> matches = search.run({queryTake, first, last}, options, {}, nullptr, &why);
        const qint64 searchMs = timer.elapsed();
        if (!why.isEmpty()) {
            writeErr(QStringLiteral("%1: %2\n").arg(lib.paths.value(queryTake), why));
            return ExitBadInput;
        }
        if (parser.isSet(QStringLiteral("json")))
            printJson(lib, matches, queryTake, first, last, prepareMs, searchMs);
        else
            printTable(lib, matches, searchMs);
        return ExitOk;
    }

private:
    struct Library {
        SimilarityLibrary library;
        QStringList names;
        QStringList paths;
        bool prepared = false;   ///< a project's library comes prepared from the feature cache
        qint64 prepareMs = 0;
    };

    static int loadLibrary(const QCommandLineParser &parser, const QStringList &inputs, Library &lib)
    {
        SimilarityLibrary &library = lib.library;
        QStringList &names = lib.names;
        QStringList &paths = lib.paths;
        const bool isProject = inputs.size() == 1
            && QFileInfo(inputs.first()).suffix().compare(QLatin1String("mocapcut"), Qt::CaseInsensitive) == 0;
        if (isProject) {
            // The project's sequences come from the feature cache: no take is parsed.
            ProjectCacheOptions options;
            if (const int code = cacheOptionsFromParser(parser, options))
                return code;
            CachedProject cache;
            if (!openCachedForCli(inputs.first(), options, cache))
                return ExitBadInput;
            QElapsedTimer timer;
            timer.start();
            library = cachedSimilarityLibrary(cache);
            lib.prepared = true;
            lib.prepareMs = timer.elapsed();
            for (const TakeData &t : cache.loaded.data.takes) {
                names << t.name;
                paths << t.source.absolutePath;
            }
        } else {
            for (const QString &path : inputs) {
                Take take;
                if (!loadTake(path, take))
                    return ExitBadInput;
                auto features = std::make_shared<FeatureSignal>();
                if (!computeTakeFeatures(path, take, *features))
                    return ExitBadInput;
                const QString name = QFileInfo(path).completeBaseName();
                library.addTake(name, features, CutList(features->frameCount));
                names << name;
                paths << QFileInfo(path).absoluteFilePath();
            }
        }
        return ExitOk;
    }

    /** The take a --take value names (1-based index, name or file name), or -1. */
    static int findTake(const Library &lib, const QString &want)
    {
        bool isIndex = false;
        const int index = want.toInt(&isIndex);
        for (int i = 0; i < lib.names.size(); ++i)
            if ((isIndex && index == i + 1) || lib.names[i] == want || QFileInfo(lib.paths[i]).fileName() == want)
                return i;
        return -1;
    }

    static void printJson(const Library &lib, const std::vector<SimilarityMatch> &matches, int queryTake, int first, int last,
                          qint64 prepareMs, qint64 searchMs)
    {
        const SimilarityLibrary &library = lib.library;
        const QStringList &names = lib.names;
        const QStringList &paths = lib.paths;

        QJsonArray list;
        for (const SimilarityMatch &m : matches) {
            const LibraryTake &t = library.take(m.take);
            QJsonObject o{{QStringLiteral("take"), t.name},
                          {QStringLiteral("takeIndex"), m.take + 1},
                          {QStringLiteral("file"), paths.value(m.take)},
                          {QStringLiteral("first"), m.first},
                          {QStringLiteral("last"), m.last},
                          {QStringLiteral("distance"), tidy(m.distance)},
                          {QStringLiteral("wholeClip"), m.wholeClip}};
            if (m.cycles > 0)
                o.insert(QStringLiteral("cycles"), m.cycles);  // a run of the query's period
            if (m.clip >= 0) {
                o.insert(QStringLiteral("clip"), m.clip + 1);
                o.insert(QStringLiteral("clipLabel"), t.cuts.clipAttributes(m.clip).label);
                o.insert(QStringLiteral("clipCoverage"), tidy(m.clipCoverage));
            }
            list.append(o);
        }
        const QJsonObject root{{QStringLiteral("query"), QJsonObject{{QStringLiteral("take"), names.value(queryTake)},
                                                                     {QStringLiteral("first"), first},
                                                                     {QStringLiteral("last"), last}}},
                               {QStringLiteral("takes"), library.takeCount()},
                               {QStringLiteral("prepareMs"), prepareMs},
                               {QStringLiteral("searchMs"), searchMs},
                               {QStringLiteral("matches"), list}};
        writeOut(QJsonDocument(root).toJson(QJsonDocument::Indented));
    }

    static void printTable(const Library &lib, const std::vector<SimilarityMatch> &matches, qint64 searchMs)
    {
        const SimilarityLibrary &library = lib.library;
        QString text = QCoreApplication::translate("Cli", "rank  distance  take  frames  clip") + QLatin1Char('\n');
        int rank = 0;
        for (const SimilarityMatch &m : matches) {
            const LibraryTake &t = library.take(m.take);
            const QString clip = m.clip < 0 ? QStringLiteral("-")
                                            : QCoreApplication::translate("Cli", "%1 %2").arg(m.clip + 1).arg(t.cuts.clipAttributes(m.clip).label);
            text += QStringLiteral("%1  %2  %3  %4-%5  %6\n").arg(++rank, 4).arg(double(m.distance), 8, 'f', 4)
                        .arg(t.name).arg(m.first).arg(m.last).arg(clip.trimmed());
        }
        text += QCoreApplication::translate("Cli", "%n take(s) searched in %1 ms", nullptr, library.takeCount()).arg(searchMs) + QLatin1Char('\n');
        writeOut(text);
    }
};

const CliRegistration<SimilarCommand> registration;

} // namespace
} // namespace mocapcut::cli
