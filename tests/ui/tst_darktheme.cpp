// SPDX-License-Identifier: GPL-3.0-or-later
// Readability of the dark theme: check boxes, cut lines and the selection reach a non-text
// contrast of 3:1 against what they are drawn on (WCAG 2.1 §1.4.11), measured on the colours
// the style and the chart paint; a hovered cut looks different from the selected one; the
// status bar names the selected cut.
#include "chart/chartcolors.h"
#include "clips/cliplistview.h"
#include "clips/cliptablemodel.h"
#include "document/project.h"
#include "signalcharttestutil.h"
#include "theme.h"
#include "uitestutil.h"
#include "window/documentcontroller.h"
#include "window/mainwindow.h"
#include "window/mainwindowactions.h"

#include <QApplication>
#include <QCheckBox>
#include <QLabel>
#include <QPainter>
#include <QSettings>
#include <QStandardPaths>
#include <QStyle>
#include <QStyleOption>
#include <QTest>

using namespace mocapcut;
using namespace mocapcut::uitest;
using chartcolors::contrastRatio;

namespace {

/** The strongest contrast of any pixel of rect in image against background. */
double maxContrast(const QImage &image, const QRect &rect, const QColor &background)
{
    double best = 1.0;
    for (int y = rect.top(); y <= rect.bottom(); ++y)
        for (int x = rect.left(); x <= rect.right(); ++x)
            best = std::max(best, contrastRatio(image.pixelColor(x, y), background));
    return best;
}

/** An unchecked indicator drawn by the application style on a background colour. */
double indicatorContrast(QStyle::PrimitiveElement element, const QColor &background, bool itemView)
{
    QImage image(24, 24, QImage::Format_RGB32);
    image.fill(background);
    QPainter p(&image);
    const QRect box(4, 4, 14, 14);
    if (itemView) {
        QStyleOptionViewItem option;
        option.rect = box;
        option.palette = QApplication::palette();
        option.state = QStyle::State_Enabled | QStyle::State_Off;
        QApplication::style()->drawPrimitive(element, &option, &p, nullptr);
    } else {
        QStyleOptionButton option;
        option.rect = box;
        option.palette = QApplication::palette();
        option.state = QStyle::State_Enabled | QStyle::State_Off;
        QApplication::style()->drawPrimitive(element, &option, &p, nullptr);
    }
    p.end();
    return maxContrast(image, box, background);
}

bool near(const QColor &a, const QColor &b, int tolerance = 24)
{
    return std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) + std::abs(a.blue() - b.blue()) <= tolerance;
}

} // namespace

class TestDarkTheme : public QObject, public SignalChartFixture {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("MocapCutTest"));
        QCoreApplication::setApplicationName(QStringLiteral("tst_darktheme"));
        QSettings().clear();
        applyEditorTheme(*qApp);
    }

    void contrastRatioIsWcag()
    {
        QCOMPARE(contrastRatio(Qt::black, Qt::white), 21.0);
        QCOMPARE(contrastRatio(QColor(0x77, 0x77, 0x77), QColor(0x77, 0x77, 0x77)), 1.0);
        QVERIFY(std::abs(contrastRatio(QColor(0x76, 0x76, 0x76), Qt::white) - 4.54) < 0.01);
    }

    /** An unchecked Exclude box in the clip table, and a check box in a panel. */
    void uncheckedBoxesAreVisible()
    {
        const QPalette pal = QApplication::palette();
        for (const QColor &bg : {pal.color(QPalette::Base), pal.color(QPalette::AlternateBase), pal.color(QPalette::Window)}) {
            const double item = indicatorContrast(QStyle::PE_IndicatorItemViewItemCheck, bg, true);
            const double box = indicatorContrast(QStyle::PE_IndicatorCheckBox, bg, false);
            QVERIFY2(item >= 3.0, qPrintable(QStringLiteral("item view check box on %1: %2:1").arg(bg.name()).arg(item)));
            QVERIFY2(box >= 3.0, qPrintable(QStringLiteral("check box on %1: %2:1").arg(bg.name()).arg(box)));
        }
        // A real widget, grabbed as the user sees it.
        QCheckBox check(QStringLiteral("Exclude"));
        check.resize(check.sizeHint());
        QStyleOptionButton option;
        option.initFrom(&check);
        const QRect indicator = check.style()->subElementRect(QStyle::SE_CheckBoxIndicator, &option, &check);
        const QImage image = check.grab().toImage();
        const double c = maxContrast(image, indicator.intersected(image.rect()), pal.color(QPalette::Window));
        QVERIFY2(c >= 3.0, qPrintable(QStringLiteral("QCheckBox: %1:1").arg(c)));
    }

    /**
     * On a selected row the Exclude box is drawn in the selection's colours: unticked, it is an
     * empty outline on the highlight (Fusion's dark fill there read as ticked); ticked, it shows
     * the tick.
     */
    void selectedRowsShowWhetherExcluded()
    {
        std::unique_ptr<MotionDocument> doc = loadDocument();
        QVERIFY(doc->clipCount() >= 3);
        QVERIFY(doc->setClipExcluded(1, true).ok());
        ClipListView view;
        view.resize(700, 300);
        view.setDocument(doc.get());
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        const QColor highlight = view.palette().color(QPalette::Highlight);
        struct Box {
            QRect outline;  // the box's border: what stands out 3:1 against the row's highlight
            int marks = 0;  // pixels inside it that stand out 2:1 (the tick, or a fill)
        };
        auto boxOf = [&](int row) {
            view.selectRow(row);
            const QImage image = view.viewport()->grab().toImage();
            const QRect cell = view.visualRect(view.clipModel()->index(row, ClipTableModel::ExcludeColumn));
            Box box;
            for (int y = cell.top(); y <= cell.bottom(); ++y)
                for (int x = cell.left(); x <= cell.right(); ++x)
                    if (contrastRatio(image.pixelColor(x, y), highlight) >= 3.0)
                        box.outline |= QRect(x, y, 1, 1);
            const QRect inner = box.outline.adjusted(2, 2, -2, -2);
            for (int y = inner.top(); y <= inner.bottom(); ++y)
                for (int x = inner.left(); x <= inner.right(); ++x)
                    box.marks += contrastRatio(image.pixelColor(x, y), highlight) >= 2.0 ? 1 : 0;
            return box;
        };
        const Box unticked = boxOf(0);
        QVERIFY2(unticked.outline.width() >= 8 && unticked.outline.height() >= 8,
                 "the unticked box on the selected row has no outline that stands out from the highlight");
        QVERIFY2(unticked.marks == 0, qPrintable(QStringLiteral("%1 marked pixels in an unticked box").arg(unticked.marks)));
        const Box ticked = boxOf(1);
        QVERIFY(ticked.outline.width() >= 8 && ticked.outline.height() >= 8);
        QVERIFY2(ticked.marks >= 6, qPrintable(QStringLiteral("the tick: %1 pixels").arg(ticked.marks)));
    }

    /** Cut lines and the selection against every band colour a clip can have. */
    void cutLinesAndSelectionStandOut()
    {
        using namespace chartcolors;
        QStringList labels{QString()};
        for (int i = 0; i < 200; ++i)
            labels << QStringLiteral("label %1").arg(i);  // every hue of the palette
        const std::pair<const char *, QColor> marks[] = {
            {"candidate", kCandidate}, {"confirmed", kConfirmed}, {"selection", kSelection}, {"range", kRange}};
        for (const QString &label : labels)
            for (int index : {0, 1})
                for (bool excluded : {false, true})
                    for (bool selected : {false, true}) {
                        const QColor band = bandColor(label, index, excluded, selected);
                        for (const auto &[name, colour] : marks) {
                            const double c = contrastRatio(colour, band);
                            QVERIFY2(c >= 3.0, qPrintable(QStringLiteral("%1 on the band of '%2' (%3): %4:1")
                                                              .arg(QLatin1String(name), label, band.name()).arg(c)));
                        }
                    }
        QVERIFY(contrastRatio(kSelection, kPlot) >= 3.0);
    }

    void hoveredCutDiffersFromSelected()
    {
        QVERIFY(setUp());
        const int a = mDoc->cut(1).frame;
        const int b = mDoc->cut(mDoc->cutCount() - 2).frame;
        mChart->setPlayheadFrame(0);
        mChart->jumpToNextCut();
        mChart->jumpToNextCut();
        QCOMPARE(mChart->selectedCutFrame(), a);
        mChart->fitAll();
        QCoreApplication::processEvents();
        sendMouse(vp(), QEvent::MouseMove, posOf(b), Qt::NoButton, Qt::NoButton);
        QCOMPARE(mChart->hoveredCutFrame(), b);
        mChart->viewport()->repaint();
        const QImage image = mChart->viewport()->grab().toImage();
        const double top = mChart->plotRect().top() + SignalChart::kLabelStripHeight;
        auto handlePixel = [&](int frame) {
            const QPoint p = mChart->mapFromScene(QPointF(mChart->xOfFrame(frame), top));
            return image.pixelColor(p.x() - 2, p.y() + 2);  // inside the handle, beside the line
        };
        QVERIFY2(near(handlePixel(a), chartcolors::kSelection), qPrintable(handlePixel(a).name()));
        QVERIFY2(!near(handlePixel(b), chartcolors::kSelection) && !near(handlePixel(b), handlePixel(a), 60),
                 qPrintable(handlePixel(b).name()));
        tearDown();
    }

    void statusBarNamesSelectedCut()
    {
        MainWindow w;
        w.documents()->setInteractive(false);
        QVERIFY(w.openPaths({sampleTakePath()}));
        auto *label = w.findChild<QLabel *>(QStringLiteral("statusCut"));
        QVERIFY(label);
        QVERIFY(label->text().isEmpty());
        MotionDocument *doc = w.documents()->currentDocument();
        w.chart()->setPlayheadFrame(0);
        w.actions()->nextCut->trigger();
        const int frame = doc->cut(0).frame;
        QCOMPARE(w.chart()->selectedCutFrame(), frame);
        QVERIFY2(label->text().contains(QStringLiteral("frame %1").arg(frame)) && label->text().contains(QStringLiteral("cut 1 of")),
                 qPrintable(label->text()));
        w.actions()->confirmCut->trigger();
        QVERIFY2(label->text().contains(QStringLiteral("confirmed")), qPrintable(label->text()));
        w.actions()->deleteCut->trigger();
        QVERIFY2(!label->text().contains(QStringLiteral("frame %1").arg(frame)), qPrintable(label->text()));
    }
};

QTEST_MAIN(TestDarkTheme)
#include "tst_darktheme.moc"
