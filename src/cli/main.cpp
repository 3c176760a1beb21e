#include <iostream>
#include <string>
#include <vector>

#include <unistd.h>

#include "cli/app.hpp"

int main(int argc, char** argv) {
    std::ios::sync_with_stdio(false);
    const std::vector<std::string> args(argv, argv + argc);
    return phugoid::cli::run(args, {std::cout, std::cerr, ::isatty(STDOUT_FILENO) == 1});
}
