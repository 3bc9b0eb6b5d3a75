#pragma once
// UTC times as milliseconds since 1970-01-01T00:00:00Z, and their ISO-8601 text (flights, telemetry and map
// attributes all write them the same way).
#include <cstdint>
#include <optional>
#include <string>

namespace spectramap {

// ISO-8601 UTC with milliseconds ("2024-04-18T16:30:00.000Z"), and back (nullopt when malformed or without
// a time zone).
std::string formatUtcTime(std::int64_t timeUtcMs);
std::optional<std::int64_t> parseUtcTime(const std::string& text);

}  // namespace spectramap
