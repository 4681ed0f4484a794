#pragma once
// The `thermosed` command line: parses argv into the option structs of commands.hpp and
// calls the subcommand. Returns the exit status (2 for a bad command line).
namespace thermosed {

int runCli(int argc, char** argv);

}  // namespace thermosed
