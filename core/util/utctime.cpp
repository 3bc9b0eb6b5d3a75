#include "util/utctime.h"

#include <QDateTime>
#include <QString>

namespace spectramap {

std::string formatUtcTime(std::int64_t timeUtcMs) {
    return QDateTime::fromMSecsSinceEpoch(timeUtcMs, Qt::UTC).toString(Qt::ISODateWithMs).toStdString();
}

std::optional<std::int64_t> parseUtcTime(const std::string& text) {
    const QDateTime time = QDateTime::fromString(QString::fromStdString(text), Qt::ISODateWithMs);
    // Without a zone the time would silently be the reader's local time: refuse it.
    if (!time.isValid() || time.timeSpec() == Qt::LocalTime) return std::nullopt;
    return time.toMSecsSinceEpoch();
}

}  // namespace spectramap
