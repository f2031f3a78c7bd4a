// SPDX-License-Identifier: GPL-3.0-or-later
// mocapcut-cli features FILE --csv: the per-frame bone-angle features.
#include "clicommand.h"
#include "clitake.h"

#include "analysis/bonemap.h"
#include "analysis/detector.h"
#include "io/takeformat.h"

#include <QCoreApplication>
#include <cmath>

namespace mocapcut::cli {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

class FeaturesCommand : public CliCommand {
public:
    QString name() const override { return QStringLiteral("features"); }
    QString summary() const override
    {
        return QCoreApplication::translate("Cli", "Print per-frame features as CSV: frame, the 8 bone angles, Q and filtered Q (degrees).");
    }
    QString synopsis() const override { return QStringLiteral("FILE"); }
    void addOptions(QCommandLineParser &parser) const override
    {
        parser.addPositionalArgument(QStringLiteral("FILE"), QCoreApplication::translate("Cli", "A take: %1.").arg(takeSuffixList()));
        parser.addOption(QCommandLineOption(QStringLiteral("csv"),
                                            QCoreApplication::translate("Cli", "Comma-separated values with a header line (the default and only format).")));
        addDetectionOptions(parser);
        addBoneMapOption(parser);
        addAnimationOption(parser);
    }
    int run(const QCommandLineParser &parser, const CliContext &context) const override
    {
        if (context.files.size() != 1)
            return usageError(QCoreApplication::translate("Cli", "features needs exactly one FILE"));
        DetectionParams params;
        if (const int code = detectionParamsFromOptions(parser, params))
            return code;
        int animation = 0;
        if (const int code = animationFromOptions(parser, animation))
            return code;
        const QString path = context.files.first();
        Take take;
        if (!loadTake(path, take, animation))
            return ExitBadInput;
        FeatureSignal features;
        std::optional<BoneMapNames> boneMap;
        if (const int code = boneMapFromOptions(parser, boneMap))
            return code;
        if (!computeTakeFeatures(path, take, features, boneMap))
            return ExitBadInput;
        // The filtered signal is the one the chosen detector looks at.
        const DetectionOutput output = Detector::find(params.method)->detect(features, params);

        QByteArray csv;
        csv.reserve(features.frameCount * 120 + 200);
        csv += "frame";
        for (int b = 0; b < kLimbBoneCount; ++b)
            csv += ',' + featureBoneId(static_cast<FeatureBone>(b)).toUtf8();
        csv += ",Q,filteredQ\n";
        auto number = [&csv](double v) { csv += ',' + QByteArray::number(v * kRadToDeg, 'g', 7); };
        for (int f = 0; f < features.frameCount; ++f) {
            csv += QByteArray::number(f);
            for (int b = 0; b < kLimbBoneCount; ++b)
                number(features.angle(f, b));
            const size_t row = static_cast<size_t>(f);
            number(features.q[row]);
            number(row < output.filtered.size() ? output.filtered[row] : std::nan(""));
            csv += '\n';
        }
        writeOut(csv);
        return ExitOk;
    }
};

const CliRegistration<FeaturesCommand> registration;

} // namespace
} // namespace mocapcut::cli
