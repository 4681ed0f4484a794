#include "app/cli.hpp"

int main(int argc, char** argv) { return thermosed::runCli(argc, argv); }
