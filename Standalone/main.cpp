// arco: the headless command line. Each subcommand lives in commands/ and registers itself here.

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <new>
#include <string>

#include "commands/Commands.h"
#include "commands/CommonOptions.h"
#include "io/TemporaryFiles.h"

int main(int argc, char** argv)
{
    CLI::App app{"arco: a physically modelled bowed violin string (finite-difference string, implicit "
                 "Stribeck friction). Renders notes, reproduces the paper's experiments, benchmarks."};
    arco::cli::requireKnownSubcommand(app, "command");
    app.set_help_all_flag("--help-all", "Show help for every command");
    int exitCode = 0;
    arco::cli::registerSimulate(app, exitCode);
    arco::cli::registerMap(app, exitCode);
    arco::cli::registerEpisode(app, exitCode);
    arco::cli::registerTrain(app, exitCode);
    arco::cli::registerReproduce(app, exitCode);
    arco::cli::registerBench(app, exitCode);
    arco::cli::registerRender(app, exitCode);
    arco::cli::registerPlay(app, exitCode);
    arco::cli::refuseEmptyValues(app);
    arco::cli::removeTemporariesOnSignals();
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (const std::string unknown = arco::cli::unknownSubcommandMessage(app); !unknown.empty() && e.get_exit_code() != 0) {
            std::fprintf(stderr, "arco: error: %s\n", unknown.c_str());
            return e.get_exit_code();
        }
        return app.exit(e);
    } catch (const std::bad_alloc&) {
        // what() would say only "std::bad_alloc".
        std::fprintf(stderr, "arco: error: out of memory (the input asks for more than this machine has)\n");
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "arco: error: %s\n", e.what());
        return 1;
    }
    return exitCode;
}
