// spectramap-cli: headless front end. `spectramap-cli <command> --help` explains each command.
#include <QCoreApplication>

#include <cstdio>
#include <exception>

#include "clicommand.h"
#include "cliparser.h"
#include "util/error.h"
#include "util/memorytuning.h"
#include "util/stagingregistry.h"

namespace {

void printUsage() {
    std::printf("Usage: spectramap-cli <command> [options]\n\nCommands:\n");
    for (const auto& command : spectramap::cli::commands())
        std::printf("  %-12s %s\n", command.name.c_str(), command.summary.c_str());
    std::printf("\nspectramap-cli <command> --help describes a command's options.\n");
}

}  // namespace

int main(int argc, char** argv) {
    spectramap::keepFreedMemoryForReuse();
    spectramap::cli::keepRawArguments(argc, argv);
    // An interrupted run removes its partial files and leaves every old output as it was.
    spectramap::installStagedOutputCleanupOnSignals();
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName("spectramap-cli");
    QCoreApplication::setApplicationVersion(SPECTRAMAP_VERSION);
    QStringList arguments = QCoreApplication::arguments();
    if (arguments.size() < 2 || arguments[1] == "--help" || arguments[1] == "-h" || arguments[1] == "help") {
        printUsage();
        return arguments.size() < 2 ? spectramap::cli::kExitUsage : spectramap::cli::kExitOk;
    }
    if (arguments[1] == "--version") {
        std::printf("spectramap-cli %s\n", SPECTRAMAP_VERSION);
        return 0;
    }
    const QString name = arguments[1];
    for (const auto& command : spectramap::cli::commands()) {
        if (name.toStdString() != command.name) continue;
        arguments.removeAt(1);
        arguments[0] = "spectramap-cli " + name;
        try {
            return command.run(arguments);
        } catch (const spectramap::Error& e) {
            spectramap::cli::printError(e.what());
        } catch (const std::exception& e) {
            spectramap::cli::printError(std::string("internal error: ") + e.what());
        }
        return spectramap::cli::kExitFailure;
    }
    spectramap::cli::printError("unknown command \"" + name.toStdString() + "\"");
    printUsage();
    return spectramap::cli::kExitUsage;
}
