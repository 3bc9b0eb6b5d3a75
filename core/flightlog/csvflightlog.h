#pragma once
// CSV flight records: a header row, then one row per sample; which column holds what comes from a mapping
// (role -> column name) or, for the DJI flight record CSV (as Airdata and other log tools export it), from
// its header. Columns named in feet ("...(feet)", "..._ft") are converted to metres.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "flightlog/flightlog.h"
#include "flightlog/flightlogreader.h"

namespace spectramap {

// The DJI preset: time=datetime(utc), lat=latitude, lon=longitude, alt=altitude_above_seaLevel(feet),
// height=height_above_takeoff(feet), yaw=compass_heading(degrees), gimbal_yaw=gimbal_heading(degrees),
// gimbal_pitch=gimbal_pitch(degrees) (gimbal_roll=gimbal_roll(degrees) where present).
LogColumns djiFlightRecordColumns();

// A time as UTC microseconds: ISO 8601 with or without a zone ("2024-04-18T16:30:00.25Z", "+02:00"),
// "YYYY-MM-DD HH:MM:SS(.fff)" (UTC: flight records write UTC without a zone) or Unix seconds
// ("1713457800.25").
std::optional<std::int64_t> parseLogTimeUtcUs(const std::string& text);

// Error("<path>: line N, column 'name': ...") on a bad cell; no mapping and no DJI header is an Error too.
FlightLog readCsvFlightLog(std::string_view bytes, const std::filesystem::path& path,
                           const LogColumns& columns);

}  // namespace spectramap
