// SPDX-License-Identifier: GPL-3.0-or-later
// The detection panel builds its method menu and the parameter's label and tooltip from the
// detector registry: every registered detector, in order, each with its own parameter wording.
#include "analysis/changepointdetector.h"
#include "analysis/detector.h"
#include "analysis/swingdetector.h"
#include "panels/detectionpanel.h"

#include <QComboBox>
#include <QLabel>
#include <QSlider>
#include <QTest>

using namespace mocapcut;

class TestDetectionMethods : public QObject {
    Q_OBJECT
private:
    static QLabel *paramLabel(DetectionPanel &panel)
    {
        auto *slider = panel.findChild<QSlider *>(QStringLiteral("detectionParam"));
        for (QLabel *label : panel.findChildren<QLabel *>())
            if (label->buddy() == slider)
                return label;
        return nullptr;
    }

private slots:
    void menuListsTheRegistry()
    {
        DetectionPanel panel;
        auto *methods = panel.findChild<QComboBox *>(QStringLiteral("detectionMethod"));
        QVERIFY(methods);
        // Without a project to learn from, the library method is not offered.
        QCOMPARE(methods->count(), int(Detector::all().size()));
        for (int i = 0; i < methods->count(); ++i) {
            const Detector *d = Detector::all()[size_t(i)];
            QCOMPARE(methods->itemData(i).toString(), d->id());
            QCOMPARE(methods->itemText(i), d->displayName());
        }
    }

    void parameterIsWordedByItsDetector()
    {
        DetectionPanel panel;
        QLabel *label = paramLabel(panel);
        QVERIFY(label);
        auto *slider = panel.findChild<QSlider *>(QStringLiteral("detectionParam"));
        DetectionParams params;
        params.method = QString::fromLatin1(SwingDetector::kId);
        panel.setIdleParams(params);
        QCOMPARE(label->text(), QStringLiteral("&Jump"));
        QCOMPARE(slider->toolTip(), SwingDetector().paramToolTip());
        params.method = QString::fromLatin1(ChangePointDetector::kId);
        panel.setIdleParams(params);
        QCOMPARE(label->text(), QStringLiteral("&Sensitivity"));
        QCOMPARE(slider->toolTip(), ChangePointDetector().paramToolTip());
    }
};

QTEST_MAIN(TestDetectionMethods)
#include "tst_detectionmethods.moc"
