// granvisc: granular viscosities from plastic yield surfaces.
//
// The command is a thin consumer of the libraries: each subcommand lives in its own file with
// an options struct, a setup_<name>(CLI::App&) that declares the flags and a run function;
// entry.cpp parses and maps errors to exit codes (cli_common.hpp).
#include <iostream>

#include "entry.hpp"

int main(int argc, char** argv) { return granvisc::app::run(argc, argv, std::cout, std::cerr); }
