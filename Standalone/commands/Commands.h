#pragma once
// Registration of the arco subcommands. Each sets exitCode when it runs; errors are thrown as
// exceptions with a message that names the bad value, and main prints them.

namespace CLI {
class App;
}

namespace arco::cli {

void registerSimulate(CLI::App& app, int& exitCode);
void registerReproduce(CLI::App& app, int& exitCode);
void registerBench(CLI::App& app, int& exitCode);
void registerMap(CLI::App& app, int& exitCode);
void registerEpisode(CLI::App& app, int& exitCode);
void registerTrain(CLI::App& app, int& exitCode);
void registerRender(CLI::App& app, int& exitCode);
void registerPlay(CLI::App& app, int& exitCode);

} // namespace arco::cli
