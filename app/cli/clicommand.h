#pragma once
// The subcommands of spectramap-cli. Each lives in its own file and returns the process exit code.
#include <QStringList>

#include <functional>
#include <string>
#include <vector>

namespace spectramap::cli {

struct CliCommand {
    std::string name;
    std::string summary;
    std::function<int(const QStringList& arguments)> run;  // arguments[0] is "spectramap-cli <name>"
};

const std::vector<CliCommand>& commands();

// Exit codes shared by all commands.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;  // the work failed (bad input file, write error): message on stderr
inline constexpr int kExitUsage = 2;    // the command line was wrong

int runInfo(const QStringList& arguments);
int runDemoData(const QStringList& arguments);
int runRender(const QStringList& arguments);
int runBench(const QStringList& arguments);
int runClassify(const QStringList& arguments);
int runLibrary(const QStringList& arguments);
int runPlugins(const QStringList& arguments);
int runVectorize(const QStringList& arguments);
int runProcess(const QStringList& arguments);
int runEvaluateMap(const QStringList& arguments);
int runEvaluate(const QStringList& arguments);
int runSources(const QStringList& arguments);
int runLive(const QStringList& arguments);
int runCalibrate(const QStringList& arguments);
int runPublish(const QStringList& arguments);
int runFlights(const QStringList& arguments);
int runLog(const QStringList& arguments);

}  // namespace spectramap::cli
