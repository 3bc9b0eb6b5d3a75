#pragma once
// Shared command-line helpers: every subcommand parses with QCommandLineParser and reports the same way.
#include <QCommandLineParser>
#include <QStringList>

#include <filesystem>
#include <string>

#include "source/sourcerequest.h"

namespace spectramap::cli {

// Parses; on --help prints help and returns false with exitCode 0; on error prints it and returns false
// with 2.
bool parseOrExplain(QCommandLineParser& parser, const QStringList& arguments, int& exitCode);
// Keeps argv's bytes (main calls it once): QCoreApplication decodes the arguments as UTF-8, and a file name
// that is not valid UTF-8 would come back from the QString as another name ("no such file").
void keepRawArguments(int argc, char** argv);
// A file name from the command line as the bytes the user gave (an argument, or the value of --opt=value).
std::filesystem::path pathArgument(const QString& value);
std::filesystem::path pathOption(const QCommandLineParser& parser, const QString& name);
// Prints "spectramap-cli: <message>" to stderr.
void printError(const std::string& message);
// A required option; prints a usage error when missing.
bool requireOption(const QCommandLineParser& parser, const QString& name, int& exitCode);
// Reads a numeric option; prints "--name wants a number" and returns false when it is not one.
bool parseNumberOption(const QCommandLineParser& parser, const QString& name, double& out);
// A classifier threshold: "0.25" in the measure's unit, or "14deg" / "14°" when that unit is radians.
bool parseThreshold(const QString& text, const std::string& unit, double& value);
// --source-option KEY=VALUE (repeatable): the option added with its help, and its values read into options.
void addSourceOption(QCommandLineParser& parser);
// The KEY=VALUE entries of --optionName (repeatable) into options; false (after saying why) for one without
// a key or '='.
bool parseSourceOptions(const QCommandLineParser& parser, SourceOptions& options,
                        const char* optionName = "source-option");
// Parses "WxH" into two positive integers.
bool parseSize(const QString& text, int& width, int& height);

}  // namespace spectramap::cli
