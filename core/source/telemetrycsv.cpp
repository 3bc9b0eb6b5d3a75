#include "source/telemetrycsv.h"

#include <QFile>
#include <QStringList>

#include <map>

#include "cube/cubereader.h"
#include "util/error.h"

namespace spectramap {

namespace fs = std::filesystem;

namespace {

QStringList splitRow(const QString& line) {
    QStringList cells = line.split(',');
    for (QString& cell : cells) cell = cell.trimmed();
    return cells;
}

}  // namespace

Flight loadTelemetryCsv(const fs::path& csvPath, std::optional<double> fovDeg) {
    QFile input(QString::fromStdString(csvPath.string()));
    if (!input.exists()) throwFileError(csvPath, "no such file");
    if (!input.open(QIODevice::ReadOnly | QIODevice::Text))
        throwFileError(csvPath, "cannot read: " + input.errorString().toStdString());
    const QStringList lines = QString::fromUtf8(input.readAll()).split('\n');

    Flight flight;
    flight.file = csvPath;
    flight.name = csvPath.parent_path().filename().string();
    std::map<QString, int> column;
    const QStringList required{"cube",       "time_utc",     "latitude_deg", "longitude_deg",
                               "altitude_m", "height_agl_m", "heading_deg"};
    int lineNo = 0;
    for (const QString& raw : lines) {
        ++lineNo;
        const QString line = raw.trimmed();
        if (line.isEmpty() || line.startsWith('#')) continue;
        const QStringList cells = splitRow(line);
        auto fail = [&](const std::string& problem) {
            throwFileError(csvPath, "line " + std::to_string(lineNo) + ": " + problem);
        };
        if (column.empty()) {
            for (int i = 0; i < cells.size(); ++i) column[cells[i].toLower()] = i;
            for (const QString& name : required)
                if (!column.count(name))
                    fail("the header has no column '" + name.toStdString() + "' (needs " +
                         required.join(",").toStdString() + ")");
            continue;
        }
        auto cell = [&](const QString& name) -> QString {
            const auto it = column.find(name);
            if (it == column.end() || it->second >= cells.size()) return {};
            return cells[it->second];
        };
        auto number = [&](const QString& name) {
            bool ok = false;
            const double value = cell(name).toDouble(&ok);
            if (!ok)
                fail("'" + name.toStdString() + "' is not a number: \"" + cell(name).toStdString() + "\"");
            return value;
        };
        FlightFrame frame;
        frame.id = static_cast<int>(flight.frames.size());
        if (!cell("id").isEmpty()) frame.id = static_cast<int>(number("id"));
        frame.cube = cell("cube").toStdString();
        if (frame.cube.empty()) fail("'cube' is empty");
        const auto time = parseUtcTime(cell("time_utc").toStdString());
        if (!time) fail("'time_utc' is not ISO-8601 with a zone: \"" + cell("time_utc").toStdString() + "\"");
        frame.timeUtcMs = *time;
        frame.pose.latitudeDeg = number("latitude_deg");
        frame.pose.longitudeDeg = number("longitude_deg");
        frame.pose.altitudeM = number("altitude_m");
        frame.pose.heightAglM = number("height_agl_m");
        frame.pose.headingDeg = number("heading_deg");
        if (!cell("fov_deg").isEmpty())
            frame.pose.fovDeg = number("fov_deg");
        else if (fovDeg)
            frame.pose.fovDeg = *fovDeg;
        else
            fail("no 'fov_deg' for this frame and no field of view given (--fov-deg)");
        flight.frames.push_back(frame);
    }
    if (column.empty()) throwFileError(csvPath, "empty: no header row");
    if (flight.frames.empty()) throwFileError(csvPath, "no frames after the header row");

    const fs::path firstCube = flight.cubePath(flight.frames.front());
    std::error_code ec;
    if (!fs::exists(firstCube, ec))
        throwFileError(csvPath, "frame " + std::to_string(flight.frames.front().id) + ": cube " +
                                    firstCube.string() + " does not exist");
    const CubeInfo info = readCubeInfo(firstCube);
    flight.camera.widthPx = info.width;
    flight.camera.heightPx = info.height;
    flight.camera.bands = info.bands;
    flight.camera.fovDeg = flight.frames.front().pose.fovDeg;
    validateFlight(flight, csvPath, true);
    return flight;
}

}  // namespace spectramap
