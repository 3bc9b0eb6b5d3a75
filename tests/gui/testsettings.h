#pragma once
// Settings of a GUI test's own, away from the user's and from other test processes.
#include <QCoreApplication>
#include <QSettings>
#include <QStandardPaths>
#include <QString>
#include <QTemporaryDir>

namespace spectramap::test {

// QSettings (recent files, window state) in a folder of this process's own, under a test organisation,
// emptied: a suite never reads or changes the user's, and starts from none. Its own folder because CTest runs
// one suite's executable twice at once (the offscreen run and its screenshot run under Xvfb), and a shared
// settings file was cleared by the one while the other read it back.
inline void useTestSettings(const QString& organisation) {
    static QTemporaryDir folder;  // removed when the process ends
    QStandardPaths::setTestModeEnabled(true);
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, folder.path());
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, folder.path());
    QCoreApplication::setOrganizationName(organisation);
    QSettings().clear();
}

}  // namespace spectramap::test
