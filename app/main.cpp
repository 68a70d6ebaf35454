// granvisc: granular viscosities from plastic yield surfaces.
//
// The command is a thin consumer of the libraries: each subcommand lives in its own file with
// an options struct, a setup_<name>(CLI::App&) that declares the flags and a run function.
// Errors are exceptions caught here once and mapped to exit codes (cli_common.hpp).
#include <CLI/CLI.hpp>

#include <iostream>
#include <stdexcept>

#include "cli_common.hpp"
#include "subcommands.hpp"

int main(int argc, char** argv) {
    CLI::App app{"granvisc " GRANVISC_VERSION
                 ": granular viscosities from plastic yield surfaces, and when the type of "
                 "deformation matters in a granular flow (Rauter, Barker & Fellin 2020, Computers "
                 "and Geotechnics 122:103492).\n"
                 "Norm: ||A|| = sqrt(tr(A^2)/2) (paper eq. 8) throughout. SI units; angles in "
                 "degrees at the command line.",
                 "granvisc"};
    app.set_version_flag("--version", "granvisc " GRANVISC_VERSION);
    app.require_subcommand(1);
    app.footer(
        "Examples:\n"
        "  granvisc element --table1                 the paper's Table 1\n"
        "  granvisc element --tensor \"-2 1 1 0 0 0\"  one strain-rate tensor, DP/MC/MN\n"
        "Run 'granvisc <subcommand> --help' for the options of each.");

    // One line per subcommand; each file's setup_<name> declares its flags and its callback.
    granvisc::app::setup_element(app);
    granvisc::app::setup_collapse(app);
    granvisc::app::setup_shallow(app);
    granvisc::app::setup_completion(app);  // after the others: it lists their options


    try {
        app.parse(argc, argv);  // runs the selected subcommand's callback
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << "granvisc: error: " << e.what() << '\n';
        return 2;
    } catch (const granvisc::app::UsageError& e) {
        std::cerr << "granvisc: error: " << e.what() << '\n';
        return 2;
    } catch (const std::invalid_argument& e) {
        std::cerr << "granvisc: error: " << e.what() << '\n';
        return 2;
    } catch (const granvisc::app::ComputationError& e) {
        std::cerr << "granvisc: error: " << e.what() << '\n';
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "granvisc: error: " << e.what() << '\n';
        return 1;
    }
    return 0;
}
