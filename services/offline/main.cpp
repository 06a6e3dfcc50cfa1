// curvetrack-offline: see offline_commands.hpp for the commands.
#include <iostream>

#include "offline_commands.hpp"

int main(int argc, char** argv) { return curvetrack::offline::run_offline(argc, argv, std::cout, std::cerr); }
