#include "store/flightrecord.h"

#include <pwd.h>
#include <unistd.h>

#include <QCryptographicHash>
#include <QFile>

#include <algorithm>
#include <chrono>
#include <cstdlib>

#include "util/error.h"

namespace spectramap {

std::string currentUserAtHost() {
    std::string user;
    if (const passwd* pw = getpwuid(getuid())) user = pw->pw_name;
    if (user.empty())
        if (const char* env = std::getenv("USER")) user = env;
    char host[256] = {};
    if (gethostname(host, sizeof host - 1) != 0) host[0] = '\0';
    return (user.empty() ? "unknown" : user) + "@" + (host[0] ? host : "unknown");
}

std::int64_t currentUtcMs() {
    using namespace std::chrono;
    return duration_cast<milliseconds>(system_clock::now().time_since_epoch()).count();
}

FlightRecord recordForMap(const SemanticMap& map, const std::string& flightId, const std::string& name) {
    FlightRecord r;
    r.flightId = flightId;
    r.name = name;
    r.frameCount = static_cast<int>(map.footprints().size());
    if (!map.footprints().empty()) {
        r.startUtcMs = r.endUtcMs = map.footprints().front().timeUtcMs;
        for (const MapFootprint& fp : map.footprints()) {
            r.startUtcMs = std::min(r.startUtcMs, fp.timeUtcMs);
            r.endUtcMs = std::max(r.endUtcMs, fp.timeUtcMs);
        }
    }
    r.spectramapVersion = SPECTRAMAP_VERSION;
    r.processedBy = currentUserAtHost();
    r.processedAtUtcMs = currentUtcMs();
    return r;
}

std::string sha256OfFile(const std::filesystem::path& path) {
    QFile file(QString::fromStdString(path.string()));
    if (!file.open(QIODevice::ReadOnly)) throwFileError(path, "cannot read it to hash it");
    QCryptographicHash hash(QCryptographicHash::Sha256);
    if (!hash.addData(&file)) throwFileError(path, "cannot read it to hash it");
    return hash.result().toHex().toStdString();
}

}  // namespace spectramap
