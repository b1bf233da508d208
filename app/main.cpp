// lpctl — command-line entry point; everything lives in app::runCli (app/cli/Cli.h).
#include <iostream>

#include "app/cli/Cli.h"

int main(int argc, char** argv) { return app::runCli(argc, argv, std::cout, std::cerr); }
