#pragma once
// Each subcommand lives in its own <name>_command.cpp and registers itself on the app.
// A registered callback throws sg::Error for user-facing failures; main() turns that into
// a one-line message and the error kind's exit code.
namespace CLI {
class App;
}

namespace sg::cli {

void registerInspectCommand(CLI::App& app);
void registerMakeDemoRobotCommand(CLI::App& app);
void registerFitCommand(CLI::App& app);
void registerInitCommand(CLI::App& app);
void registerCompareCommand(CLI::App& app);
void registerExportCommand(CLI::App& app);
void registerImportCommand(CLI::App& app);
void registerSimCommand(CLI::App& app);
void registerValidateCommand(CLI::App& app);
void registerReportCommand(CLI::App& app);
void registerTuneCommand(CLI::App& app);

// Exit status of the subcommand that ran (callbacks set it; 0 unless they say otherwise).
int& commandExitStatus();

}  // namespace sg::cli
