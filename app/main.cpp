// segman_bench: the command line of the SeGMan benchmark (app/command_line.cpp).
#include "commands.hpp"

int main(int argc, char** argv) { return segman::app::run_command_line(argc, argv); }
