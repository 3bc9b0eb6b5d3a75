#include "store/storeconnection.h"

#include <regex>

#include "util/error.h"

namespace spectramap {

StoreKind storeKindOf(const std::string& store) {
    return store.rfind("PG:", 0) == 0 || store.rfind("pg:", 0) == 0 ? StoreKind::PostGis
                                                                    : StoreKind::GeoPackage;
}

std::string redactPassword(const std::string& text) {
    // key = value, the value quoted (with \' escapes) or up to the next space; libpq allows spaces around
    // '='. Preceded by the start, a space or "PG:", so a URI's "&password=" is left to the rule below.
    static const std::regex keyValue(R"(((?:^|[\s:])password\s*=\s*)('(?:[^'\\]|\\.)*'|\S+))",
                                     std::regex::icase);
    // URI userinfo: scheme://user:password@host
    static const std::regex uri(R"((postgres(?:ql)?://[^:/@\s]*:)[^@\s]*@)", std::regex::icase);
    // URI parameter: ?password=... or &password=...
    static const std::regex uriParameter(R"(([?&]password=)[^&\s]*)", std::regex::icase);
    std::string out = std::regex_replace(text, uri, "$1***@");
    out = std::regex_replace(out, uriParameter, "$1***");
    return std::regex_replace(out, keyValue, "$1***");
}

void checkFlightId(const std::string& flightId) {
    static const std::regex allowed("[A-Za-z0-9._-]{1,64}");
    if (!std::regex_match(flightId, allowed))
        throw Error("flight id \"" + flightId +
                    "\": use 1 to 64 letters, digits, '.', '_' or '-' (give one with --flight-id)");
}

}  // namespace spectramap
