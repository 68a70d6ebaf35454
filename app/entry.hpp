// granvisc CLI: the whole command as a function, so that tests can run it in-process.
//
// run() builds the command line (every subcommand), parses argv, runs the selected subcommand
// and maps its errors to exit codes: 0 success, 2 bad input, 1 a failed computation (or a
// failed write to stdout: the stream is flushed and checked before run() returns). Messages are
// one line on `err`, "granvisc: error: ..."; the subcommands print on std::cout and std::cerr,
// which run() points at `out` and `err` for its duration.
#pragma once

#include <iosfwd>

namespace granvisc::app {

int run(int argc, char** argv, std::ostream& out, std::ostream& err);

}  // namespace granvisc::app
