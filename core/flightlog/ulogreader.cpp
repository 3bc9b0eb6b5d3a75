#include "flightlog/ulogreader.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <optional>

#include "flightlog/angles.h"
#include "flightlog/logangles.h"
#include "flightlog/logtidy.h"
#include "util/checkedcast.h"
#include "util/error.h"
#include "util/inputfile.h"

namespace spectramap {

static_assert(std::endian::native == std::endian::little, "ULog is little-endian; so is every target");

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kMagic("ULog\x01\x12\x35", 7);
constexpr std::size_t kHeaderBytes = 16;
constexpr std::size_t kMessageHeaderBytes = 3;
constexpr int kMaxNesting = 16;              // deeper than any PX4 message: a loop of formats, not a message
constexpr std::size_t kMaxRowBytes = 65535;  // a message's size is a uint16
constexpr std::uint8_t kIncompatDataAppended = 0x01;

template <typename T>
T load(const std::uint8_t* at) {
    T value;
    std::memcpy(&value, at, sizeof value);
    return value;
}

std::optional<std::pair<ULogType, std::size_t>> basicType(std::string_view name) {
    static const std::map<std::string_view, std::pair<ULogType, std::size_t>> types{
        {"int8_t", {ULogType::Int8, 1}},   {"uint8_t", {ULogType::UInt8, 1}},
        {"int16_t", {ULogType::Int16, 2}}, {"uint16_t", {ULogType::UInt16, 2}},
        {"int32_t", {ULogType::Int32, 4}}, {"uint32_t", {ULogType::UInt32, 4}},
        {"int64_t", {ULogType::Int64, 8}}, {"uint64_t", {ULogType::UInt64, 8}},
        {"float", {ULogType::Float, 4}},   {"double", {ULogType::Double, 8}},
        {"bool", {ULogType::Bool, 1}},     {"char", {ULogType::Char, 1}}};
    const auto it = types.find(name);
    if (it == types.end()) return std::nullopt;
    return it->second;
}

// A field of an 'F' message as written: "float[4] q".
struct FormatField {
    std::string typeName;
    std::size_t count = 0;  // 0: a scalar, else an array of count
    std::string name;
};

struct Format {
    std::vector<FormatField> fields;
};

struct Subscription {
    std::string name;
    int multiId = 0;
    std::size_t topicIndex = 0;  // into ULogData::topics, when kept
    bool kept = false;
    std::size_t minimumBytes = 0;  // the row size less a trailing padding field the logger may leave out
};

class ULogParser {
  public:
    ULogParser(std::string_view bytes, const fs::path& path, const std::set<std::string>* wanted)
        : data_(reinterpret_cast<const std::uint8_t*>(bytes.data())),
          size_(bytes.size()),
          path_(path),
          wanted_(wanted) {}

    ULogData parse() {
        if (size_ < kMagic.size() || std::memcmp(data_, kMagic.data(), kMagic.size()) != 0)
            fail("is not a PX4 ULog (no \"ULog\" magic at the start)");
        if (size_ < kHeaderBytes) truncated(size_, "the 16-byte header");
        result_.version = data_[7];
        result_.startTimestampUs = load<std::uint64_t>(data_ + 8);
        std::size_t at = kHeaderBytes;
        while (at < size_) {
            // Data appended after a crash starts at a known offset; a message cut by it is dropped.
            std::size_t limit = size_;
            for (const std::uint64_t offset : appendedOffsets_)
                if (offset > at && offset < limit) limit = static_cast<std::size_t>(offset);
            if (limit - at < kMessageHeaderBytes) {
                if (limit == size_) {
                    cutShort(at, "a message header");
                    break;
                }
                at = limit;
                continue;
            }
            const std::size_t length = load<std::uint16_t>(data_ + at);
            const char type = static_cast<char>(data_[at + 2]);
            const std::size_t body = at + kMessageHeaderBytes;
            if (length > limit - body) {
                if (limit == size_) {
                    cutShort(at,
                             "a '" + typeText(type) + "' message of " + std::to_string(length) + " bytes");
                    break;
                }
                at = limit;
                continue;
            }
            handle(type, data_ + body, length, at);
            at = body + length;
        }
        if (unknownMessages_ > 0) {
            std::string types;
            for (const char t : unknownTypes_) types += (types.empty() ? "" : ", ") + typeText(t);
            result_.warnings.push_back(std::to_string(unknownMessages_) + " message(s) of unknown type (" +
                                       types + ") skipped");
        }
        if (unknownSubscriptions_ > 0)
            result_.warnings.push_back(std::to_string(unknownSubscriptions_) +
                                       " data message(s) with no subscription skipped");
        return std::move(result_);
    }

  private:
    [[noreturn]] void fail(const std::string& problem) const { throwFileError(path_, problem); }
    [[noreturn]] void truncated(std::size_t at, const std::string& what) const {
        throwTruncatedLog(path_, size_, at, what);
    }
    // An error while the definitions are read, a warning once data came (a power loss keeps the flight).
    void cutShort(std::size_t at, const std::string& what) {
        endInsideMessage(path_, size_, at, what, dataMessages_ > 0, result_.warnings);
    }
    [[noreturn]] void malformed(std::size_t at, const std::string& problem) const {
        fail("malformed message at byte " + std::to_string(at) + ": " + problem);
    }
    static std::string typeText(char type) {
        if (type >= 0x20 && type < 0x7f) return std::string(1, type);
        return "0x" + std::to_string(static_cast<unsigned char>(type));
    }

    void handle(char type, const std::uint8_t* body, std::size_t length, std::size_t at) {
        switch (type) {
            case 'B':
                return flags(body, length, at);
            case 'F':
                return format(std::string(reinterpret_cast<const char*>(body), length), at);
            case 'I':
                return information(body, length, at);
            case 'A':
                return subscribe(body, length, at);
            case 'R':
                if (length < 2) malformed(at, "a remove-logged ('R') message shorter than its id");
                subscriptions_.erase(load<std::uint16_t>(body));
                return;
            case 'D':
                ++dataMessages_;
                return dataMessage(body, length, at);
            // Multi-part info, parameters, default parameters, logged strings (plain and tagged), sync
            // markers and dropouts: nothing the flight log needs.
            case 'M':
            case 'P':
            case 'Q':
            case 'L':
            case 'C':
            case 'S':
            case 'O':
                return;
            default:
                ++unknownMessages_;
                unknownTypes_.insert(type);
        }
    }

    void flags(const std::uint8_t* body, std::size_t length, std::size_t at) {
        if (length < 40)
            malformed(at, "a flag-bits ('B') message of " + std::to_string(length) + " bytes, not 40");
        const std::uint8_t* incompat = body + 8;
        if ((incompat[0] & ~kIncompatDataAppended) != 0 ||
            std::any_of(incompat + 1, incompat + 8, [](std::uint8_t b) { return b != 0; }))
            fail("sets incompatible flag bits this reader does not know (a newer ULog version)");
        if (incompat[0] & kIncompatDataAppended)
            for (int i = 0; i < 3; ++i)
                if (const auto offset = load<std::uint64_t>(body + 16 + 8 * i); offset != 0)
                    appendedOffsets_.push_back(offset);
    }

    // "name:type field;type[n] field;..."
    void format(const std::string& text, std::size_t at) {
        const std::size_t colon = text.find(':');
        if (colon == std::string::npos || colon == 0)
            malformed(at, "format ('F') \"" + text.substr(0, 80) + "\" has no \"name:\"");
        Format parsed;
        std::size_t from = colon + 1;
        while (from < text.size()) {
            std::size_t end = text.find(';', from);
            if (end == std::string::npos) end = text.size();
            const std::string item = text.substr(from, end - from);
            from = end + 1;
            if (item.empty()) continue;
            const std::size_t space = item.find(' ');
            if (space == std::string::npos || space == 0 || space + 1 == item.size())
                malformed(
                    at, "format " + text.substr(0, colon) + ": field \"" + item + "\" is not \"type name\"");
            FormatField field;
            field.typeName = item.substr(0, space);
            field.name = item.substr(space + 1);
            if (const std::size_t open = field.typeName.find('['); open != std::string::npos) {
                const std::size_t close = field.typeName.find(']', open);
                std::size_t count = 0;
                const char* first = field.typeName.data() + open + 1;
                const char* last = field.typeName.data() + (close == std::string::npos ? 0 : close);
                const auto parsedCount = std::from_chars(first, last, count);
                if (close == std::string::npos || close + 1 != field.typeName.size() ||
                    parsedCount.ec != std::errc() || parsedCount.ptr != last || count == 0 ||
                    count > kMaxRowBytes)
                    malformed(at, "format " + text.substr(0, colon) + ": field \"" + item +
                                      "\" has a bad array size");
                field.count = count;
                field.typeName.resize(open);
            }
            parsed.fields.push_back(std::move(field));
        }
        formats_[text.substr(0, colon)] = std::move(parsed);
        layouts_.clear();  // a layout may hold the format redefined
    }

    void information(const std::uint8_t* body, std::size_t length, std::size_t at) {
        if (length < 1 || body[0] > length - 1) malformed(at, "an info ('I') message whose key runs past it");
        const std::string key(reinterpret_cast<const char*>(body + 1), body[0]);
        const std::size_t space = key.find(' ');
        if (space == std::string::npos) return;
        if (key.compare(0, 4, "char") == 0)
            result_.info[key.substr(space + 1)] =
                std::string(reinterpret_cast<const char*>(body + 1 + body[0]), length - 1 - body[0]);
    }

    // Lays out the format name's fields from offset on (nested formats and arrays flattened); the size.
    std::size_t layout(const std::string& name, const std::string& prefix, std::size_t offset, int depth,
                       std::vector<ULogField>& out, std::size_t at, std::size_t* trailingPadding) {
        if (depth > kMaxNesting)
            malformed(at, "format " + name + " nests more than 16 deep (a loop of formats?)");
        const auto it = formats_.find(name);
        if (it == formats_.end()) malformed(at, "subscription to " + name + ", which has no format ('F')");
        if (it->second.fields.empty()) malformed(at, "format " + name + " has no fields");
        const std::size_t start = offset;
        for (const FormatField& field : it->second.fields) {
            const bool padding = field.name.rfind("_padding", 0) == 0;
            const std::size_t count = field.count == 0 ? 1 : field.count;
            const std::size_t fieldStart = offset;
            const auto basic = basicType(field.typeName);
            for (std::size_t i = 0; i < count; ++i) {
                const std::string fieldName =
                    prefix + field.name + (field.count == 0 ? "" : "[" + std::to_string(i) + "]");
                if (basic) {
                    if (!padding) out.push_back({fieldName, basic->first, offset});
                    offset += basic->second;
                } else {
                    std::vector<ULogField> nested;
                    offset += layout(field.typeName, fieldName + ".", offset, depth + 1,
                                     padding ? nested : out, at, nullptr);
                }
                if (offset - start > kMaxRowBytes)
                    malformed(at, "format " + name + " is larger than any message can be (65535 bytes)");
            }
            if (trailingPadding) *trailingPadding = padding ? offset - fieldStart : 0;
        }
        return offset - start;
    }

    struct TopicLayout {
        std::shared_ptr<const std::vector<ULogField>> fields;
        std::size_t rowSize = 0;
        std::size_t trailingPadding = 0;
    };
    // Laid out once per format (many instances subscribe to one).
    const TopicLayout& topicLayout(const std::string& name, std::size_t at) {
        auto it = layouts_.find(name);
        if (it != layouts_.end()) return it->second;
        auto fields = std::make_shared<std::vector<ULogField>>();
        TopicLayout result;
        result.rowSize = layout(name, "", 0, 0, *fields, at, &result.trailingPadding);
        result.fields = std::move(fields);
        return layouts_.emplace(name, std::move(result)).first->second;
    }

    void subscribe(const std::uint8_t* body, std::size_t length, std::size_t at) {
        if (length < 4) malformed(at, "an add-logged ('A') message shorter than its header");
        Subscription sub;
        sub.multiId = body[0];
        const std::uint16_t id = load<std::uint16_t>(body + 1);
        sub.name.assign(reinterpret_cast<const char*>(body + 3), length - 3);
        if (!wanted_ || wanted_->count(sub.name)) {
            ULogTopic topic;
            topic.name = sub.name;
            topic.multiId = sub.multiId;
            const TopicLayout& cached = topicLayout(sub.name, at);
            topic.layout = cached.fields;
            topic.rowSize = cached.rowSize;
            sub.minimumBytes = cached.rowSize - cached.trailingPadding;
            // A topic subscribed again (a new id for the same instance) continues its rows.
            const auto same = std::find_if(
                result_.topics.begin(), result_.topics.end(),
                [&](const ULogTopic& t) { return t.name == topic.name && t.multiId == topic.multiId; });
            if (same != result_.topics.end() && same->rowSize != topic.rowSize)
                malformed(at, "topic " + sub.name + " subscribed again with another format");
            sub.kept = true;
            sub.topicIndex = static_cast<std::size_t>(same - result_.topics.begin());
            if (same == result_.topics.end()) result_.topics.push_back(std::move(topic));
        }
        subscriptions_[id] = std::move(sub);
    }

    void dataMessage(const std::uint8_t* body, std::size_t length, std::size_t at) {
        if (length < 2) malformed(at, "a data ('D') message shorter than its id");
        const auto it = subscriptions_.find(load<std::uint16_t>(body));
        if (it == subscriptions_.end()) {
            ++unknownSubscriptions_;
            return;
        }
        const Subscription& sub = it->second;
        if (!sub.kept) return;
        ULogTopic& topic = result_.topics[sub.topicIndex];
        const std::size_t bytes = length - 2;
        if (bytes < sub.minimumBytes || bytes > topic.rowSize)
            malformed(at, "data for " + sub.name + " holds " + std::to_string(bytes) + " bytes, its format " +
                              std::to_string(topic.rowSize));
        topic.rows.insert(topic.rows.end(), body + 2, body + 2 + bytes);
        topic.rows.resize(topic.rows.size() + topic.rowSize - bytes, 0);
    }

    const std::uint8_t* data_;
    std::size_t size_;
    const fs::path& path_;
    const std::set<std::string>* wanted_;
    ULogData result_;
    std::map<std::string, Format> formats_;
    std::map<std::string, TopicLayout> layouts_;
    std::map<std::uint16_t, Subscription> subscriptions_;
    std::vector<std::uint64_t> appendedOffsets_;
    std::size_t unknownMessages_ = 0;
    std::size_t dataMessages_ = 0;  // data (D) messages read so far
    std::set<char> unknownTypes_;
    std::size_t unknownSubscriptions_ = 0;
};

}  // namespace

const ULogField* ULogTopic::field(const std::string& fieldName) const {
    const auto it =
        std::find_if(layout->begin(), layout->end(), [&](const ULogField& f) { return f.name == fieldName; });
    return it == layout->end() ? nullptr : &*it;
}

ULogValue ULogTopic::value(std::size_t row, const ULogField& f) const {
    const std::uint8_t* at = rows.data() + row * rowSize + f.offset;
    switch (f.type) {
        case ULogType::Int8:
            return std::int64_t(load<std::int8_t>(at));
        case ULogType::UInt8:
            return std::uint64_t(load<std::uint8_t>(at));
        case ULogType::Int16:
            return std::int64_t(load<std::int16_t>(at));
        case ULogType::UInt16:
            return std::uint64_t(load<std::uint16_t>(at));
        case ULogType::Int32:
            return std::int64_t(load<std::int32_t>(at));
        case ULogType::UInt32:
            return std::uint64_t(load<std::uint32_t>(at));
        case ULogType::Int64:
            return load<std::int64_t>(at);
        case ULogType::UInt64:
            return load<std::uint64_t>(at);
        case ULogType::Float:
            return double(load<float>(at));
        case ULogType::Double:
            return load<double>(at);
        case ULogType::Bool:
            return std::uint64_t(at[0] != 0);
        case ULogType::Char:
            return std::int64_t(static_cast<char>(at[0]));
    }
    return std::int64_t(0);
}

double ULogTopic::number(std::size_t row, const ULogField& f) const {
    return std::visit([](auto v) { return static_cast<double>(v); }, value(row, f));
}

const ULogTopic* ULogData::topic(const std::string& name, int multiId) const {
    for (const ULogTopic& t : topics)
        if (t.name == name && t.multiId == multiId) return &t;
    return nullptr;
}

ULogData parseULog(std::string_view bytes, const fs::path& path, const std::set<std::string>* wantedTopics) {
    return ULogParser(bytes, path, wantedTopics).parse();
}

ULogData readULogFile(const fs::path& path, const std::set<std::string>* wantedTopics) {
    return parseULog(readUserFile(path), path, wantedTopics);
}

namespace {

// gimbal_device_attitude_status.device_flags: the quaternion's yaw is in the earth frame (else relative to
// the vehicle's heading); YAW_LOCK is the older flag for the same.
constexpr std::uint64_t kGimbalYawLock = 16;
constexpr std::uint64_t kGimbalYawInEarthFrame = 2048;
constexpr int kGpsFix3d = 3;

// The fields of one topic the flight log reads, looked up once.
class TopicReader {
  public:
    explicit TopicReader(const ULogTopic& topic) : topic_(topic) {}
    std::size_t rows() const { return topic_.rowCount(); }
    bool has(std::string_view name) const { return find(name) != nullptr; }
    std::optional<double> number(std::size_t row, std::string_view name) const {
        const ULogField* f = find(name);
        if (!f) return std::nullopt;
        return topic_.number(row, *f);
    }
    // The row's timestamp when present and possible.
    std::optional<std::int64_t> timeUs(std::size_t row, std::string_view name = "timestamp") const {
        const auto value = integer(row, name);
        if (!value || !plausibleTimeUs(*value)) return std::nullopt;
        return value;
    }
    std::optional<std::int64_t> integer(std::size_t row, std::string_view name) const {
        const ULogField* f = find(name);
        if (!f) return std::nullopt;
        return std::visit([](auto v) { return int64Of(v); }, topic_.value(row, *f));
    }

  private:
    // A few names per topic, all literals: a short list beats a map and allocates nothing per row.
    const ULogField* find(std::string_view name) const {
        for (const auto& [known, field] : cache_)
            if (known == name) return field;
        cache_.emplace_back(name, topic_.field(std::string(name)));
        return cache_.back().second;
    }
    const ULogTopic& topic_;
    mutable std::vector<std::pair<std::string_view, const ULogField*>> cache_;
};

const ULogTopic* firstWithRows(const ULogData& data, std::initializer_list<const char*> names) {
    for (const char* name : names)
        if (const ULogTopic* t = data.topic(name, 0); t && t->rowCount() > 0) return t;
    return nullptr;
}

// Latitude, longitude and altitude of one GPS row in either message version.
struct Fix {
    double latitudeDeg = 0, longitudeDeg = 0, altitudeMslM = 0;
};
std::optional<Fix> gpsFix(const TopicReader& gps, std::size_t row) {
    Fix fix;
    if (gps.has("latitude_deg")) {  // since PX4 1.14
        fix.latitudeDeg = *gps.number(row, "latitude_deg");
        fix.longitudeDeg = gps.number(row, "longitude_deg").value_or(0);
        fix.altitudeMslM = gps.number(row, "altitude_msl_m").value_or(0);
    } else if (gps.has("lat")) {  // 1e-7 degrees and millimetres as integers
        fix.latitudeDeg = *gps.number(row, "lat") * 1e-7;
        fix.longitudeDeg = gps.number(row, "lon").value_or(0) * 1e-7;
        fix.altitudeMslM = gps.number(row, "alt").value_or(0) * 1e-3;
    } else {
        return std::nullopt;
    }
    return fix;
}

}  // namespace

FlightLog readULogFlightLog(std::string_view bytes, const fs::path& path) {
    static const std::set<std::string> kTopics{"vehicle_gps_position",    "sensor_gps",
                                               "vehicle_global_position", "vehicle_local_position",
                                               "vehicle_attitude",        "gimbal_device_attitude_status"};
    const ULogData data = parseULog(bytes, path, &kTopics);
    FlightLog log;
    log.path = path.string();
    log.format = "PX4 ULog";
    log.warnings = data.warnings;

    // The boot clock's offset to UTC from the fixes that carry UTC.
    const ULogTopic* gpsTopic = firstWithRows(data, {"vehicle_gps_position", "sensor_gps"});
    std::vector<std::int64_t> offsetsUs;
    std::size_t noFix = 0;
    if (gpsTopic) {
        const TopicReader gps(*gpsTopic);
        if (!gps.has("timestamp") || !(gps.has("latitude_deg") || gps.has("lat")))
            throwFileError(path, "topic " + gpsTopic->name + " has no timestamp or latitude field");
        for (std::size_t row = 0; row < gps.rows(); ++row) {
            const auto utc = gps.timeUs(row, "time_utc_usec"), boot = gps.timeUs(row);
            const bool fixed = gps.integer(row, "fix_type").value_or(kGpsFix3d) >= kGpsFix3d;
            if (fixed && utc && boot && *utc > 0) offsetsUs.push_back(*utc - *boot);
        }
    }
    if (offsetsUs.empty())
        throwFileError(path, "has no GPS fix with a UTC time (time_utc_usec) to put the log on UTC");
    BootToUtc clock(std::move(offsetsUs));
    const auto utcOf = [&](const TopicReader& topic, std::size_t row) {
        return clock.utcUs(topic.timeUs(row));
    };
    const TopicReader gps(*gpsTopic);
    for (std::size_t row = 0; row < gps.rows(); ++row) {
        const auto fix = gpsFix(gps, row);
        const bool fixed = gps.integer(row, "fix_type").value_or(kGpsFix3d) >= kGpsFix3d;
        if (!fix || !fixed || (fix->latitudeDeg == 0 && fix->longitudeDeg == 0) ||
            !std::isfinite(fix->latitudeDeg) || !std::isfinite(fix->longitudeDeg)) {
            ++noFix;
            continue;
        }
        const auto utc = utcOf(gps, row);
        if (!utc) continue;
        LogPositionSample p;
        p.timeUtcUs = *utc;
        p.latitudeDeg = fix->latitudeDeg;
        p.longitudeDeg = fix->longitudeDeg;
        p.altitudeMslM = fix->altitudeMslM;
        if (const auto speed = gps.number(row, "vel_m_s"); speed && std::isfinite(*speed))
            p.groundSpeedMps = speed;
        if (const auto cog = gps.number(row, "cog_rad"); cog && std::isfinite(*cog)) {
            p.courseDeg = wrap360Deg(*cog * kTrackRadToDeg);
        }
        log.positions.push_back(p);
    }
    if (noFix > 0)
        log.warnings.push_back(std::to_string(noFix) + " " + gpsTopic->name +
                               " row(s) without a 3D fix were dropped");
    // The fused position only where the receiver's own fixes are all missing.
    if (log.positions.empty())
        if (const ULogTopic* global = firstWithRows(data, {"vehicle_global_position"})) {
            const TopicReader pos(*global);
            for (std::size_t row = 0; row < pos.rows(); ++row) {
                const auto utc = utcOf(pos, row);
                if (!utc) continue;
                LogPositionSample p;
                p.timeUtcUs = *utc;
                p.latitudeDeg = pos.number(row, "lat").value_or(0);
                p.longitudeDeg = pos.number(row, "lon").value_or(0);
                p.altitudeMslM = pos.number(row, "alt").value_or(0);
                if (std::isfinite(p.latitudeDeg) && std::isfinite(p.longitudeDeg)) log.positions.push_back(p);
            }
            log.warnings.push_back("no GPS fix: positions from vehicle_global_position (the fused estimate)");
        }

    // Height above take-off: up from the local position's origin (where the estimator started, on the
    // ground).
    if (const ULogTopic* local = firstWithRows(data, {"vehicle_local_position"})) {
        const TopicReader pos(*local);
        std::vector<HeightSample> heights;
        for (std::size_t row = 0; row < pos.rows(); ++row) {
            const auto z = pos.number(row, "z");
            if (!z || !std::isfinite(*z) || pos.integer(row, "z_valid").value_or(1) == 0) continue;
            if (const auto utc = utcOf(pos, row)) heights.push_back({*utc, -*z});
        }
        fillHeightAboveTakeoff(log.positions, std::move(heights));
    }
    // The attitude is the big topic (250 Hz and more): its fields are resolved once, not per row.
    if (const ULogTopic* attitude = firstWithRows(data, {"vehicle_attitude"})) {
        const ULogField* q[4] = {attitude->field("q[0]"), attitude->field("q[1]"), attitude->field("q[2]"),
                                 attitude->field("q[3]")};
        if (!q[0] || !q[1] || !q[2] || !q[3]) throwFileError(path, "topic vehicle_attitude has no q[0..3]");
        const TopicReader att(*attitude);
        log.attitudes.reserve(att.rows());
        for (std::size_t row = 0; row < att.rows(); ++row) {
            const auto utc = utcOf(att, row);
            if (!utc) continue;
            LogAttitudeSample a;
            a.timeUtcUs = *utc;
            a.qw = attitude->number(row, *q[0]);
            a.qx = attitude->number(row, *q[1]);
            a.qy = attitude->number(row, *q[2]);
            a.qz = attitude->number(row, *q[3]);
            const double norm = std::sqrt(a.qw * a.qw + a.qx * a.qx + a.qy * a.qy + a.qz * a.qz);
            if (std::isfinite(norm) && norm > 0.5) log.attitudes.push_back(a);
        }
    }
    if (const ULogTopic* gimbalTopic = firstWithRows(data, {"gimbal_device_attitude_status"})) {
        const TopicReader g(*gimbalTopic);
        for (std::size_t row = 0; row < g.rows(); ++row) {
            const AttitudeQuaternion q{g.number(row, "q[0]").value_or(1), g.number(row, "q[1]").value_or(0),
                                       g.number(row, "q[2]").value_or(0), g.number(row, "q[3]").value_or(0)};
            if (!std::isfinite(q.w + q.x + q.y + q.z)) continue;
            const auto utc = utcOf(g, row);
            if (!utc) continue;
            const EulerDeg e = eulerDegFromQuaternion(q);
            LogGimbalSample s;
            s.timeUtcUs = *utc;
            s.pitchDeg = e.pitchDeg;
            s.rollDeg = e.rollDeg;
            const auto flags = static_cast<std::uint64_t>(g.integer(row, "device_flags").value_or(0));
            if (flags & (kGimbalYawLock | kGimbalYawInEarthFrame)) s.yawDeg = e.yawDeg;
            log.gimbal.push_back(s);
        }
    }
    warnImpossibleTimes(log, clock.impossibleTimes());
    tidyFlightLog(log, path);
    return log;
}

}  // namespace spectramap
