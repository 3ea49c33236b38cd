// jelly_cube: the article's elastic cube (and its rope and cloth) simulated with pointmass and
// rendered off-screen to PNG. See docs/jelly_cube.md.
#include <iostream>

#include "program.hpp"

int main(int argc, char** argv) { return jelly::RunProgram(argc, argv, std::cout, std::cerr); }
