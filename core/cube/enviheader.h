#pragma once
// ENVI header files (.hdr): the "key = value" text, and the check of every field Spectramap reads against
// the ENVI format, done before GDAL (which reads unknown values as defaults and sizes with atoi) sees it.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

namespace spectramap {

// Keys lower-case with single spaces ("header offset"); brace lists kept with their braces, over lines.
using EnviHeaderFields = std::map<std::string, std::string>;

// Parses header text; Error naming the file when the "ENVI" first line is missing, a brace list is not
// closed, or a field Spectramap reads is given twice.
EnviHeaderFields parseEnviHeaderText(const std::string& text, const std::filesystem::path& headerPath);
// readUserFile + parseEnviHeaderText.
EnviHeaderFields readEnviHeader(const std::filesystem::path& headerPath);
// True when the text starts with the "ENVI" line that marks an ENVI header.
bool looksLikeEnviHeader(const std::string& text);

// ENVI "data type" codes: all that the format defines, and those a cube can be read from (the complex
// types 6 and 9 have no place in a reflectance cube).
inline constexpr int kEnviDataTypes[] = {1, 2, 3, 4, 5, 6, 9, 12, 13, 14, 15};
inline constexpr int kEnviCubeDataTypes[] = {1, 2, 3, 4, 5, 12, 13, 14, 15};
// Bytes per sample of a defined ENVI data type, 0 for any other code.
int enviBytesPerSample(int dataType);
// GDAL's name of the type ("Byte", "UInt16", "CFloat32", ...), "" for an undefined code.
std::string enviDataTypeName(int dataType);

struct EnviLayout {
    int samples = 0, lines = 0, bands = 0;
    int dataType = 0;
    std::uintmax_t headerOffsetBytes = 0;
    int byteOrder = 0;       // 0 little-endian, 1 big-endian
    std::string interleave;  // "bsq", "bil" or "bip"

    // Bytes the data file must hold: header offset + samples x lines x bands x sample size.
    std::uintmax_t dataBytes() const;
};

// Checks samples, lines, bands (whole numbers 1..2^31-1), data type (a cube type of kEnviCubeDataTypes),
// interleave (bsq/bil/bip), byte order (0/1) and header offset (a whole number >= 0); Error("<header>: header
// field \"F\" is \"V\"; ...allowed values") for the first one outside the format.
EnviLayout validateEnviCubeHeader(const EnviHeaderFields& fields, const std::filesystem::path& headerPath);
// The data file must hold exactly layout.dataBytes(): Error naming the data file and both sizes.
void checkEnviDataFileSize(const EnviLayout& layout, const std::filesystem::path& headerPath,
                           const std::filesystem::path& dataPath);

}  // namespace spectramap
