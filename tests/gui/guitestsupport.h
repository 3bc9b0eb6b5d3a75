#pragma once
// What the workstation's QTest suites share: settings of their own (testsettings.h), running the real CLI (to
// write demo flights) and finding a point inside a shown map feature to click.
#include <QCoreApplication>
#include <QPointF>
#include <QProcess>
#include <QStringList>

#include <algorithm>
#include <cstdint>

#include "mainwindow.h"
#include "mapscene.h"
#include "testsettings.h"

namespace spectramap::test {

// Pixels of the shown frame's classification holding label (the window must have one).
inline std::size_t labelCount(const spectramap::gui::MainWindow& window, int label) {
    const auto& labels = window.classification()->result.labels;
    return static_cast<std::size_t>(
        std::count(labels.begin(), labels.end(), static_cast<std::uint16_t>(label)));
}

// spectramap-cli with these arguments; true when it ran and exited 0.
inline bool runCli(const QStringList& arguments) {
    QProcess cli;
    cli.start(SPECTRAMAP_CLI, arguments);
    return cli.waitForFinished(180000) && cli.exitStatus() == QProcess::NormalExit && cli.exitCode() == 0;
}

// A point inside a shown feature (a grid search over its bounds; its centre when none is found).
inline QPointF pointInside(const spectramap::gui::MapSceneFeature& feature) {
    const QRectF box = feature.path.boundingRect();
    for (int i = 1; i < 40; ++i)
        for (int j = 1; j < 40; ++j) {
            const QPointF p(box.left() + box.width() * i / 40, box.top() + box.height() * j / 40);
            if (feature.path.contains(p)) return p;
        }
    return box.center();
}

}  // namespace spectramap::test
