// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/motion.h"
#include "model/skeleton.h"

#include <QTest>

using namespace mocapcut;

class TestSkeleton : public QObject {
    Q_OBJECT
private slots:
    void channelColumnsFollowFileOrder()
    {
        std::vector<Joint> joints(3);
        joints[0].name = QStringLiteral("Hips");
        joints[0].channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition,
                              Channel::Zrotation, Channel::Yrotation, Channel::Xrotation};
        joints[1].name = QStringLiteral("Spine");
        joints[1].parent = 0;
        joints[1].channels = {Channel::Xrotation, Channel::Zrotation};
        joints[2].name = QStringLiteral("Spine_End");
        joints[2].parent = 1;
        joints[2].isEndSite = true;
        Skeleton s(joints);
        QCOMPARE(s.channelCount(), 8);
        QCOMPARE(s.joint(1).firstChannel, 6);
        QCOMPARE(s.joint(2).firstChannel, 8);
        QCOMPARE(s.indexOf(QStringLiteral("Spine")), 1);
        QCOMPARE(s.indexOf(QStringLiteral("spine")), -1);
        QCOMPARE(s.children(0), std::vector<int>{1});
        QCOMPARE(s.animatedJointCount(), 2);
    }

    void motionSliceKeepsRows()
    {
        Motion m(4, 2, 1.0 / 120);
        for (int f = 0; f < 4; ++f)
            for (int c = 0; c < 2; ++c)
                m.row(f)[c] = float(f * 10 + c);
        Motion s = m.slice(1, 2);
        QCOMPARE(s.frameCount(), 2);
        QCOMPARE(s.value(0, 1), 11.0f);
        QCOMPARE(s.value(1, 0), 20.0f);
        QCOMPARE(s.frameTime(), 1.0 / 120);
    }
};

QTEST_GUILESS_MAIN(TestSkeleton)
#include "tst_skeleton.moc"
