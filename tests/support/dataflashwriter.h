#pragma once
// A small ArduPilot DataFlash (.bin) writer for the tests and the fuzz seeds: FMT messages describing each
// type, then messages encoded by their format characters, as ArduPilot's logger writes them.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "flightlog/dataflashreader.h"

namespace spectramap::test {

class DataFlashWriter {
  public:
    using Value = std::variant<double, std::string>;

    DataFlashWriter() {
        formats_[128] = "BBnNZ";  // FMT describes itself first, as ArduPilot's logs start
        defineFormat(128, "FMT", "BBnNZ", "Type,Length,Name,Format,Columns");
    }

    // Writes an FMT for id; Length from the format characters.
    void defineFormat(int id, const std::string& name, const std::string& format,
                      const std::string& columns) {
        formats_[id] = format;
        int length = 3;
        for (const char c : format) length += bytesOf(c);
        head(128);
        bytes_ += static_cast<char>(id);
        bytes_ += static_cast<char>(length);
        text(name, 4);
        text(format, 16);
        text(columns, 64);
    }
    // Values in the column order; numbers in the column's unit (the writer scales c/C/e/E/L).
    void write(int id, const std::vector<Value>& values) {
        const std::string& format = formats_.at(id);
        if (values.size() != format.size()) throw std::logic_error("DataFlashWriter: value count");
        head(id);
        for (std::size_t i = 0; i < format.size(); ++i) encode(format[i], values[i]);
    }
    const std::string& bytes() const { return bytes_; }
    std::string& bytes() { return bytes_; }

    static int bytesOf(char c) {
        const int bytes = dataFlashFieldBytes(c);
        if (bytes == 0) throw std::logic_error("DataFlashWriter: format character");
        return bytes;
    }

  private:
    void head(int id) {
        bytes_ += '\xA3';
        bytes_ += '\x95';
        bytes_ += static_cast<char>(id);
    }
    void text(const std::string& value, std::size_t size) {
        std::string field = value.substr(0, size);
        field.resize(size, '\0');
        bytes_ += field;
    }
    template <typename T>
    void put(T value) {
        char raw[sizeof value];
        std::memcpy(raw, &value, sizeof value);
        bytes_.append(raw, sizeof value);
    }
    void encode(char c, const Value& value) {
        if (c == 'n' || c == 'N' || c == 'Z')
            return text(std::get<std::string>(value), std::size_t(bytesOf(c)));
        const double v = std::get<double>(value);
        switch (c) {
            case 'b':
                return put(static_cast<std::int8_t>(v));
            case 'B':
            case 'M':
                return put(static_cast<std::uint8_t>(v));
            case 'h':
                return put(static_cast<std::int16_t>(v));
            case 'H':
                return put(static_cast<std::uint16_t>(v));
            case 'i':
                return put(static_cast<std::int32_t>(v));
            case 'I':
                return put(static_cast<std::uint32_t>(v));
            case 'f':
                return put(static_cast<float>(v));
            case 'd':
                return put(v);
            case 'c':
                return put(static_cast<std::int16_t>(std::lround(v * 100)));
            case 'C':
                return put(static_cast<std::uint16_t>(std::lround(v * 100)));
            case 'e':
                return put(static_cast<std::int32_t>(std::lround(v * 100)));
            case 'E':
                return put(static_cast<std::uint32_t>(std::lround(v * 100)));
            case 'L':
                return put(static_cast<std::int32_t>(std::llround(v * 1e7)));
            case 'q':
                return put(static_cast<std::int64_t>(v));
            case 'Q':
                return put(static_cast<std::uint64_t>(v));
            case 'a':
                bytes_.append(64, '\0');
                return;
        }
    }

    std::map<int, std::string> formats_;
    std::string bytes_;
};

// The message types of a current ArduPilot log that the reader reads (column sets of ArduCopter 4.x).
inline void defineArduPilotFormats(DataFlashWriter& w) {
    w.defineFormat(130, "GPS", "QBBIHBcLLeffffB",
                   "TimeUS,I,Status,GMS,GWk,NSats,HDop,Lat,Lng,Alt,Spd,GCrs,VZ,Yaw,U");
    w.defineFormat(131, "ATT", "QccccCCCCB",
                   "TimeUS,DesRoll,Roll,DesPitch,Pitch,DesYaw,Yaw,ErrRP,ErrYaw,AEKF");
    w.defineFormat(132, "POS", "QLLfff", "TimeUS,Lat,Lng,Alt,RelHomeAlt,RelOriginAlt");
    w.defineFormat(133, "BARO", "QBfffcIffB", "TimeUS,I,Alt,Press,Temp,CRt,SMS,Offset,GndTemp,Health");
}

}  // namespace spectramap::test
